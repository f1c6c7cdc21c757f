#include "sequence/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "base/check.h"
#include "motion/race/race.h"

namespace hashire::sequence {

using namespace hashire::motion;

namespace {

constexpr double kTargetHeightFraction = 0.55;  // of the body's height: the middle of the figure, a little up
constexpr double kFramingMargin = 1.15;         // the fixed view's size over the path's
constexpr double kPathSampleSeconds = 0.1;      // the path changes slowly: a turn takes ~0.5 s
constexpr double kBodyHalfWidth = 0.6;          // m: a runner's arms to either side of the waist, seen from any side

ObliqueOrthographicCamera scriptCamera(const ScriptSettings& settings) {
  ObliqueOrthographicCamera camera;
  camera.azimuth_deg = settings.cameraAzimuth;
  camera.elevation_deg = settings.cameraElevation;
  camera.view_height = settings.cameraViewHeight;
  return camera;
}

// The middle of the points' ground box, at height y.
glm::dvec3 middle(const std::vector<glm::dvec3>& points, double y) {
  glm::dvec3 lo = points.front(), hi = points.front();
  for (const auto& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return {0.5 * (lo.x + hi.x), y, 0.5 * (lo.z + hi.z)};
}

// The view height that holds every point, feet to head (0 to `height`) and `halfWidth` to either
// side (the arms' reach), seen from the camera, with a margin.
double framingHeight(const ObliqueOrthographicCamera& camera, const std::vector<glm::dvec3>& points, double height, double aspect,
                     double halfWidth = 0.0) {
  const CameraAxes axes = cameraAxes(camera);
  double halfHeight = 0.0;
  for (const auto& p : points)
    for (double y : {0.0, height}) {
      const glm::dvec3 d = glm::dvec3(p.x, y, p.z) - camera.target;
      halfHeight = std::max({halfHeight, std::abs(glm::dot(d, axes.up)), (std::abs(glm::dot(d, axes.right)) + halfWidth) / aspect});
    }
  return 2.0 * kFramingMargin * halfHeight;
}

}  // namespace

FrameCamera::FrameCamera(std::span<const Timeline> runners, double aspect, double topInset)
    : runners_(runners), aspect_(aspect), topInset_(std::clamp(topInset, 0.0, 0.8)) {
  HASHIRE_CHECK(!runners.empty(), "FrameCamera: no runners");
  const Timeline& first = runners.front();
  const ScriptSettings& settings = first.script().settings;
  if (runners.size() == 1) followed_ = &first;
  for (const auto& r : runners)
    if (!settings.cameraRunner.empty() && r.script().runner == settings.cameraRunner) followed_ = &r;
  fixed_ = scriptCamera(settings);
  if (settings.camera != "fixed") return;
  double height = 0.0;
  std::vector<glm::dvec3> path;
  for (const auto& r : runners) {
    height = std::max(height, r.body().height);
    for (double t = 0.0;; t += kPathSampleSeconds) {
      path.push_back(r.stateAt(std::min(t, r.duration())).position);
      if (t >= r.duration()) break;
    }
  }
  if (settings.cameraTarget) {
    fixed_.target = {(*settings.cameraTarget)[0], kTargetHeightFraction * height, (*settings.cameraTarget)[1]};
  } else {
    fixed_.target = middle(path, kTargetHeightFraction * height);
  }
  if (first.script().settingLines.count("camera_view_height")) return;  // the user's framing
  fixed_.view_height = std::max(framingHeight(fixed_, path, height, aspect), settings.cameraViewHeight);
}

ObliqueOrthographicCamera FrameCamera::at(double t) const {
  const ScriptSettings& settings = runners_.front().script().settings;
  if (settings.camera == "fixed") return fixed_;
  ObliqueOrthographicCamera camera = scriptCamera(settings);
  if (followed_) {
    const MotionState s = followed_->stateAt(t);
    camera.target = {s.position.x, kTargetHeightFraction * followed_->body().height, s.position.z};
    // Turning the world by the heading turns the camera's azimuth the other way (camera.cpp's convention).
    if (settings.cameraFollow == "heading") camera.azimuth_deg -= s.heading * 180.0 / std::numbers::pi;
    return camera;
  }
  // A whole race in view: the middle of the runners' ground points, as wide as they spread.
  std::vector<glm::dvec3> where;
  double height = 0.0;
  for (const auto& r : runners_) {
    where.push_back(r.stateAt(t).position);
    height = std::max(height, r.body().height);
  }
  camera.target = middle(where, kTargetHeightFraction * height);
  const double needed = std::max(framingHeight(camera, where, height, aspect_, kBodyHalfWidth), settings.cameraViewHeight);
  // Below a burn-in: the view grows to hold the runners in the rest of the image, and looks a
  // little higher so that they stand in the middle of that rest.
  camera.view_height = needed / (1.0 - topInset_);
  camera.target += cameraAxes(camera).up * (0.5 * topInset_ * camera.view_height);
  return camera;
}

SceneDescription frameScene(std::span<const Timeline> runners, const FrameCamera& camera, double t) {
  SceneDescription scene;
  const bool race = runners.size() > 1 || !runners.front().script().runner.empty();
  for (std::size_t i = 0; i < runners.size(); ++i) {
    const Timeline& r = runners[i];
    const std::size_t capsulesBefore = scene.capsules.size(), spheresBefore = scene.spheres.size();
    appendBodyGeometry(markers(r.poseAt(t), r.body()), r.body(), scene.capsules, scene.spheres);
    const std::string& name = r.script().runner;
    std::string suit = "body";
    if (const auto colour = raceColour(r, i)) {
      suit = name.empty() ? "suit" : name + "/suit";
      scene.materials[suit].albedo = {(*colour)[0], (*colour)[1], (*colour)[2]};
    }
    const auto own = [&](auto& object) {
      if (object.material == "body") object.material = suit;
      if (!race) return;
      object.name = name + "/" + object.name;
      object.group = name;
    };
    for (std::size_t k = capsulesBefore; k < scene.capsules.size(); ++k) own(scene.capsules[k]);
    for (std::size_t k = spheresBefore; k < scene.spheres.size(); ++k) own(scene.spheres[k]);
  }
  scene.camera = camera.at(t);
  return scene;
}

std::vector<SceneDescription> shutterScenes(std::span<const Timeline> runners, const FrameCamera& camera, double t, double shutterSeconds) {
  std::vector<SceneDescription> instants;
  const int n = shutterSeconds > 0.0 ? kShutterInstants : 1;
  for (int k = 0; k < n; ++k) {
    const double at = n == 1 ? t : t + shutterSeconds * (static_cast<double>(k) / (n - 1) - 0.5);
    instants.push_back(frameScene(runners, camera, at));
  }
  // One camera per frame, at the frame's own time.
  const auto frame = camera.at(t);
  for (auto& s : instants) s.camera = frame;
  return instants;
}

std::string runnerIdRanges(const SceneDescription& scene) {
  // Ids: 1 + capsule index, then the spheres after all capsules (SceneDescription::objectNames()).
  std::vector<std::pair<std::string, std::vector<std::pair<int, int>>>> ranges;
  int id = 1;
  const auto add = [&](const std::string& group) {
    if (group.empty()) return ++id, void();
    auto it = std::find_if(ranges.begin(), ranges.end(), [&](const auto& r) { return r.first == group; });
    if (it == ranges.end()) it = ranges.insert(ranges.end(), {group, {}});
    if (!it->second.empty() && it->second.back().second == id - 1)
      it->second.back().second = id;
    else
      it->second.push_back({id, id});
    ++id;
  };
  for (const auto& c : scene.capsules) add(c.group);
  for (const auto& s : scene.spheres) add(s.group);
  std::string out;
  for (const auto& [group, spans] : ranges) {
    out += (out.empty() ? "" : ";") + group + "=";
    for (std::size_t k = 0; k < spans.size(); ++k) out += fmt::format("{}{}-{}", k ? "," : "", spans[k].first, spans[k].second);
  }
  return out;
}

}  // namespace hashire::sequence
