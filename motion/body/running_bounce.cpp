#include "motion/body/running_bounce.h"

#include <algorithm>
#include <cmath>

namespace hashire::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

struct Step {
  double contact, flight, takeOffSpeed, peakForce;  // s, s, m/s, m/s² (force per mass)
  Step(double contactSeconds, double stepSeconds)
      : contact(std::clamp(contactSeconds, 1e-3, stepSeconds)), flight(stepSeconds - contact), takeOffSpeed(0.5 * kG * flight),
        peakForce(kPi * kG * (flight + contact) / (2.0 * contact)) {}
  // Height relative to the height at touch-down, τ seconds after it.
  double height(double tau) const {
    if (tau <= contact) {
      const double k = contact / kPi;
      return -takeOffSpeed * tau + peakForce * k * (tau - k * std::sin(tau / k)) - 0.5 * kG * tau * tau;
    }
    const double t = tau - contact;
    return takeOffSpeed * t - 0.5 * kG * t * t;
  }
  // The step's mean of height(): the integrals of both parts over their durations.
  double mean() const {
    const double c = contact, v = takeOffSpeed, f = peakForce;
    const double stance = -v * c * c / 2.0 + f * c * c * c / (2.0 * kPi) - 2.0 * f * c * c * c / (kPi * kPi * kPi) - kG * c * c * c / 6.0;
    const double air = kG * flight * flight * flight / 12.0;
    return (stance + air) / (contact + flight);
  }
};

}  // namespace

double bounceOffset(double q, double contactSeconds, double stepSeconds) {
  const Step s(contactSeconds, stepSeconds);
  return s.height((q - std::floor(q)) * stepSeconds) - s.mean();
}

double bounceAcceleration(double q, double contactSeconds, double stepSeconds) {
  const Step s(contactSeconds, stepSeconds);
  const double tau = (q - std::floor(q)) * stepSeconds;
  return tau <= s.contact ? s.peakForce * std::sin(kPi * tau / s.contact) - kG : -kG;
}

}  // namespace hashire::motion
