// Every flight ballistic: wherever no foot is on the ground, the waist falls at exactly g.
//
// The waist's height comes from the stride phase (a spring–mass bounce at the model's contact and
// flight times, running_bounce.h), which is exact for a steady run. Where the run changes under it —
// the posture blending in during a start, the stance and flight times changing while the runner
// brakes, a leap handing back to the run — the phase's flights and the feet's flights drift apart, and
// the waist would accelerate down faster than gravity can pull it. This pass, run once after the
// simulation, replaces each flight of the feet (no footstep planted) with the parabola through its
// lift-off and touch-down heights, and hands the change of speed at each end to the neighbouring
// contact, where the legs can supply it.

#include <algorithm>
#include <cmath>

#include "motion/timeline/timeline.h"

namespace hashire::motion {

namespace {

// The longest span of a contact that takes up a flight's change of speed at one end.
constexpr double kFlightMatchSeconds = 0.25;

}  // namespace

void Timeline::planFlights(const std::vector<double>& modelHeights) {
  const std::size_t n = steps_.size();
  flightCorrection_.assign(n, 0.0);
  if (n < 4) return;
  std::vector<double> height(n);
  std::vector<char> contact(n, 0);
  std::size_t first = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = steps_[k].time;
    height[k] = modelHeights[k] - rootDrop_[k];  // as carried, lowered for reach
    while (first < footsteps_.size() && footsteps_[first].up < t && footsteps_[first].down < t - 5.0) ++first;
    for (std::size_t f = first; f < footsteps_.size() && footsteps_[f].down <= t && !contact[k]; ++f)
      contact[k] = footsteps_[f].up > t;  // the step a foot lifts at is the flight's first
    // A standing jump follows its own parabola (jumpHeight); leave it as it is.
    if (steps_[k].jump >= 0) contact[k] = 2;
  }
  const double rate = kStepsPerSecond;
  // The contacts either side of flight [a, b]: their lengths bound the spans their ends may change.
  auto contactLength = [&](std::size_t from, int direction) {
    std::size_t k = from, count = 0;
    while (k < n && contact[k]) ++count, k = direction > 0 ? k + 1 : (k == 0 ? n : k - 1);
    return static_cast<double>(count) / rate;
  };
  for (std::size_t a = 1; a + 2 < n;) {
    if (contact[a] || contact[a - 1] != 1) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && !contact[b + 1]) ++b;
    // A leap's flight is already its own parabola (leapHeight), and the motion may begin or end in
    // the air.
    bool leaping = false;
    for (std::size_t k = a; k <= b && !leaping; ++k) {
      if (steps_[k].leap < 0) continue;
      const LeapInstance& l = leaps_[static_cast<std::size_t>(steps_[k].leap)];
      const double tau = steps_[k].time - l.takeOff;
      leaping = tau >= l.contact && tau < l.contact + l.flight;
    }
    if (leaping || b + 2 >= n || contact[b + 1] != 1 || a < 2) {
      a = b + 1;
      continue;
    }
    // The parabola from the last contact step before the flight to the first after it.
    const std::size_t i = a - 1, j = b + 1;
    const double ta = steps_[i].time, tb = steps_[j].time, T = tb - ta;
    const double ha = height[i], hb = height[j];
    const double vUp = (hb - ha) / T + 0.5 * kGravity * T;  // at lift-off
    const double dvOut = vUp - (height[i] - height[i - 1]) * rate;
    const double dvIn = (vUp - kGravity * T) - (height[j + 1] - height[j]) * rate;
    for (std::size_t k = a; k <= b; ++k) {
      const double s = steps_[k].time - ta;
      flightCorrection_[k] = ha + vUp * s - 0.5 * kGravity * s * s - height[k];
    }
    // c(0) = 0, c'(0) = Δv at the contact's end, c and c' zero a span away.
    auto match = [](double u, double dv, double span) { return dv * span * u * (1.0 - u) * (1.0 - u); };
    const double before = std::min(kFlightMatchSeconds, 0.5 * contactLength(i, -1));
    const double after = std::min(kFlightMatchSeconds, 0.5 * contactLength(j, +1));
    for (std::size_t k = i; k > 0 && steps_[k].time > ta - before; --k) flightCorrection_[k] -= match((ta - steps_[k].time) / before, dvOut, before);
    for (std::size_t k = j; k < n && steps_[k].time < tb + after; ++k) flightCorrection_[k] += match((steps_[k].time - tb) / after, dvIn, after);
    a = b + 1;
  }
}

}  // namespace hashire::motion
