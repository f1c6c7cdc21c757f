// Pixel coverage of an isolated capsule and sphere against their analytic projected areas under the
// orthographic camera: a capsule projects to a rectangle 2r × |b−a|⊥ plus a disc of radius r.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

double coveredArea(const FrameResult& frame) {
  double covered = 0.0;
  for (int y = 0; y < frame.film.height(); ++y)
    for (int x = 0; x < frame.film.width(); ++x) covered += frame.film.pixel(x, y)[Film::kA];
  return covered * frame.camera.pixelArea();
}

FrameResult render(const SceneDescription& scene) {
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  return renderFrame(traceable, scene, testing::settings(320, 240, 16, 0));
}

struct Case {
  const char* name;
  glm::dvec3 a, b;
  double radius, azimuth, elevation;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
};

class Silhouette : public ::testing::TestWithParam<Case> {};

TEST_P(Silhouette, CapsuleCoverageMatchesProjectedArea) {
  const Case c = GetParam();
  SceneDescription scene = testing::floatingObjects();
  scene.spheres.clear();
  scene.capsules = {{"capsule", c.a, c.b, c.radius, "white", ""}};
  scene.camera.target = (c.a + c.b) * 0.5;
  scene.camera.azimuth_deg = c.azimuth;
  scene.camera.elevation_deg = c.elevation;
  const FrameResult frame = render(scene);
  const glm::dvec3 axis = c.b - c.a;
  const glm::dvec3 view(frame.camera.forward());
  const double projectedLength = glm::length(axis - glm::dot(axis, view) * view);
  const double expected = 2.0 * c.radius * projectedLength + std::numbers::pi * c.radius * c.radius;
  EXPECT_NEAR(coveredArea(frame), expected, expected * 0.005);
}

INSTANTIATE_TEST_SUITE_P(Poses, Silhouette,
                         ::testing::Values(Case{"BenchView", {-0.5, 1.0, 0.0}, {0.5, 1.1, 0.0}, 0.1, -45, 30},
                                           Case{"SideOn", {0.0, 0.6, 0.0}, {0.0, 1.6, 0.0}, 0.07, 0, 0},
                                           Case{"Steep", {0.0, 1.0, -0.6}, {0.1, 1.2, 0.6}, 0.12, 30, 60},
                                           Case{"EndOn", {-0.5, 1.0, 0.0}, {0.5, 1.0, 0.0}, 0.1, 90, 0},
                                           Case{"Degenerate", {0.2, 1.0, 0.2}, {0.2, 1.0, 0.2}, 0.2, -45, 30}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Silhouette, SphereCoverageIsADisc) {
  SceneDescription scene = testing::floatingObjects();
  scene.capsules.clear();
  scene.spheres = {{"ball", {0.1, 1.0, -0.1}, 0.35, "white", ""}};
  EXPECT_NEAR(coveredArea(render(scene)), std::numbers::pi * 0.35 * 0.35, std::numbers::pi * 0.35 * 0.35 * 0.005);
}

}  // namespace
}  // namespace hashire::render
