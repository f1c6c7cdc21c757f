#include "motion/capture/sagittal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "base/user_error.h"

namespace hashire::motion {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// A segment whose projection on the sagittal plane is shorter than this fraction of its length (an arm
// raised sideways) has no meaningful sagittal angle: such frames are bridged by interpolation.
constexpr double kMinSagittalFraction = 0.3;

double sagittalFraction(glm::dvec3 s, glm::dvec3 f) {
  const double len = glm::length(s);
  return len > 0.0 ? std::hypot(glm::dot(s, f), s.y) / len : 0.0;
}

// The foot's angle from the shank's direction (knee to ankle), forward-positive: 90° at a neutral
// ankle, less when dorsiflexed, more when the toes point (180° along the shank). Real ankles stay
// within about [70°, 150°]; the limits leave a wide margin for marker error.
constexpr double kAnkleMinDeg = 40.0, kAnkleMaxDeg = 200.0;
bool plausibleAnkle(double shankFromDownDeg, double footFromForwardDeg) {
  double r = footFromForwardDeg - (shankFromDownDeg - 90.0);
  r -= 360.0 * std::floor((r + 90.0) / 360.0);  // into [−90, 270)
  return r >= kAnkleMinDeg && r <= kAnkleMaxDeg;
}

// Makes one angle's series continuous: unwraps atan2's ±180° jumps between reliable frames and
// interpolates linearly across unreliable ones (holding the nearest reliable value at the ends).
void repairSeries(std::vector<double>& angle, const std::vector<bool>& reliable) {
  std::vector<std::size_t> good;
  for (std::size_t i = 0; i < angle.size(); ++i)
    if (reliable[i]) good.push_back(i);
  if (good.empty()) return;
  for (std::size_t k = 1; k < good.size(); ++k) {
    double& a = angle[good[k]];
    a -= 360.0 * std::round((a - angle[good[k - 1]]) / 360.0);
  }
  for (std::size_t i = 0; i < good.front(); ++i) angle[i] = angle[good.front()];
  for (std::size_t i = good.back() + 1; i < angle.size(); ++i) angle[i] = angle[good.back()];
  for (std::size_t k = 1; k < good.size(); ++k)
    for (std::size_t i = good[k - 1] + 1; i < good[k]; ++i) {
      const double w = static_cast<double>(i - good[k - 1]) / static_cast<double>(good[k] - good[k - 1]);
      angle[i] = (1.0 - w) * angle[good[k - 1]] + w * angle[good[k]];
    }
}

// Angle of segment s in the sagittal plane (forward f, up u), from upward or downward vertical.
double fromUp(glm::dvec3 s, glm::dvec3 f) { return std::atan2(glm::dot(s, f), s.y) * kDegrees; }
double fromDown(glm::dvec3 s, glm::dvec3 f) { return std::atan2(glm::dot(s, f), -s.y) * kDegrees; }
double fromForward(glm::dvec3 s, glm::dvec3 f) { return std::atan2(s.y, glm::dot(s, f)) * kDegrees; }

// The foot angle while the right foot is flat: the median over the frames in which its ankle and toe
// are both within kFlatFootMetres of their lowest, or, if no frame has both, at the frame closest to it.
double flatFootAngle(const std::vector<SagittalFrame>& frames) {
  double ankleLow = 1e30, toeLow = 1e30;
  for (const auto& f : frames) ankleLow = std::min(ankleLow, f.rightAnkleHeight), toeLow = std::min(toeLow, f.rightToeHeight);
  std::vector<double> flat;
  std::size_t closest = 0;
  double best = 1e30;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double a = frames[i].rightAnkleHeight - ankleLow, t = frames[i].rightToeHeight - toeLow;
    if (a < kFlatFootMetres && t < kFlatFootMetres) flat.push_back(frames[i].angles[kFoot]);
    if (a + t < best) best = a + t, closest = i;
  }
  if (flat.empty()) return frames[closest].angles[kFoot];
  std::nth_element(flat.begin(), flat.begin() + static_cast<std::ptrdiff_t>(flat.size() / 2), flat.end());
  return flat[flat.size() / 2];
}

}  // namespace

