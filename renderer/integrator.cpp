#include "renderer/integrator.h"

namespace hashire::render {

PathSample Integrator::trace(const Ray& cameraRay, const PixelSampler& sampler, std::uint32_t sampleIndex, RayCounts& counts) const {
  PathSample out;
  SurfaceHit hit;
  ++counts.camera;
  if (!scene_.intersect(cameraRay, hit)) {
    out.radiance = sky_.radiance(cameraRay.direction);
    return out;
  }
  out.depth = hit.t;
  out.object = hit.object;
  out.normal = hit.normal;
  out.openGround = hit.object == kGroundId;

  glm::vec3 throughput(1.0f);
  for (std::uint32_t vertex = 0;; ++vertex) {
    const glm::vec3 albedo = albedo_.at(hit.object, hit.position);
    if (vertex == 0) out.albedo = albedo;
    const glm::vec3 origin = offsetFromSurface(hit.position, hit.normal);

    if (sun_.enabled()) {
      const glm::vec3 wi = sun_.sampleDirection(sampler.get2D(sampleIndex, dims::sun(vertex)));
      const float cosTheta = glm::dot(wi, hit.normal);
      if (cosTheta > 0.0f) {
        ++counts.shadow;
        if (!scene_.occluded(Ray{origin, wi, 0.0f, 1e30f, cameraRay.time}))
          out.radiance += throughput * albedo * (cosTheta / kPi) * sun_.irradiance();
        else
          out.openGround = false;
      }
    }
    if (vertex == static_cast<std::uint32_t>(bounces_)) break;

    const glm::vec3 wi = sampleCosineHemisphere(Frame(hit.normal), sampler.get2D(sampleIndex, dims::bounce(vertex)));
    throughput *= albedo;
    ++counts.bounce;
    if (!scene_.intersect(Ray{origin, wi, 0.0f, 1e30f, cameraRay.time}, hit)) {
      out.radiance += throughput * sky_.radiance(wi);
      break;
    }
    out.openGround = false;
  }
  return out;
}

}  // namespace hashire::render
