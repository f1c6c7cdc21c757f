#include "motion/analysis/gait_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "motion/analysis/motion_analysis.h"
#include "motion/timeline/timeline.h"
#include "motion/timeline/timeline_frames.h"

namespace hashire::motion {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kRate = 240.0;  // frames per second analysed

void widen(std::array<AngleRange, kAngleCount>& ranges, const Angles& angles, bool first) {
  for (int i = 0; i < kAngleCount; ++i) {
    AngleRange& r = ranges[static_cast<std::size_t>(i)];
    const double a = angles[static_cast<std::size_t>(i)];
    r.min = first ? a : std::min(r.min, a);
    r.max = first ? a : std::max(r.max, a);
  }
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

}  // namespace

Angles drawnAngles(const SideMarkers& m, const LegPose& leg, const BodyDimensions& body, const PelvisFrame& f) {
  auto fromUp = [&](glm::dvec3 s) { return std::atan2(glm::dot(s, f.forward), glm::dot(s, f.up)) * kDegrees; };
  auto fromDown = [&](glm::dvec3 s) { return std::atan2(glm::dot(s, f.forward), -glm::dot(s, f.up)) * kDegrees; };
  Angles a{};
  a[kHead] = fromUp(m.headTop - m.headJoint);
  a[kNeck] = fromUp(m.headJoint - m.shoulderCentre);
  a[kTrunk] = fromUp(m.shoulderCentre - f.waist);
  a[kUpperArm] = fromDown(m.p[kElbow] - m.p[kShoulder]);
  a[kForearm] = fromDown(m.p[kWrist] - m.p[kElbow]);
  a[kThigh] = fromDown(m.p[kKnee] - m.hipJoint);
  a[kShank] = fromDown(m.ankle - m.p[kKnee]);
  a[kFoot] = std::atan2(glm::dot(leg.footForward, f.up), glm::dot(leg.footForward, f.forward)) * kDegrees - flatFootDeg(body);
  return a;
}

RunningMetrics runningMetrics(const RunningModel& running, const JumpingModel& jumping, double bodyHeight, double v) {
  const Script script =
      parseScript(fmt::format("speed = {}\nbody_height = {}\nduration = {}\n0 走れ\n", v, bodyHeight, kSteadyAfterSeconds + 3.0), "steady.txt");
  const Timeline timeline(script, running, jumping);
  const MotionReport report = analyseMotion(framesFromTimeline(timeline, kRate));
  RunningMetrics m;
  m.speedKmh = v;
  std::vector<double> steps, strides, contacts, flights;
  for (const auto& s : report.steps)
    if (s.start >= kSteadyAfterSeconds) steps.push_back(s.seconds), flights.push_back(s.flightSeconds);
  for (const auto& s : report.strides)
    if (s.start >= kSteadyAfterSeconds) strides.push_back(s.length);
  for (const auto& s : report.stances)
    if (s.whole && s.start >= kSteadyAfterSeconds) contacts.push_back(s.end - s.start + 1.0 / kRate);
  m.strideSeconds = 2.0 * mean(steps);
  m.cadenceStepsPerMinute = m.strideSeconds > 0.0 ? 120.0 / m.strideSeconds : 0.0;
  m.strideLengthM = mean(strides);
  m.stepLengthM = m.strideLengthM / 2.0;
  m.flightSecondsPerStride = 2.0 * mean(flights);
  m.contactSecondsPerStep = mean(contacts);
  bool first = true;
  for (double t = kSteadyAfterSeconds; t <= timeline.duration(); t += 1.0 / kRate) {
    const BodyPose pose = timeline.poseAt(t);
    const BodyMarkers mk = markers(pose, timeline.body());
    widen(m.ranges, drawnAngles(mk.right, mk.right.leg, timeline.body(), pelvisFrame(pose)), first);
    first = false;
  }
  return m;
}

JumpMetrics jumpMetrics(const RunningModel& running, const JumpingModel& jumping, double bodyHeight, double d) {
  const Script script = parseScript(fmt::format("jump_distance = {}\nbody_height = {}\n0 跳躍\n", d, bodyHeight), "jump.txt");
  const Timeline timeline(script, running, jumping);
  const MotionReport report = analyseMotion(framesFromTimeline(timeline, kRate));
  JumpMetrics m;
  m.distanceM = d;
  m.durationSeconds = jumping.durationSeconds(d);
  // The flight: the longest run of frames with neither foot touching.
  int run = 0, longest = 0;
  for (const auto& p : report.series) {
    run = !p.contact[0] && !p.contact[1] ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  m.flightSeconds = longest / kRate;
  const double standing = report.series.front().waistHeight;
  bool first = true;
  for (const auto& p : report.series) {
    m.peakWaistRiseM = std::max(m.peakWaistRiseM, p.waistHeight - standing);
    const BodyPose pose = timeline.poseAt(p.time);
    const BodyMarkers mk = markers(pose, timeline.body());
    widen(m.ranges, drawnAngles(mk.right, mk.right.leg, timeline.body(), pelvisFrame(pose)), first);
    first = false;
  }
  return m;
}

}  // namespace hashire::motion
