#pragma once
// Small scenes with known answers, shared by the renderer tests.

#include "geometry/scene_description.h"
#include "renderer/render_settings.h"

namespace hashire::testing {

// One capsule and one sphere in empty space (no ground), a constant sky and no sun: the furnace.
inline SceneDescription floatingObjects(const std::string& material = "white") {
  SceneDescription s;
  s.ground.enabled = false;
  s.sun.irradiance = glm::dvec3(0.0);
  s.sky.zenith = s.sky.horizon = glm::dvec3(1.0);
  s.capsules.push_back({"limb", {-0.5, 0.8, 0.1}, {0.4, 1.2, -0.2}, 0.15, material, ""});
  s.spheres.push_back({"head", {0.3, 1.5, 0.3}, 0.2, material, ""});
  s.camera.target = {0.0, 1.1, 0.0};
  s.camera.view_height = 2.0;
  return s;
}

inline render::RenderSettings settings(int width, int height, int spp, int bounces, int threads = 0) {
  render::RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  s.bounces = bounces;
  s.threads = threads;
  return s;
}

}  // namespace hashire::testing
