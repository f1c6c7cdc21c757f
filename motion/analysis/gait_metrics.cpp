#include "motion/analysis/gait_metrics.h"

#include <algorithm>
#include <cmath>

#include "motion/body/model_poses.h"
#include "motion/body/skeleton.h"

namespace hashire::motion {

namespace {

constexpr double kContactMetres = 0.01;
constexpr double kRate = 960.0;  // samples per second: 1 ms resolution for contact times

// The lowest point of a foot's capsule above the ground (the capsule runs heel to ball).
double footClearance(const SideMarkers& side, const BodyDimensions& body) {
  return std::min(side.p[kHeel].y, side.p[kToe].y) - body.footRadius;
}

void widen(std::array<AngleRange, kAngleCount>& ranges, const Angles& angles, bool first) {
  for (int i = 0; i < kAngleCount; ++i) {
    AngleRange& r = ranges[static_cast<std::size_t>(i)];
    const double a = angles[static_cast<std::size_t>(i)];
    r.min = first ? a : std::min(r.min, a);
    r.max = first ? a : std::max(r.max, a);
  }
}

}  // namespace

RunningMetrics runningMetrics(const RunningModel& model, const BodyDimensions& body, double v) {
  RunningMetrics m;
  m.speedKmh = v;
  m.strideSeconds = model.strideSeconds(v);
  m.cadenceStepsPerMinute = 2.0 * 60.0 / m.strideSeconds;
  m.strideLengthM = v / 3.6 * m.strideSeconds;
  m.stepLengthM = m.strideLengthM / 2.0;
  const RunningStride stride(model, body, v);
  const int samples = std::max(8, static_cast<int>(std::ceil(m.strideSeconds * kRate)));
  const double dt = m.strideSeconds / samples;
  int flight = 0, contact = 0;
  for (int k = 0; k < samples; ++k) {
    const double phase = 2.0 * M_PI * k / samples;
    BodyPose pose = stride.pose(phase);
    placeOnGround(pose, body);
    const BodyMarkers mk = markers(pose, body);
    const bool right = footClearance(mk.right, body) < kContactMetres, left = footClearance(mk.left, body) < kContactMetres;
    flight += !right && !left ? 1 : 0;
    contact += right ? 1 : 0;
    widen(m.ranges, pose.right, k == 0);
  }
  m.flightSecondsPerStride = flight * dt;
  m.contactSecondsPerStep = contact * dt;
  return m;
}

JumpMetrics jumpMetrics(const JumpingModel& model, const BodyDimensions& body, double d) {
  JumpMetrics m;
  m.distanceM = d;
  m.durationSeconds = model.durationSeconds(d);
  const int samples = std::max(8, static_cast<int>(std::ceil(m.durationSeconds * kRate)));
  const double dt = m.durationSeconds / samples;
  double standing = 0.0;
  int flight = 0;
  for (int k = 0; k <= samples; ++k) {
    const BodyPose pose = jumpingPose(model, body, d, k * dt);  // already placed on the ground
    const BodyMarkers mk = markers(pose, body);
    if (k == 0) standing = pose.root.y;
    m.peakWaistRiseM = std::max(m.peakWaistRiseM, pose.root.y - standing);
    if (k < samples && footClearance(mk.right, body) >= kContactMetres && footClearance(mk.left, body) >= kContactMetres) ++flight;
    widen(m.ranges, pose.right, k == 0);
  }
  m.flightSeconds = flight * dt;
  return m;
}

}  // namespace hashire::motion
