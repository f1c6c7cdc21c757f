// The packet path, kLanes samples of a pixel at a time (lanes.inl; included, like it, inside the
// namespace of one instruction set). Every operation is cameraSample's and Integrator::trace's own,
// in the same order, with the ground's normal (0, 1, 0) written out, so that a lane's result is
// theirs to the bit. A lane that leaves the path goes on alone through the Integrator: from the body
// its camera ray or its bounce met, or from the start when the ground is in front of that body or
// the lane lies beyond the lane-wise checker's range. Only the packet's own rays are counted here.
//
// Nothing here calls an inline function defined outside this namespace but trivial accessors:
// vectors are written member by member (see lanes.inl on why).

namespace {

inline void setRay(Ray& ray, const V3& origin, const V3& direction, const F& time, int k) {
  ray.origin.x = origin.x[k], ray.origin.y = origin.y[k], ray.origin.z = origin.z[k];
  ray.direction.x = direction.x[k], ray.direction.y = direction.y[k], ray.direction.z = direction.z[k];
  ray.tnear = 0.0f, ray.tfar = 1e30f, ray.time = time[k];
}

// intersectGround's and occluded's test, that a ray meets y = 0 within (0, 1e30), for rays from the
// lifted ground point: when they all go up, as lit and bounced ones do, the quotient is negative
// and needs no division.
inline I meetsGround(const V3& origin, const V3& direction) {
  if (all((origin.y > 0.0f) & (direction.y >= 0.0f))) return splat(0);
  const F t = -origin.y / direction.y;
  return (direction.y != 0.0f) & (t > 0.0f) & (t < 1e30f);
}

void tracePacket(const PacketScene& ps, const PixelSampler& sampler, int px, int py, std::uint32_t first, PathSample* out, glm::vec2* offsets,
                 RayCounts& counts) {
  const TraceableScene& scene = *ps.scene;
  const Integrator& integrator = *ps.integrator;
  const U reversedIndex = reverseBits(laneIndices(first));

  // cameraSample: the filter's offset (sampleFilterOffset), the ray through it (generate), its time.
  F ux, uy;
  get2D(sampler, reversedIndex, dims::kPixel, ux, uy);
  constexpr float tail = kFilterTail;
  const F v = 1.0f - ux * tail;
  F logV;
  for (int k = 0; k < kLanes; ++k) logV[k] = std::log(v[k]);
  const F r = kFilterSigma * sqrt(-2.0f * logV);
  F sine, cosine;
  sinCosTurn(uy, sine, cosine);
  const F offsetX = r * cosine, offsetY = r * sine;
  const F sx = ((static_cast<float>(px) + 0.5f + offsetX) * ps.invWidth - 0.5f) * ps.viewWidth;
  const F sy = (0.5f - (static_cast<float>(py) + 0.5f + offsetY) * ps.invHeight) * ps.viewHeight;
  const V3 camera{ps.planeOrigin.x + ps.right.x * sx + ps.up.x * sy, ps.planeOrigin.y + ps.right.y * sx + ps.up.y * sy,
                  ps.planeOrigin.z + ps.right.z * sx + ps.up.z * sy};
  const V3 down{splat(ps.forward.x), splat(ps.forward.y), splat(ps.forward.z)};
  F time = splat(0.0f);
  if (ps.motionBlur) get2D(sampler, reversedIndex, dims::kTime, time, uy);

  // Lanes that leave the path before its end: handed to trace, or to traceFrom with the body their
  // camera ray met, or (`bounced`) to continuePath from the body their bounce met.
  I alone = splat(0), seesBody = splat(0), bounced = splat(0);
  SurfaceHit bodyHit[kLanes];
  Ray ray;

  // The camera ray: the ground (makePacketScene: the rays come down), unless a body is in front.
  const F t = -camera.y / ps.forward.y;
  alone |= ~((t > 0.0f) & (t < 1e30f));
  const bool bodyNear = ps.silhouette[static_cast<std::size_t>(py) * static_cast<std::size_t>(ps.width) + static_cast<std::size_t>(px)] != 0;
  if (const I box = bodyNear ? mayHitParallel(ps.boxLo, ps.boxHi, camera, ps.inverseForward) & ~alone : splat(0); any(box))
    for (int k = 0; k < kLanes; ++k) {
      if (!box[k]) continue;
      setRay(ray, camera, down, time, k);
      if (scene.intersectEmbree(ray, bodyHit[k])) {
        if (t[k] < bodyHit[k].t)  // intersect() takes the ground when it is nearer: trace does that
          alone[k] = -1;
        else
          seesBody[k] = -1;
      }
    }
  alone |= seesBody;
  const V3 p{camera.x + ps.forward.x * t, splat(0.0f), camera.z + ps.forward.z * t};

  // SurfaceAlbedo::at: the checker, in range of the lane-wise floor.
  const F gx = p.x * ps.cellsPerMetre, gz = p.z * ps.cellsPerMetre;
  const I beyondChecker = ~((abs(gx) < 0x1p22f) & (abs(gz) < 0x1p22f));
  alone |= beyondChecker;
  const F cx = select(beyondChecker, splat(0.0f), floorSmall(gx)), cz = select(beyondChecker, splat(0.0f), floorSmall(gz));
  const I odd = ((__builtin_convertvector(cx, I) + __builtin_convertvector(cz, I)) & 1) != 0;
  const V3 albedo{select(odd, splat(ps.checkerAlbedo.x), splat(ps.groundAlbedo.x)), select(odd, splat(ps.checkerAlbedo.y), splat(ps.groundAlbedo.y)),
                  select(odd, splat(ps.checkerAlbedo.z), splat(ps.groundAlbedo.z))};
  // offsetFromSurface along (0, 1, 0).
  const F lift = 2e-5f * max(max(max(abs(p.x), abs(p.y)), abs(p.z)), splat(1.0f));
  const V3 origin{p.x + 0.0f * lift, p.y + 1.0f * lift, p.z + 0.0f * lift};

  V3 radiance{splat(0.0f), splat(0.0f), splat(0.0f)};
  I open = splat(-1), lit = splat(0);
  if (ps.sun) {
    // Sunlight::sampleDirection.
    get2D(sampler, reversedIndex, dims::sun(0), ux, uy);
    const F cosSun = 1.0f - ux * (1.0f - ps.sunCosMax);
    const F sinSun = sqrt(max(splat(0.0f), 1.0f - cosSun * cosSun));
    sinCosTurn(uy, sine, cosine);
    const V3 wi = toWorld(ps.sunT, ps.sunB, ps.sunN, V3{sinSun * cosine, sinSun * sine, cosSun});
    const F cosTheta = (wi.x * 0.0f + wi.y * 1.0f) + wi.z * 0.0f;  // dot(wi, normal)
    lit = (cosTheta > 0.0f) & ~alone;
    // occluded(): the ground first, then the box and Embree.
    I blocked = meetsGround(origin, wi);
    if (const I box = lit & ~blocked & mayHit(ps.boxLo, ps.boxHi, origin, wi); any(box))
      for (int k = 0; k < kLanes; ++k) {
        if (!box[k]) continue;
        setRay(ray, origin, wi, time, k);
        if (scene.occludedEmbree(ray)) blocked[k] = -1;
      }
    open &= ~(lit & blocked);
    const I reached = lit & ~blocked;
    const F c = cosTheta / kPi;
    const glm::vec3& e = ps.irradiance;
    radiance = {select(reached, radiance.x + albedo.x * c * e.x, radiance.x), select(reached, radiance.y + albedo.y * c * e.y, radiance.y),
                select(reached, radiance.z + albedo.z * c * e.z, radiance.z)};
  }
  const V3 radianceAtGround = radiance;  // before the bounce's sky
  if (ps.bounces > 0) {
    // sampleCosineHemisphere about the ground's normal.
    get2D(sampler, reversedIndex, dims::bounce(0), ux, uy);
    const F rb = sqrt(ux);
    sinCosTurn(uy, sine, cosine);
    const F zb = sqrt(max(splat(0.0f), 1.0f - ux));
    const V3 wi = toWorld(ps.groundT, ps.groundB, ps.groundN, V3{rb * cosine, rb * sine, zb});
    // intersect(): the box and Embree, then the ground; a bounce that meets either leaves the path.
    if (const I box = ~alone & mayHit(ps.boxLo, ps.boxHi, origin, wi); any(box))
      for (int k = 0; k < kLanes; ++k) {
        if (!box[k]) continue;
        setRay(ray, origin, wi, time, k);
        if (scene.intersectEmbree(ray, bodyHit[k])) bounced[k] = -1;
      }
    alone |= meetsGround(origin, wi) & ~alone;  // the ground is below an upward bounce; if not, trace decides
    bounced &= ~alone;
    // It escaped (unless `bounced`), with the albedo for throughput: Skylight::radiance.
    const F h = clamp(wi.y, splat(0.0f), splat(1.0f));
    const glm::vec3 &zen = ps.zenith, &hor = ps.horizon;
    radiance = {radiance.x + albedo.x * (hor.x + (zen.x - hor.x) * h), radiance.y + albedo.y * (hor.y + (zen.y - hor.y) * h),
                radiance.z + albedo.z * (hor.z + (zen.z - hor.z) * h)};
  }

  for (int k = 0; k < kLanes; ++k) {
    const std::uint32_t index = first + static_cast<std::uint32_t>(k);
    offsets[k].x = offsetX[k], offsets[k].y = offsetY[k];
    PathSample& s = out[k];
    if (seesBody[k]) {
      ++counts.camera;
      s = integrator.traceFrom(bodyHit[k], time[k], sampler, index, counts);
      continue;
    }
    if (alone[k]) {
      setRay(ray, camera, down, time, k);
      s = integrator.trace(ray, sampler, index, counts);
      continue;
    }
    ++counts.camera;
    counts.shadow += lit[k] ? 1u : 0u;
    counts.bounce += ps.bounces > 0 ? 1u : 0u;
    s.normal.x = 0.0f, s.normal.y = 1.0f, s.normal.z = 0.0f;
    s.albedo.x = albedo.x[k], s.albedo.y = albedo.y[k], s.albedo.z = albedo.z[k];
    s.depth = t[k];
    s.object = kGroundId;
    if (bounced[k]) {
      s.radiance.x = radianceAtGround.x[k], s.radiance.y = radianceAtGround.y[k], s.radiance.z = radianceAtGround.z[k];
      s.openGround = false;
      integrator.continuePath(bodyHit[k], 1, s.albedo, time[k], sampler, index, s, counts);
    } else {
      s.radiance.x = radiance.x[k], s.radiance.y = radiance.y[k], s.radiance.z = radiance.z[k];
      s.openGround = open[k] != 0;
    }
  }
}

}  // namespace

int tracePackets(const PacketScene& scene, const PixelSampler& sampler, int px, int py, std::uint32_t first, int count, PathSample* samples,
                 glm::vec2* offsets, RayCounts& counts) {
  int done = 0;
  for (; done + kLanes <= count; done += kLanes)
    tracePacket(scene, sampler, px, py, first + static_cast<std::uint32_t>(done), samples + done, offsets + done, counts);
  return done;
}
