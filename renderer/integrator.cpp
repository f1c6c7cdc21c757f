#include "renderer/integrator.h"

namespace hashire::render {

PathSample Integrator::trace(const Ray& cameraRay, const PixelSampler& sampler, std::uint32_t sampleIndex, RayCounts& counts) const {
  SurfaceHit hit;
  ++counts.camera;
  if (!scene_.intersect(cameraRay, hit)) {
    PathSample out;
    out.radiance = sky_.radiance(cameraRay.direction);
    return out;
  }
  return traceFrom(hit, cameraRay.time, sampler, sampleIndex, counts);
}

PathSample Integrator::traceFrom(const SurfaceHit& first, float time, const PixelSampler& sampler, std::uint32_t sampleIndex,
                                 RayCounts& counts) const {
  PathSample out;
  out.depth = first.t;
  out.object = first.object;
  out.normal = first.normal;
  out.openGround = first.object == kGroundId;
  continuePath(first, 0, glm::vec3(1.0f), time, sampler, sampleIndex, out, counts);
  return out;
}

void Integrator::continuePath(SurfaceHit hit, std::uint32_t vertex, glm::vec3 throughput, float time, const PixelSampler& sampler,
                              std::uint32_t sampleIndex, PathSample& out, RayCounts& counts) const {
  for (;; ++vertex) {
    const glm::vec3 albedo = albedo_.at(hit.object, hit.position);
    if (vertex == 0) out.albedo = albedo;
    const glm::vec3 origin = offsetFromSurface(hit.position, hit.normal);

    if (sun_.enabled()) {
      const glm::vec3 wi = sun_.sampleDirection(sampler.get2D(sampleIndex, dims::sun(vertex)));
      const float cosTheta = glm::dot(wi, hit.normal);
      if (cosTheta > 0.0f) {
        ++counts.shadow;
        if (!scene_.occluded(Ray{origin, wi, 0.0f, 1e30f, time}))
          out.radiance += throughput * albedo * (cosTheta / kPi) * sun_.irradiance();
        else
          out.openGround = false;
      }
    }
    if (vertex == static_cast<std::uint32_t>(bounces_)) break;

    const glm::vec3 wi = sampleCosineHemisphere(Frame(hit.normal), sampler.get2D(sampleIndex, dims::bounce(vertex)));
    throughput *= albedo;
    ++counts.bounce;
    if (!scene_.intersect(Ray{origin, wi, 0.0f, 1e30f, time}, hit)) {
      out.radiance += throughput * sky_.radiance(wi);
      break;
    }
    out.openGround = false;
  }
}

}  // namespace hashire::render
