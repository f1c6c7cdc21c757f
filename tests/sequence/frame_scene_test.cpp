// The script's camera over a film: a fixed camera frames the whole path (or looks where it is told),
// a tracking camera may turn with the runner.

#include "sequence/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "base/user_error.h"
#include "motion/script/script.h"
#include "sequence/model_loading.h"

namespace hashire::sequence {
namespace {

struct Film {
  motion::Script script;
  motion::Timeline timeline;
  explicit Film(const std::string& text)
      : script(motion::parseScript(text, "camera.txt")),
        timeline(script, loadRunningModel(kDefaultModelDir, "default"), loadJumpingModel(kDefaultModelDir)) {}
};

// Where a world point falls in the view, in units of the view's half-height and half-width.
glm::dvec2 inView(const ObliqueOrthographicCamera& camera, double aspect, const glm::dvec3& p) {
  const CameraAxes axes = cameraAxes(camera);
  const glm::dvec3 d = p - camera.target;
  return {glm::dot(d, axes.right) / (0.5 * camera.view_height * aspect), glm::dot(d, axes.up) / (0.5 * camera.view_height)};
}

constexpr const char* kLongRun = "speed = 14\ncamera = fixed\n0 走れ\n3 045左折\n6 右折\n9 跳躍\n12 停止\n";

TEST(FrameCamera, AFixedCameraFramesTheWholePathFeetToHead) {
  for (double aspect : {16.0 / 9.0, 1.0, 0.5}) {
    const Film film(kLongRun);
    const FrameCamera camera(film.timeline, aspect);
    const ObliqueOrthographicCamera first = camera.at(0.0);
    double widest = 0.0;
    for (double t = 0.0; t <= film.timeline.duration(); t += 0.25) {
      const ObliqueOrthographicCamera now = camera.at(t);
      EXPECT_EQ(now.target, first.target);  // it does not move
      EXPECT_EQ(now.view_height, first.view_height);
      const glm::dvec3 p = film.timeline.stateAt(t).position;
      for (double y : {0.0, film.timeline.body().height}) {
        const glm::dvec2 v = inView(now, aspect, {p.x, y, p.z});
        EXPECT_LE(std::abs(v.x), 1.0) << aspect << " at " << t << " s";
        EXPECT_LE(std::abs(v.y), 1.0) << aspect << " at " << t << " s";
        widest = std::max({widest, std::abs(v.x), std::abs(v.y)});
      }
    }
    // Framed, not merely containing: the path reaches close to an edge (the margin is 15 %).
    EXPECT_GT(widest, 0.8) << aspect;
    EXPECT_GT(first.view_height, 10.0);  // a 12 s run at 14 km/h covers more than 40 m
  }
}

TEST(FrameCamera, AFixedCameraLooksWhereItIsToldAndAsWideAsItIsTold) {
  const Film told("camera = fixed\ncamera_target = 5, -2\ncamera_view_height = 6\n0 走れ\n4 停止\n");
  const ObliqueOrthographicCamera c = FrameCamera(told.timeline, 16.0 / 9.0).at(2.0);
  EXPECT_EQ(c.target.x, 5.0);
  EXPECT_EQ(c.target.z, -2.0);
  EXPECT_EQ(c.view_height, 6.0);
  // Told where to look but not how wide: framed around that point, so the path still fits.
  const Film aimed("camera = fixed\ncamera_target = 0, 0\n0 走れ\n4 停止\n");
  const FrameCamera aimedCamera(aimed.timeline, 16.0 / 9.0);
  const glm::dvec3 end = aimed.timeline.stateAt(aimed.timeline.duration()).position;
  EXPECT_LE(std::abs(inView(aimedCamera.at(0.0), 16.0 / 9.0, end).x), 1.0);
}

TEST(FrameCamera, TheTrackingCameraTurnsWithTheRunnerWhenToldTo) {
  const Film world("speed = 12\n0 走れ\n1 右折\n");
  const Film heading("speed = 12\ncamera_follow = heading\n0 走れ\n1 右折\n");
  const FrameCamera worldCamera(world.timeline, 1.0), headingCamera(heading.timeline, 1.0);
  // The runner's forward direction, seen by each camera: constant when following the heading.
  const auto seen = [](const FrameCamera& camera, const motion::Timeline& t, double at) {
    const double h = t.stateAt(at).heading;
    return glm::dot(glm::dvec3(std::cos(h), 0.0, -std::sin(h)), cameraAxes(camera.at(at)).right);
  };
  const double before = seen(headingCamera, heading.timeline, 0.9), after = seen(headingCamera, heading.timeline, 3.5);
  EXPECT_NEAR(before, after, 1e-9);
  EXPECT_GT(std::abs(seen(worldCamera, world.timeline, 0.9) - seen(worldCamera, world.timeline, 3.5)), 0.5);
  // Both look at the runner.
  const glm::dvec3 p = heading.timeline.stateAt(3.5).position;
  EXPECT_DOUBLE_EQ(headingCamera.at(3.5).target.x, p.x);
  EXPECT_DOUBLE_EQ(headingCamera.at(3.5).target.z, p.z);
  EXPECT_NEAR(headingCamera.at(3.5).azimuth_deg, -45.0 + 90.0, 0.01);  // a right turn of 90°: heading −90°, nearly settled
}

TEST(FrameCamera, SettingsTheCameraWouldIgnoreAreRefused) {
  const auto errorOf = [](const std::string& text) {
    try {
      motion::parseScript(text, "c.txt");
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(errorOf("camera_target = 1, 2\n0 走れ\n"), "c.txt:1:1: camera_target is for camera = fixed (the tracking camera looks at the runner)");
  EXPECT_EQ(errorOf("camera = fixed\ncamera_follow = heading\n0 走れ\n"),
            "c.txt:2:1: camera_follow is for camera = tracking (a fixed camera does not move)");
  EXPECT_NE(errorOf("camera = fixed\ncamera_target = 1\n0 走れ\n").find("c.txt:2:17: camera_target: expected x, z: two numbers of metres"),
            std::string::npos)
      << errorOf("camera = fixed\ncamera_target = 1\n0 走れ\n");
  EXPECT_NE(errorOf("camera_follow = runner\n0 走れ\n").find("camera_follow: expected world or heading"), std::string::npos);
  EXPECT_EQ(errorOf("camera = fixed\ncamera_target = １．５，　－２\n0 走れ\n"), "(no error)");  // as an input method types it
}

}  // namespace
}  // namespace hashire::sequence
