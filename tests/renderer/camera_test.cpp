#include "renderer/camera.h"
#include "renderer/render_frame.h"
#include "test_scenes.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace hashire::render {
namespace {

void expectNear(glm::vec3 a, glm::vec3 b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Camera, LooksAlongTheSchemaDirection) {
  ObliqueOrthographicCamera desc;
  desc.azimuth_deg = -45;
  desc.elevation_deg = 30;
  const OrthographicCamera cam(desc, 1280, 720, 10.0f);
  const float el = glm::radians(30.0f), az = glm::radians(-45.0f);
  const glm::vec3 towardsCamera(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az));
  expectNear(cam.forward(), -towardsCamera);
  EXPECT_NEAR(glm::dot(cam.right(), cam.up()), 0.0f, 1e-6f);
  EXPECT_NEAR(cam.right().y, 0.0f, 1e-6f);  // horizon stays level
  EXPECT_GT(cam.up().y, 0.0f);              // world up is image up
}

TEST(Camera, TargetIsAtTheImageCentreAndViewHeightIsExact) {
  ObliqueOrthographicCamera desc;
  desc.target = {1.0, 0.5, -2.0};
  desc.view_height = 3.0;
  const OrthographicCamera cam(desc, 400, 200, 10.0f);
  const Ray centre = cam.generate({200.0f, 100.0f});
  // The centre ray passes through the target.
  const glm::vec3 toTarget = glm::vec3(desc.target) - centre.origin;
  expectNear(glm::normalize(toTarget), centre.direction);
  // Top and bottom edges are view_height apart; the width follows the aspect.
  EXPECT_NEAR(glm::length(cam.generate({200, 0}).origin - cam.generate({200, 200}).origin), 3.0f, 1e-5f);
  EXPECT_NEAR(glm::length(cam.generate({0, 100}).origin - cam.generate({400, 100}).origin), 6.0f, 1e-5f);
  // A point higher in the world is higher in the image (smaller y).
  EXPECT_GT(glm::dot(cam.generate({200, 10}).origin - centre.origin, glm::vec3(0, 1, 0)), 0.0f);
}

TEST(Camera, WorldToCameraPutsTheTargetOnTheAxis) {
  ObliqueOrthographicCamera desc;
  const OrthographicCamera cam(desc, 640, 360, 12.0f);
  const glm::vec4 p = cam.worldToCamera() * glm::vec4(glm::vec3(desc.target), 1.0f);
  EXPECT_NEAR(p.x, 0.0f, 1e-5f);
  EXPECT_NEAR(p.y, 0.0f, 1e-5f);
  EXPECT_NEAR(p.z, -12.0f, 1e-4f);  // looking down −z, 12 m in front of the ray-start plane
}

// A tall view (a fixed camera framing a 40 m path) starts its lowest rays far below the target: they
// must still start above the ground, or the bottom of the frame shows sky where the ground is.
TEST(Camera, ATallViewSeesTheGroundToItsBottomRow) {
  SceneDescription scene = testing::floatingObjects();
  scene.ground.enabled = true;
  scene.ground.albedo = scene.ground.checker_albedo = glm::dvec3(0.5);
  for (double viewHeight : {3.0, 40.0, 400.0}) {
    scene.camera.view_height = viewHeight;
    EmbreeDevice device;
    TraceableScene traceable(device, scene);
    const FrameResult frame = renderFrame(traceable, scene, testing::settings(64, 36, 1, 0));
    for (int x = 0; x < frame.film.width(); ++x)
      EXPECT_NEAR(frame.film.pixel(x, frame.film.height() - 1)[Film::kAlbedo], 0.5f, 1e-3f) << viewHeight << " m, column " << x;
  }
}

}  // namespace
}  // namespace hashire::render
