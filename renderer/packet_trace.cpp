// Integrator::trace four samples at a time, for the path nearly every sample of a frame takes: the
// camera ray comes down on the open ground, the sun is sampled there, and the bounce escapes to the
// sky. The lanes share the arithmetic (sampling, the checker, the box tests, shading) in SIMD; an
// Embree call behind a box test stays one ray at a time, as in trace.
//
// Every operation below is trace's own, in the same order (with the ground's normal (0, 1, 0)
// written out), so a lane's result is trace's to the bit: PacketTrace.* tests compare them sample by
// sample and frame by frame. A lane that leaves the path goes on alone through trace's own code:
// from the body its camera ray or its bounce met, or (beyond the lane-wise checker's range, or when
// the ground is in front of the body) from the start.

#include "renderer/integrator.h"

namespace hashire::render {

using namespace simd;

bool Integrator::packetsApply(glm::vec3 cameraDirection) const {
  const TraceOptions& options = scene_.options();
  return options.analyticGround && options.cullByBounds && scene_.groundEnabled() && cameraDirection.y < 0.0f;
}

namespace {

Ray laneRay(const V4& origin, const V4& direction, F4 time, int k) {
  return Ray{{origin.x[k], origin.y[k], origin.z[k]}, {direction.x[k], direction.y[k], direction.z[k]}, 0.0f, 1e30f, time[k]};
}

// intersectGround's and occluded's test, that the ray meets y = 0 within (0, 1e30), for rays from
// the lifted ground point: when they all go up, as lit and bounced ones do, the quotient t is
// negative and needs no division.
I4 meetsGround(const V4& origin, const V4& direction) {
  if (all((origin.y > 0.0f) & (direction.y >= 0.0f))) return splat(0);
  const F4 t = -origin.y / direction.y;
  return (direction.y != 0.0f) & (t > 0.0f) & (t < 1e30f);
}

}  // namespace

void Integrator::tracePacket(const CameraPacket& rays, const PixelSampler& sampler, std::uint32_t first, PathSample out[4], RayCounts& counts) const {
  // Lanes that leave the path before its end: handed to trace, or to traceFrom with the body their
  // camera ray met, or (`bounced`) to continuePath from the body their bounce met.
  I4 alone = splat(0), seesBody = splat(0), bounced = splat(0);
  SurfaceHit bodyHit[4];

  // The camera ray: the ground (packetsApply: the rays come down), unless a body is in front.
  const F4 t = -rays.origin.y / rays.direction.y;
  alone |= ~((t > 0.0f) & (t < 1e30f));
  if (const I4 box = scene_.bodyBounds().mayHitParallel(rays.origin, rays.inverseDirection, 0.0f, 1e30f) & ~alone; any(box))
    for (int k = 0; k < 4; ++k)
      if (box[k] && scene_.intersectEmbree(rays.ray(k), bodyHit[k])) {
        // intersect() takes the ground when it is nearer (a body partly below it): trace does that.
        if (t[k] < bodyHit[k].t)
          alone[k] = -1;
        else
          seesBody[k] = -1;
      }
  alone |= seesBody;
  const V4 p{rays.origin.x + rays.direction.x * t, splat(0.0f), rays.origin.z + rays.direction.z * t};
  I4 beyondChecker;
  const V4 albedo = albedo_.ground(p.x, p.z, beyondChecker);
  alone |= beyondChecker;
  // offsetFromSurface along (0, 1, 0).
  const F4 lift = 2e-5f * max(max(max(abs(p.x), abs(p.y)), abs(p.z)), splat(1.0f));
  const V4 origin{p.x + 0.0f * lift, p.y + 1.0f * lift, p.z + 0.0f * lift};

  V4 radiance{splat(0.0f), splat(0.0f), splat(0.0f)};
  I4 open = splat(-1), lit = splat(0);
  if (sun_.enabled()) {
    F4 ux, uy;
    sampler.get2D(rays.lanes, dims::sun(0), ux, uy);
    const V4 wi = sun_.sampleDirection(ux, uy);
    const F4 cosTheta = (wi.x * 0.0f + wi.y * 1.0f) + wi.z * 0.0f;  // dot(wi, normal)
    lit = (cosTheta > 0.0f) & ~alone;
    // occluded(): the ground first, then the box and Embree.
    I4 blocked = meetsGround(origin, wi);
    if (const I4 box = lit & ~blocked & scene_.bodyBounds().mayHit(origin, wi, 0.0f, 1e30f); any(box))
      for (int k = 0; k < 4; ++k)
        if (box[k] && scene_.occludedEmbree(laneRay(origin, wi, rays.time, k))) blocked[k] = -1;
    open &= ~(lit & blocked);
    const I4 reached = lit & ~blocked;
    const F4 c = cosTheta / kPi;
    const glm::vec3 e = sun_.irradiance();
    radiance = {select(reached, radiance.x + albedo.x * c * e.x, radiance.x), select(reached, radiance.y + albedo.y * c * e.y, radiance.y),
                select(reached, radiance.z + albedo.z * c * e.z, radiance.z)};
  }
  V4 radianceAtGround = radiance;  // before the bounce's sky
  if (bounces_ > 0) {
    F4 ux, uy;
    sampler.get2D(rays.lanes, dims::bounce(0), ux, uy);
    const V4 wi = sampleCosineHemisphere(groundFrame_, ux, uy);
    // intersect(): the box and Embree, then the ground; a bounce that meets either leaves the path.
    if (const I4 box = ~alone & scene_.bodyBounds().mayHit(origin, wi, 0.0f, 1e30f); any(box))
      for (int k = 0; k < 4; ++k)
        if (box[k] && scene_.intersectEmbree(laneRay(origin, wi, rays.time, k), bodyHit[k])) bounced[k] = -1;
    // The ground is below an upward bounce; should it not be, trace decides.
    alone |= meetsGround(origin, wi) & ~alone;
    bounced &= ~alone;
    // It escaped (unless `bounced`): the throughput is the albedo.
    const V4 sky = sky_.radiance(wi);
    radiance = {radiance.x + albedo.x * sky.x, radiance.y + albedo.y * sky.y, radiance.z + albedo.z * sky.z};
  }

  for (int k = 0; k < 4; ++k) {
    const std::uint32_t index = first + static_cast<std::uint32_t>(k);
    if (seesBody[k]) {
      ++counts.camera;
      out[k] = traceFrom(bodyHit[k], rays.time[k], sampler, index, counts);
      continue;
    }
    if (alone[k]) {
      out[k] = trace(rays.ray(k), sampler, index, counts);
      continue;
    }
    ++counts.camera;
    counts.shadow += lit[k] ? 1u : 0u;
    counts.bounce += bounces_ > 0 ? 1u : 0u;
    PathSample& s = out[k];
    s.radiance = {radiance.x[k], radiance.y[k], radiance.z[k]};
    s.normal = {0.0f, 1.0f, 0.0f};
    s.albedo = {albedo.x[k], albedo.y[k], albedo.z[k]};
    s.depth = t[k];
    s.object = kGroundId;
    s.openGround = open[k] != 0;
    if (bounced[k]) {
      s.openGround = false;
      s.radiance = {radianceAtGround.x[k], radianceAtGround.y[k], radianceAtGround.z[k]};
      continuePath(bodyHit[k], 1, s.albedo, rays.time[k], sampler, index, s, counts);
    }
  }
}

}  // namespace hashire::render
