#include "motion/body/running_bounce.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hashire::motion {

namespace {

using std::numbers::pi;
constexpr double kG = 9.81;

struct Step {
  double contact, flight, takeOffSpeed, peakForce;  // s, s, m/s, m/s² (force per mass)
  Step(double contactSeconds, double stepSeconds)
      : contact(std::clamp(contactSeconds, 1e-3, stepSeconds)),
        flight(stepSeconds - contact),
        takeOffSpeed(0.5 * kG * flight),
        peakForce(pi * kG * (flight + contact) / (2.0 * contact)) {}
  // Height relative to the height at touch-down, τ seconds after it.
  double height(double tau) const {
    if (tau <= contact) {
      const double k = contact / pi;
      return -takeOffSpeed * tau + peakForce * k * (tau - k * std::sin(tau / k)) - 0.5 * kG * tau * tau;
    }
    const double t = tau - contact;
    return takeOffSpeed * t - 0.5 * kG * t * t;
  }
  // The step's mean of height(): the integrals of both parts over their durations.
  double mean() const {
    const double c = contact, v = takeOffSpeed, f = peakForce;
    const double stance = -v * c * c / 2.0 + f * c * c * c / (2.0 * pi) - 2.0 * f * c * c * c / (pi * pi * pi) - kG * c * c * c / 6.0;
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
  return tau <= s.contact ? s.peakForce * std::sin(pi * tau / s.contact) - kG : -kG;
}

}  // namespace hashire::motion

namespace hashire::motion {

namespace {

// a(τ) = c·sin(πτ/T) + e·sin(2πτ/T) − g: ∫a = vIn + vOut fixes c, the net displacement fixes e.
struct Contact {
  double T, vIn, c, e;
  Contact(double seconds, double in, double out, double rise) : T(std::max(seconds, 1e-3)), vIn(in) {
    c = pi * (in + out + kG * T) / (2.0 * T);
    e = 2.0 * pi * (in * T - c * T * T / pi + 0.5 * kG * T * T + rise) / (T * T);
  }
  double height(double tau) const {
    const double k1 = T / pi, k2 = T / (2.0 * pi);
    return -vIn * tau + c * k1 * (tau - k1 * std::sin(tau / k1)) + e * k2 * (tau - k2 * std::sin(tau / k2)) - 0.5 * kG * tau * tau;
  }
  double acceleration(double tau) const { return c * std::sin(pi * tau / T) + e * std::sin(2.0 * pi * tau / T) - kG; }
};

}  // namespace

double contactHeight(double tau, double contactSeconds, double vIn, double vOut, double rise) {
  return Contact(contactSeconds, vIn, vOut, rise).height(std::clamp(tau, 0.0, contactSeconds));
}

double contactAcceleration(double tau, double contactSeconds, double vIn, double vOut, double rise) {
  return Contact(contactSeconds, vIn, vOut, rise).acceleration(std::clamp(tau, 0.0, contactSeconds));
}

double nearestPushingRise(double contactSeconds, double vIn, double vOut, double rise) {
  // e = 2π(vIn·T − c·T²/π + g·T²/2 + rise)/T² is linear in the rise; |e| ≤ c/2 bounds it.
  const Contact contact(contactSeconds, vIn, vOut, 0.0);
  const double T = contact.T, e0 = contact.e, slope = 2.0 * pi / (T * T), limit = 0.5 * contact.c;
  const double e = std::clamp(e0 + slope * rise, -limit, limit);
  return (e - e0) / slope;
}

double peakContactAcceleration(double contactSeconds, double vIn, double vOut, double rise) {
  const Contact contact(contactSeconds, vIn, vOut, rise);
  double peak = -kG;
  for (int k = 0; k <= 200; ++k) peak = std::max(peak, contact.acceleration(contactSeconds * k / 200.0));
  return peak;
}

}  // namespace hashire::motion
