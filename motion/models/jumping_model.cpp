#include "motion/models/jumping_model.h"

#include <algorithm>

#include "base/check.h"

namespace hashire::motion {

// The loader (model_files.cpp) refuses a file that breaks these, naming the field; here they are
// promises of whoever built the parameters.
JumpingModel::JumpingModel(JumpingModelParameters p) : p_(std::move(p)) {
  const std::size_t n = p_.tau.size();
  HASHIRE_CHECK(n >= 2, "jumping model: needs at least two time samples");
  for (std::size_t i = 1; i < n; ++i) HASHIRE_CHECK(p_.tau[i] > p_.tau[i - 1], "jumping model: tau must increase");
  for (const auto& a : p_.angles) HASHIRE_CHECK(a.size() == n, "jumping model: every angle needs one law per sample");
  HASHIRE_CHECK(p_.rootForward.size() == n && p_.rootHeight.size() == n, "jumping model: the root needs one law per sample");
  HASHIRE_CHECK(p_.minDistance < p_.maxDistance, "jumping model: empty valid distance range");
  for (int k = 0; k < kJumpPhaseCount; ++k)
    for (double d : {p_.minDistance, p_.maxDistance}) HASHIRE_CHECK(phaseSeconds(k, d) > 0.0, "jumping model: phase {} lasts no time at {} m", k, d);
}

double JumpingModel::durationSeconds(double d) const {
  double total = 0.0;
  for (int k = 0; k < kJumpPhaseCount; ++k) total += phaseSeconds(k, d);
  return total;
}

double JumpingModel::tauAt(double d, double s) const {
  if (s <= 0.0) return 0.0;
  for (int k = 0; k < kJumpPhaseCount; ++k) {
    const double length = phaseSeconds(k, d);
    if (s < length) return k + s / length;
    s -= length;
  }
  return kJumpPhaseCount;
}

JumpPose JumpingModel::pose(double d, double seconds) const { return poseAtTau(d, tauAt(d, seconds)); }

JumpPose JumpingModel::poseAtTau(double d, double tau) const { return evaluateAtTau(p_, d, tau); }

JumpPose evaluateAtTau(const JumpingModelParameters& p_, double d, double tau) {
  const auto& t = p_.tau;
  tau = std::clamp(tau, t.front(), t.back());
  const std::size_t hi = std::min<std::size_t>(t.size() - 1, static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tau) - t.begin()));
  const std::size_t lo = hi - 1;
  const double w = (tau - t[lo]) / (t[hi] - t[lo]);
  auto at = [&](const std::vector<Linear>& laws) { return (1.0 - w) * laws[lo](d) + w * laws[hi](d); };
  JumpPose pose;
  for (int i = 0; i < kAngleCount; ++i) pose.angles[i] = at(p_.angles[i]);
  pose.rootForward = at(p_.rootForward);
  pose.rootHeight = at(p_.rootHeight);
  return pose;
}

}  // namespace hashire::motion
