#pragma once
// Unidirectional path tracing for diffuse surfaces under a sun and a sky: at every path vertex the sun
// is sampled directly (one shadow ray), then a cosine-weighted bounce continues the path; a bounce
// that escapes picks up the sky. Radiance is linear, in the units of the sun's irradiance.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "renderer/sampler.h"
#include "renderer/shading.h"
#include "renderer/traceable_scene.h"

namespace hashire::render {

struct RayCounts {
  std::uint64_t camera = 0, shadow = 0, bounce = 0;
  std::uint64_t total() const { return camera + shadow + bounce; }
  RayCounts& operator+=(const RayCounts& o) {
    camera += o.camera, shadow += o.shadow, bounce += o.bounce;
    return *this;
  }
};

inline double millions(std::uint64_t n) { return static_cast<double>(n) * 1e-6; }

// One camera sample: its radiance and what the first surface was (for the AOVs).
struct PathSample {
  glm::vec3 radiance{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec3 albedo{0.0f};
  float depth = 0.0f;
  int object = kNoObject;
  // The path was the ground under open sky: it met the ground first, its sun sample there was not
  // shadowed and its bounce there (if any) escaped. Such a sample is exactly what OpenGround predicts.
  bool openGround = false;
};

class Integrator {
 public:
  Integrator(const TraceableScene& scene, const SceneDescription& desc, int bounces)
      : scene_(scene), albedo_(desc), sun_(desc.sun), sky_(desc.sky), bounces_(bounces) {}

  PathSample trace(const Ray& cameraRay, const PixelSampler& sampler, std::uint32_t sampleIndex, RayCounts& counts) const;
  // trace once the camera ray's hit is known (`time`: the ray's).
  PathSample traceFrom(const SurfaceHit& first, float time, const PixelSampler& sampler, std::uint32_t sampleIndex, RayCounts& counts) const;

  // trace's loop from the path's vertex-th hit, `out` holding what the vertices before it gave (the
  // packet kernel hands a lane over with it, packet/kernel.inl).
  void continuePath(SurfaceHit hit, std::uint32_t vertex, glm::vec3 throughput, float time, const PixelSampler& sampler, std::uint32_t sampleIndex,
                    PathSample& out, RayCounts& counts) const;

  const TraceableScene& scene() const { return scene_; }
  const SurfaceAlbedo& albedo() const { return albedo_; }
  const Sunlight& sun() const { return sun_; }
  const Skylight& sky() const { return sky_; }
  int bounces() const { return bounces_; }

 private:
  const TraceableScene& scene_;
  SurfaceAlbedo albedo_;
  Sunlight sun_;
  Skylight sky_;
  int bounces_;
};

// Secondary rays start a little off the surface so that they do not hit it again; the offset grows
// with the coordinates because float spacing does.
inline glm::vec3 offsetFromSurface(glm::vec3 p, glm::vec3 n) {
  const float scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1.0f});
  return p + n * (2e-5f * scale);
}

}  // namespace hashire::render
