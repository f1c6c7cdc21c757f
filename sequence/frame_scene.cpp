#include "sequence/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace hashire::sequence {

using namespace hashire::motion;

namespace {

constexpr double kTargetHeightFraction = 0.55;  // of the body's height: the middle of the figure, a little up
constexpr double kFramingMargin = 1.15;         // the fixed view's size over the path's
constexpr double kPathSampleSeconds = 0.1;      // the path changes slowly: a turn takes ~0.5 s

ObliqueOrthographicCamera scriptCamera(const ScriptSettings& settings) {
  ObliqueOrthographicCamera camera;
  camera.azimuth_deg = settings.cameraAzimuth;
  camera.elevation_deg = settings.cameraElevation;
  camera.view_height = settings.cameraViewHeight;
  return camera;
}

}  // namespace

FrameCamera::FrameCamera(const Timeline& timeline, double aspect) : timeline_(timeline) {
  const ScriptSettings& settings = timeline.script().settings;
  const double height = timeline.body().height;
  fixed_ = scriptCamera(settings);
  if (settings.camera != "fixed") return;
  std::vector<glm::dvec3> path;
  for (double t = 0.0;; t += kPathSampleSeconds) {
    path.push_back(timeline.stateAt(std::min(t, timeline.duration())).position);
    if (t >= timeline.duration()) break;
  }
  if (settings.cameraTarget) {
    fixed_.target = {(*settings.cameraTarget)[0], kTargetHeightFraction * height, (*settings.cameraTarget)[1]};
  } else {
    glm::dvec3 lo = path.front(), hi = path.front();
    for (const auto& p : path) lo = glm::min(lo, p), hi = glm::max(hi, p);
    fixed_.target = {0.5 * (lo.x + hi.x), kTargetHeightFraction * height, 0.5 * (lo.z + hi.z)};
  }
  if (timeline.script().settingLines.count("camera_view_height")) return;  // the user's framing
  // The view's half-height must hold every point of the path, feet to head, seen from the camera.
  const CameraAxes axes = cameraAxes(fixed_);
  double halfHeight = 0.0;
  for (const auto& p : path)
    for (double y : {0.0, height}) {
      const glm::dvec3 d = glm::dvec3(p.x, y, p.z) - fixed_.target;
      halfHeight = std::max({halfHeight, std::abs(glm::dot(d, axes.up)), std::abs(glm::dot(d, axes.right)) / aspect});
    }
  fixed_.view_height = std::max(2.0 * kFramingMargin * halfHeight, settings.cameraViewHeight);
}

ObliqueOrthographicCamera FrameCamera::at(double t) const {
  const ScriptSettings& settings = timeline_.script().settings;
  if (settings.camera == "fixed") return fixed_;
  const MotionState s = timeline_.stateAt(t);
  ObliqueOrthographicCamera camera = scriptCamera(settings);
  camera.target = {s.position.x, kTargetHeightFraction * timeline_.body().height, s.position.z};
  // Turning the world by the heading turns the camera's azimuth the other way (camera.cpp's convention).
  if (settings.cameraFollow == "heading") camera.azimuth_deg -= s.heading * 180.0 / std::numbers::pi;
  return camera;
}

SceneDescription frameScene(const Timeline& timeline, const FrameCamera& camera, double t) {
  SceneDescription scene;
  appendBodyGeometry(markers(timeline.poseAt(t), timeline.body()), timeline.body(), scene.capsules, scene.spheres);
  scene.camera = camera.at(t);
  return scene;
}

std::vector<SceneDescription> shutterScenes(const Timeline& timeline, const FrameCamera& camera, double t, double shutterSeconds) {
  std::vector<SceneDescription> instants;
  const int n = shutterSeconds > 0.0 ? kShutterInstants : 1;
  for (int k = 0; k < n; ++k) {
    const double at = n == 1 ? t : t + shutterSeconds * (static_cast<double>(k) / (n - 1) - 0.5);
    instants.push_back(frameScene(timeline, camera, at));
  }
  // One camera per frame, at the frame's own time.
  const auto frame = camera.at(t);
  for (auto& s : instants) s.camera = frame;
  return instants;
}

}  // namespace hashire::sequence
