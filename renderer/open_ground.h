#pragma once
// The ground under open sky as a control variate for adaptive sampling (docs/renderer.md, "Adaptive
// sampling").
//
// A camera sample that meets the ground, is not shadowed and whose bounce escapes returns
// albedo(p)·(sun(u_sun) + sky(u_bounce)), and the expectation of that over a pixel is known:
// the filtered checker (filtered_checker.h) times the sun's mean cosine term over its disc times the
// sky's cosine-weighted mean. A pixel then estimates
//     expected(pixel) + mean over samples of (sample − model(sample)),
// which is unbiased whatever the samples meet, and whose second term is exactly 0 for every sample
// that is the open ground (PathSample::openGround): such pixels are noise-free but for the
// shadows and the bounces that meet the body. It is used only where no camera ray of the pixel's
// footprint can meet the body's box (every sample then meets the ground), and only when the whole
// sun disc is above the horizon.

#include <optional>

#include <glm/vec3.hpp>

#include "geometry/scene_description.h"
#include "renderer/camera.h"
#include "renderer/filtered_checker.h"
#include "renderer/sampler.h"
#include "renderer/shading.h"
#include "renderer/traceable_scene.h"

namespace hashire::render {

class OpenGround {
 public:
  // Radiance and first-hit albedo: of one sample, or expected over a pixel.
  struct Value {
    glm::vec3 radiance{0.0f}, albedo{0.0f};
  };

  // Empty when the model does not apply to the scene (no ground, a camera not looking down, a sun
  // partly below the horizon).
  static std::optional<OpenGround> make(const SceneDescription& desc, const OrthographicCamera& camera, const Bounds& body, int width, int height,
                                        int bounces);

  // Whether every camera ray of the pixel's filter footprint meets the ground and cannot meet the body.
  bool covers(int px, int py) const;
  // How the pixel's film positions map to the ground (exact, in double).
  FilmToGround footprint(int px, int py) const;
  // The expectation over the pixel's footprint; empty where the checker is too fine to integrate.
  std::optional<Value> expected(int px, int py) const;
  // What the open ground returns for this camera sample: the same ground point and the same sun and
  // bounce directions as Integrator::trace, with the body taken away.
  Value sample(const Ray& cameraRay, const PixelSampler& sampler, std::uint32_t sampleIndex) const;

 private:
  OpenGround(const SceneDescription& desc, const OrthographicCamera& camera, int width, int height, int bounces);

  OrthographicCamera camera_;
  SurfaceAlbedo albedo_;
  Sunlight sun_;
  Skylight sky_;
  int width_, height_, bounces_;
  glm::dvec3 groundAlbedo_, checkerAlbedo_;
  double checkerSize_;
  glm::dvec3 meanLight_;                                             // sun plus sky, expected, on a unit-albedo ground point
  float bodyLo_[2] = {1e30f, 1e30f}, bodyHi_[2] = {-1e30f, -1e30f};  // the body's box on the film, pixels
};

}  // namespace hashire::render
