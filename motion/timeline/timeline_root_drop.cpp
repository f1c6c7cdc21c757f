// The waist lowered where a planted foot would be out of the leg's reach: what each step's planted
// feet need, widened and smoothed so that the drop is always at least that and changes gently.
// Each step's need depends on that step alone, so a resumed timeline keeps the needs before its
// checkpoint and re-smooths only where the smoothing reaches the steps after it.

#include <algorithm>
#include <cmath>

#include "base/check.h"
#include "motion/timeline/timeline.h"

namespace hashire::motion {

namespace {

// The drop is widened by this much either side, then smoothed over it.
constexpr double kDropSmoothingSeconds = 0.08;

int smoothingSteps() { return std::max(1, static_cast<int>(std::lround(kDropSmoothingSeconds * kStepsPerSecond))); }

}  // namespace

void Timeline::measureSteps(std::size_t from) {
  const std::size_t n = steps_.size();
  reachNeed_.truncate(from), modelHeight_.truncate(from), contact_.truncate(from);
  HASHIRE_DCHECK(reachNeed_.size() == from && modelHeight_.size() == from && contact_.size() == from, "steps before {} unmeasured", from);
  std::size_t first = 0;  // footsteps before this one have lifted before the current step
  for (std::size_t k = from; k < n; ++k) {
    const double t = steps_[k].time;
    const BodyPose model = modelPose(steps_[k]);
    modelHeight_.push_back(model.root.y);
    const PelvisFrame pelvis = pelvisFrame(model);
    while (first < footsteps_.size() && footsteps_[first].up < t && footsteps_[first].down < t - 5.0) ++first;
    double need = 0.0;
    char contact = 0;
    for (std::size_t f = first; f < footsteps_.size() && footsteps_[f].down <= t; ++f) {
      const Footstep& step = footsteps_[f];
      if (step.up <= t) continue;  // the step a foot lifts at is the flight's first
      contact = 1;
      need = std::max(need, dropToReach(hipJoint(pelvis, body_, step.side), plantedFoot(step, model).ankle, body_));
    }
    reachNeed_.push_back(need);
    // A standing jump follows its own parabola (jumpHeight): planFlights leaves it as it is.
    contact_.push_back(steps_[k].jump >= 0 ? 2 : contact);
  }
}

std::size_t Timeline::rootDropKept(std::size_t sameNeed) {
  const auto reach = static_cast<std::size_t>(2 * smoothingSteps());
  return sameNeed > reach ? sameNeed - reach : 0;
}

void Timeline::planRootDrop(std::size_t from) {
  // Widen, then smooth with a triangle no wider: the result is at least the need everywhere.
  const int r = smoothingSteps();
  const int n = static_cast<int>(steps_.size());
  const int keep = static_cast<int>(rootDropKept(from)), widened = std::max(0, keep - r);
  std::vector<double> wide(static_cast<std::size_t>(std::max(0, n - widened)), 0.0);
  for (int k = widened; k < n; ++k) {
    double& w = wide[static_cast<std::size_t>(k - widened)];
    for (int d = -r; d <= r; ++d)
      if (k + d >= 0 && k + d < n) w = std::max(w, reachNeed_[static_cast<std::size_t>(k + d)]);
  }
  rootDrop_.truncate(static_cast<std::size_t>(keep));
  HASHIRE_DCHECK(rootDrop_.size() == static_cast<std::size_t>(keep), "root drop before step {} unplanned", keep);
  for (int k = keep; k < n; ++k) {
    double sum = 0.0, weights = 0.0;
    for (int d = -r; d <= r; ++d) {
      const double w = 1.0 - std::abs(d) / (r + 1.0);
      const int at = std::clamp(k + d, 0, n - 1);
      sum += w * wide[static_cast<std::size_t>(at - widened)], weights += w;
    }
    rootDrop_.push_back(sum / weights);
  }
}

}  // namespace hashire::motion
