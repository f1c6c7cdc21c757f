#include "motion/body/model_poses.h"

#include <algorithm>
#include <cmath>

namespace hashire::motion {

BodyPose runningPose(const RunningModel& model, const BodyDimensions& body, double v, double phase) {
  BodyPose pose;
  pose.right = model.angles(v, phase);
  pose.left = model.angles(v, phase + 3.14159265358979323846);
  pose.root = {0.0, model.rootHeight(v, phase) * body.legLength(), 0.0};
  placeOnGround(pose, body);
  return pose;
}

BodyPose jumpingPose(const JumpingModel& model, const BodyDimensions& body, double distance, double seconds) {
  const JumpPose j = model.pose(distance, seconds);
  BodyPose pose;
  pose.right = pose.left = j.angles;
  pose.root = {j.rootForward, j.rootHeight * body.legLength(), 0.0};
  placeOnGround(pose, body);
  return pose;
}

double placeOnGround(BodyPose& pose, const BodyDimensions& body) {
  const double low = lowestFootPoint(markers(pose, body), body);
  if (low >= 0.0) return 0.0;
  pose.root.y -= low;
  return -low;
}

}  // namespace hashire::motion

namespace hashire::motion {

namespace {
constexpr double kContact = 0.01;  // a foot's ball this close to the ground is planted
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}  // namespace

RunningStride::RunningStride(const RunningModel& model, const BodyDimensions& body, double v)
    : model_(model), body_(body), speed_(v) {
  // The balls of both feet relative to the root, and whether they are planted, over one stride.
  std::array<std::array<double, kSamples + 1>, 2> x{}, lowFoot{};
  for (int k = 0; k <= kSamples; ++k) {
    const BodyMarkers m = markers(runningPose(model, body, v, kTwoPi * k / kSamples), body);
    x[0][k] = m.right.p[kToe].x, x[1][k] = m.left.p[kToe].x;
    lowFoot[0][k] = m.right.p[kToe].y - body.footRadius, lowFoot[1][k] = m.left.p[kToe].y - body.footRadius;
  }
  const double dt = model.strideSeconds(v) / kSamples, mean = v / 3.6;
  std::array<double, kSamples> velocity{};
  std::array<bool, kSamples> stance{};
  double stanceDistance = 0.0;
  int flightSteps = 0;
  for (int k = 0; k < kSamples; ++k) {
    double sum = 0.0;
    int planted = 0;
    for (int s = 0; s < 2; ++s)
      if (lowFoot[s][k] < kContact && lowFoot[s][k + 1] < kContact) sum += -(x[s][k + 1] - x[s][k]) / dt, ++planted;
    stance[k] = planted > 0;
    if (stance[k]) velocity[k] = sum / planted, stanceDistance += velocity[k] * dt;
    else ++flightSteps;
  }
  // The flight carries what the stances do not, but never backwards or faster than twice the mean:
  // where the legs cannot carry the speed, the stance velocities are scaled to fit.
  const double total = mean * kSamples * dt;
  double flight = flightSteps > 0 ? (total - stanceDistance) / (flightSteps * dt) : 0.0;
  if (flightSteps == 0 || flight < 0.0 || flight > 2.0 * mean) {
    flight = flightSteps > 0 ? std::clamp(flight, 0.0, 2.0 * mean) : 0.0;
    const double scale = stanceDistance > 0.0 ? (total - flight * flightSteps * dt) / stanceDistance : 0.0;
    for (int k = 0; k < kSamples; ++k)
      if (stance[k]) velocity[k] *= scale;
  }
  for (int k = 0; k < kSamples; ++k) {
    if (!stance[k]) velocity[k] = stanceDistance > 0.0 || flightSteps < kSamples ? flight : mean;
    offset_[k + 1] = offset_[k] + (velocity[k] - mean) * dt;
  }
  double avg = 0.0;
  for (int k = 0; k < kSamples; ++k) avg += offset_[k] / kSamples;
  for (double& o : offset_) o -= avg;
}

double RunningStride::forwardOffset(double phase) const {
  double u = phase / kTwoPi;
  u = (u - std::floor(u)) * kSamples;
  const int k = std::min(static_cast<int>(u), kSamples - 1);
  const double w = u - k;
  return (1.0 - w) * offset_[k] + w * offset_[k + 1];
}

BodyPose RunningStride::pose(double phase) const {
  BodyPose p = runningPose(model_, body_, speed_, phase);
  p.root.x = forwardOffset(phase);
  return p;
}

StanceSliding stanceSliding(const RunningModel& model, const BodyDimensions& body, double v, bool footLock) {
  constexpr double kRate = 480.0;
  const RunningStride stride(model, body, v);
  const int samples = static_cast<int>(2.0 * model.strideSeconds(v) * kRate);  // two strides: every stance whole at least once
  StanceSliding out;
  for (int side = 0; side < 2; ++side) {
    bool inStance = false;
    double lo = 0.0, hi = 0.0;
    bool started = false;  // skip a stance already under way at t = 0: it is not whole
    for (int i = 0; i <= samples; ++i) {
      const double t = i / kRate;
      const double phase = model.omega(v) * t;
      BodyPose pose = footLock ? stride.pose(phase) : runningPose(model, body, v, phase);
      pose.root.x += v / 3.6 * t;
      const BodyMarkers m = markers(pose, body);
      const glm::dvec3 toe = (side == 0 ? m.right : m.left).p[kToe];
      const bool contact = toe.y - body.footRadius < kContact;
      if (i == 0) {
        started = !contact;
        continue;
      }
      if (contact && !inStance) inStance = true, lo = hi = toe.x;
      if (contact) lo = std::min(lo, toe.x), hi = std::max(hi, toe.x);
      if (!contact && inStance) {
        inStance = false;
        if (started) {
          ++out.stances;
          out.meanMetres += hi - lo;
          out.maxMetres = std::max(out.maxMetres, hi - lo);
        }
        started = true;
      }
      if (!contact) started = true;
    }
  }
  if (out.stances > 0) out.meanMetres /= out.stances;
  return out;
}

}  // namespace hashire::motion
