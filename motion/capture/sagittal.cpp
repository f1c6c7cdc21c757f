#include "motion/capture/sagittal.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "base/user_error.h"

namespace hashire::motion {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// Angle of segment s in the sagittal plane (forward f, up u), from upward or downward vertical.
double fromUp(glm::dvec3 s, glm::dvec3 f) { return std::atan2(glm::dot(s, f), s.y) * kDegrees; }
double fromDown(glm::dvec3 s, glm::dvec3 f) { return std::atan2(glm::dot(s, f), -s.y) * kDegrees; }
double fromForward(glm::dvec3 s, glm::dvec3 f) { return std::atan2(s.y, glm::dot(s, f)) * kDegrees; }

}  // namespace

SagittalClip analyseClip(const BvhClip& clip, const CaptureSettings& settings) {
  const auto fail = [&](const std::string& message) { throw UserError(SourceLocation{clip.source, 0, 0, {}}, message); };
  const MarkerJoints& m = settings.joints;
  const int root = clip.require(m.root), head = clip.require(m.head);
  const int headTop = clip.find(m.head + "_End");
  const int rShoulder = clip.require(m.rightShoulder), lShoulder = clip.require(m.leftShoulder);
  const int rElbow = clip.require(m.rightElbow), rWrist = clip.require(m.rightWrist);
  const int rHip = clip.require(m.rightHip), rKnee = clip.require(m.rightKnee);
  const int rAnkle = clip.require(m.rightAnkle), rToe = clip.require(m.rightToe);
  const int lAnkle = clip.require(m.leftAnkle), lToe = clip.require(m.leftToe);
  if (headTop < 0) fail(fmt::format("joint '{}' has no End Site (the top of the head)", m.head));

  const int first = settings.skipFrames, count = clip.frameCount() - settings.skipFrames;
  if (count < 10) fail(fmt::format("only {} frames after skipping {}; need at least 10", std::max(count, 0), settings.skipFrames));

  std::vector<std::vector<glm::dvec3>> positions;
  positions.reserve(static_cast<std::size_t>(count));
  for (int f = 0; f < count; ++f) {
    auto p = jointPositions(clip, first + f);
    for (auto& x : p) x *= settings.metresPerUnit;
    positions.push_back(std::move(p));
  }

  SagittalClip out;
  out.source = clip.source;
  out.frameTime = clip.frameTime;
  glm::dvec3 travel = positions.back()[root] - positions.front()[root];
  travel.y = 0.0;
  const double distance = glm::length(travel);
  const double duration = clip.frameTime * (count - 1);
  if (distance < 0.05) fail(fmt::format("the root moves only {:.3f} m horizontally: no direction of travel", distance));
  out.forward = travel / distance;
  out.speedKmh = distance / duration * 3.6;

  out.groundHeight = 1e30;
  for (const auto& p : positions)
    for (int j : {rAnkle, rToe, lAnkle, lToe}) out.groundHeight = std::min(out.groundHeight, p[j].y);

  const glm::dvec3 f = out.forward;
  for (int i = 0; i < count; ++i) {
    const auto& p = positions[i];
    const glm::dvec3 shoulders = 0.5 * (p[rShoulder] + p[lShoulder]);
    SagittalFrame s;
    s.time = clip.frameTime * i;
    s.angles[kHead] = fromUp(p[headTop] - p[head], f);
    s.angles[kNeck] = fromUp(p[head] - shoulders, f);
    s.angles[kTrunk] = fromUp(shoulders - p[root], f);
    s.angles[kUpperArm] = fromDown(p[rElbow] - p[rShoulder], f);
    s.angles[kForearm] = fromDown(p[rWrist] - p[rElbow], f);
    s.angles[kThigh] = fromDown(p[rKnee] - p[rHip], f);
    s.angles[kShank] = fromDown(p[rAnkle] - p[rKnee], f);
    s.angles[kFoot] = fromForward(p[rToe] - p[rAnkle], f);
    s.rootForward = glm::dot(p[root] - positions.front()[root], f);
    s.rootHeight = p[root].y - out.groundHeight;
    s.rightAnkleHeight = p[rAnkle].y - out.groundHeight;
    s.rightToeHeight = p[rToe].y - out.groundHeight;
    s.leftAnkleHeight = p[lAnkle].y - out.groundHeight;
    s.leftToeHeight = p[lToe].y - out.groundHeight;
    out.frames.push_back(s);
  }
  return out;
}

}  // namespace hashire::motion
