// Known answers for the light transport.

#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

RenderSettings small(int spp, int bounces) { return testing::settings(96, 64, spp, bounces); }

// A convex object under a constant sky of radiance 1 never sees itself, so with albedo ρ every pixel
// is exactly ρ (object) or 1 (sky): any energy lost to self-intersection or a wrong pdf shows here.
// One object at a time: two could see each other.
class ConvexFurnace : public ::testing::TestWithParam<bool> {};

TEST_P(ConvexFurnace, ReflectsExactlyItsAlbedoUnderAUniformSky) {
  SceneDescription scene = testing::floatingObjects("grey");
  scene.materials["grey"] = Material{glm::dvec3(0.5)};
  if (GetParam())
    scene.spheres.clear();
  else
    scene.capsules.clear();
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const Film film = renderFrame(traceable, scene, small(16, 1)).film;
  int objectPixels = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const float* p = film.pixel(x, y);
      const float coverage = p[Film::kA];
      const float expected = coverage * 0.5f + (1.0f - coverage) * 1.0f;  // per-sample exact, so the mix is exact
      ASSERT_NEAR(p[Film::kR], expected, 1e-5f) << "pixel " << x << "," << y;
      objectPixels += coverage == 1.0f;
    }
  EXPECT_GT(objectPixels, 50);  // the test saw the object
}

INSTANTIATE_TEST_SUITE_P(Shapes, ConvexFurnace, ::testing::Values(true, false), [](const auto& p) { return p.param ? "Capsule" : "Sphere"; });

// With the ground and the body all white (albedo 1) under a sky of 1, the exact radiance is 1
// everywhere; enough bounces must converge to it (energy is neither lost nor created).
TEST(Furnace, WhiteWorldConvergesToSkyRadiance) {
  SceneDescription scene = testing::floatingObjects();
  scene.ground.enabled = true;
  scene.ground.albedo = scene.ground.checker_albedo = glm::dvec3(1.0);
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const Film film = renderFrame(traceable, scene, small(16, 48)).film;
  double sum = 0.0, objectSum = 0.0;
  int objectCount = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      sum += film.pixel(x, y)[Film::kG];
      if (film.pixel(x, y)[Film::kId] > 0) objectSum += film.pixel(x, y)[Film::kG], ++objectCount;
    }
  EXPECT_NEAR(sum / (film.width() * film.height()), 1.0, 0.01);
  ASSERT_GT(objectCount, 100);
  EXPECT_NEAR(objectSum / objectCount, 1.0, 0.02);
}

// Ground alone under the sun only: L = ρ/π · E · E[cos], and over a uniform cone of half-angle α about
// the sun's axis, E[cos] = cosθ_axis · (1 + cos α) / 2.
TEST(Furnace, SunlitGroundMatchesTheAnalyticRadiance) {
  SceneDescription scene;
  scene.sky.zenith = scene.sky.horizon = glm::dvec3(0.0);
  scene.ground.albedo = scene.ground.checker_albedo = glm::dvec3(0.8);
  scene.sun.irradiance = glm::dvec3(2.0);
  scene.sun.direction = {0.45, 1.0, 0.35};
  scene.sun.angular_diameter_deg = 10.0;
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const Film film = renderFrame(traceable, scene, small(16, 1)).film;
  const double cosAxis = 1.0 / glm::length(scene.sun.direction);
  const double expected = 0.8 / std::numbers::pi * 2.0 * cosAxis * (1.0 + std::cos(glm::radians(5.0))) / 2.0;
  double sum = 0.0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) sum += film.pixel(x, y)[Film::kB];
  EXPECT_NEAR(sum / (film.width() * film.height()), expected, expected * 1e-3);
}

}  // namespace
}  // namespace hashire::render
