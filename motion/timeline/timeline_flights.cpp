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

void Timeline::planFlights(std::size_t sameContact, std::size_t sameHeight) {
  const std::size_t n = steps_.size();
  const double rate = kStepsPerSecond;
  // A flight's ends change over at most kFlightMatchSeconds, half the contact's length when it is
  // shorter: counting a contact further than this changes nothing.
  const auto longest = static_cast<std::size_t>(std::ceil(2.0 * kFlightMatchSeconds * rate));
  // The flights planned before that read no contact or height a change can have reached stay, and
  // so do the corrections before the last one's landing (no later flight reaches back past it).
  while (!flights_.empty() && !(flights_.back().b + 1 + longest <= sameContact && flights_.back().b + 2 < sameHeight)) flights_.pop_back();
  const std::size_t kept = flights_.empty() ? 0 : flights_.back().b + 1;
  flightCorrection_.truncate(kept);
  flightCorrection_.resize(n, 0.0);
  if (!flights_.empty()) applyFlight(flights_.back(), kept);
  if (n < 4) return;
  // The contacts either side of flight [a, b]: their lengths bound the spans their ends may change.
  auto contactLength = [&](std::size_t from, int direction) {
    std::size_t k = from, count = 0;
    while (k < n && contact_[k] && count < longest) ++count, k = direction > 0 ? k + 1 : (k == 0 ? n : k - 1);
    return static_cast<double>(count) / rate;
  };
  for (std::size_t a = std::max<std::size_t>(kept, 1); a + 2 < n;) {
    if (contact_[a] || contact_[a - 1] != 1) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && !contact_[b + 1]) ++b;
    // A leap's flight is already its own parabola (leapHeight), and the motion may begin or end in
    // the air.
    bool leaping = false;
    for (std::size_t k = a; k <= b && !leaping; ++k) {
      if (steps_[k].leap < 0) continue;
      const LeapInstance& l = leaps_[static_cast<std::size_t>(steps_[k].leap)];
      const double tau = steps_[k].time - l.takeOff;
      leaping = tau >= l.contact && tau < l.contact + l.flight;
    }
    if (leaping || b + 2 >= n || contact_[b + 1] != 1 || a < 2) {
      a = b + 1;
      continue;
    }
    // The parabola from the last contact step before the flight to the first after it.
    const std::size_t i = a - 1, j = b + 1;
    Flight f;
    f.a = a, f.b = b;
    f.ta = steps_[i].time, f.tb = steps_[j].time;
    const double T = f.tb - f.ta;
    f.ha = carriedHeight(i);
    f.vUp = (carriedHeight(j) - f.ha) / T + 0.5 * kGravity * T;  // at lift-off
    f.dvOut = f.vUp - (carriedHeight(i) - carriedHeight(i - 1)) * rate;
    f.dvIn = (f.vUp - kGravity * T) - (carriedHeight(j + 1) - carriedHeight(j)) * rate;
    f.before = std::min(kFlightMatchSeconds, 0.5 * contactLength(i, -1));
    f.after = std::min(kFlightMatchSeconds, 0.5 * contactLength(j, +1));
    flights_.push_back(f);
    applyFlight(f, 0);
    a = b + 1;
  }
}

void Timeline::applyFlight(const Flight& f, std::size_t from) {
  const std::size_t n = steps_.size(), i = f.a - 1, j = f.b + 1;
  for (std::size_t k = std::max(f.a, from); k <= f.b; ++k) {
    const double s = steps_[k].time - f.ta;
    flightCorrection_.mutableAt(k) = f.ha + f.vUp * s - 0.5 * kGravity * s * s - carriedHeight(k);
  }
  // c(0) = 0, c'(0) = Δv at the contact's end, c and c' zero a span away.
  auto match = [](double u, double dv, double span) { return dv * span * u * (1.0 - u) * (1.0 - u); };
  for (std::size_t k = i; k > 0 && steps_[k].time > f.ta - f.before; --k)
    if (k >= from) flightCorrection_.mutableAt(k) -= match((f.ta - steps_[k].time) / f.before, f.dvOut, f.before);
  for (std::size_t k = j; k < n && steps_[k].time < f.tb + f.after; ++k)
    if (k >= from) flightCorrection_.mutableAt(k) += match((steps_[k].time - f.tb) / f.after, f.dvIn, f.after);
}

}  // namespace hashire::motion