SagittalClip analyseClip(const BvhClip& clip, const CaptureSettings& settings) {
  const auto fail = [&](const std::string& message) { throw UserError(SourceLocation{clip.source, 0, 0, {}}, message); };
  const MarkerJoints& m = settings.joints;
  (void)clip.require(m.root);
  const int head = clip.require(m.head);
  const int headTop = clip.find(m.head + "_End");
  const int rShoulder = clip.require(m.rightShoulder), lShoulder = clip.require(m.leftShoulder);
  const int rElbow = clip.require(m.rightElbow), rWrist = clip.require(m.rightWrist);
  const int rHip = clip.require(m.rightHip), lHip = clip.require(m.leftHip), rKnee = clip.require(m.rightKnee);
  const int rAnkle = clip.require(m.rightAnkle), rToe = clip.require(m.rightToe);
  const int lAnkle = clip.require(m.leftAnkle), lToe = clip.require(m.leftToe);
  if (headTop < 0) fail(fmt::format("joint '{}' has no End Site (the top of the head)", m.head));

  const int first = settings.skipFrames, count = clip.frameCount() - settings.skipFrames;
  if (count < 10) fail(fmt::format("only {} frames after skipping {}; need at least 10", std::max(count, 0), settings.skipFrames));

  std::vector<std::vector<glm::dvec3>> positions;
  positions.reserve(static_cast<std::size_t>(count));
  const int waist = static_cast<int>(clip.joints.size());  // appended: the hip-joint midpoint
  for (int f = 0; f < count; ++f) {
    auto p = jointPositions(clip, first + f);
    for (auto& x : p) x *= settings.metresPerUnit;
    p.push_back(0.5 * (p[rHip] + p[lHip]));
    positions.push_back(std::move(p));
  }
  const int root = waist;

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

  for (const auto& p : positions) out.legLength += glm::length(p[rKnee] - p[rHip]) + glm::length(p[rAnkle] - p[rKnee]);
  out.legLength /= static_cast<double>(positions.size());
  const glm::dvec3 f = out.forward;
  std::array<std::vector<bool>, kAngleCount> reliable;
  for (int i = 0; i < count; ++i) {
    const auto& p = positions[i];
    const glm::dvec3 shoulders = 0.5 * (p[rShoulder] + p[lShoulder]);
    SagittalFrame s;
    s.time = clip.frameTime * i;
    const std::array<glm::dvec3, kAngleCount> segments = {p[headTop] - p[head],  p[head] - shoulders, shoulders - p[root],  p[rElbow] - p[rShoulder],
                                                          p[rWrist] - p[rElbow], p[rKnee] - p[rHip],  p[rAnkle] - p[rKnee], p[rToe] - p[rAnkle]};
    for (int a = 0; a < kAngleCount; ++a) {
      const glm::dvec3 seg = segments[a];
      s.angles[a] = a <= kTrunk ? fromUp(seg, f) : a == kFoot ? fromForward(seg, f) : fromDown(seg, f);
      reliable[a].push_back(sagittalFraction(seg, f) >= kMinSagittalFraction);
    }
    // A foot folded back against its shank is a reconstruction artefact, not an ankle (104_06's swing
    // shows it for four frames): such frames are bridged like an arm raised sideways.
    if (!plausibleAnkle(s.angles[kShank], s.angles[kFoot])) reliable[kFoot].back() = false;
    s.rootForward = glm::dot(p[root] - positions.front()[root], f);
    s.rootHeight = p[root].y - out.groundHeight;
    s.rightAnkleHeight = p[rAnkle].y - out.groundHeight;
    s.rightToeHeight = p[rToe].y - out.groundHeight;
    s.leftAnkleHeight = p[lAnkle].y - out.groundHeight;
    s.leftToeHeight = p[lToe].y - out.groundHeight;
    s.rightAnkleForward = glm::dot(p[rAnkle] - positions.front()[root], f);
    s.leftAnkleForward = glm::dot(p[lAnkle] - positions.front()[root], f);
    out.frames.push_back(s);
  }
  for (int a = 0; a < kAngleCount; ++a) {
    std::vector<double> series;
    for (const auto& fr : out.frames) series.push_back(fr.angles[a]);
    repairSeries(series, reliable[a]);
    for (std::size_t i = 0; i < series.size(); ++i) out.frames[i].angles[a] = series[i];
  }
  out.footFlatDeg = flatFootAngle(out.frames);
  for (auto& fr : out.frames) fr.angles[kFoot] -= out.footFlatDeg;
  return out;
}

}  // namespace hashire::motion
