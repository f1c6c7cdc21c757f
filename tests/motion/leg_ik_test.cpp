// The pieces that put the legs on their footprints: the two-bone solver, the stance foot's rocker,
// the flat foot, and the waist's spring–mass bounce (motion/body/leg_ik.h, running_bounce.h).

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "motion/body/leg_ik.h"
#include "motion/body/running_bounce.h"

namespace hashire::motion {
namespace {

const BodyDimensions& body() {
  static const BodyDimensions b = BodyDimensions::fromHeight(1.70);
  return b;
}

TEST(LegIk, TheAnkleLandsWhereAskedWithTheBonesWhole) {
  const glm::dvec3 hip(0.1, 0.9, 0.09);
  for (glm::dvec3 ankle : {glm::dvec3(0.3, 0.1, 0.09), glm::dvec3(-0.3, 0.2, 0.12), glm::dvec3(0.1, 0.3, 0.0), glm::dvec3(0.0, 0.5, 0.2)}) {
    LegPose leg = footAt(ankle, 0.0, 0.0, body());
    EXPECT_EQ(solveLeg(hip, glm::dvec3(1, 0, 0), body(), leg), 0.0);
    EXPECT_LT(glm::length(leg.ankle - ankle), 1e-12);
    EXPECT_NEAR(glm::length(leg.knee - hip), body().thigh, 1e-9);
    EXPECT_NEAR(glm::length(leg.ankle - leg.knee), body().shank, 1e-9);
    // The knee bends towards the pole (forward, +X), and the hinge is normal to the leg's plane.
    const glm::dvec3 mid = 0.5 * (hip + leg.ankle);
    EXPECT_GT(leg.knee.x - mid.x, 0.0);
    EXPECT_NEAR(glm::dot(leg.kneeAxis, leg.knee - hip), 0.0, 1e-9);
    EXPECT_NEAR(glm::dot(leg.kneeAxis, leg.ankle - leg.knee), 0.0, 1e-9);
  }
}

TEST(LegIk, AnAnkleOutOfReachIsPulledInAndSaysHowFar) {
  const glm::dvec3 hip(0.0, 0.9, 0.0);
  LegPose leg = footAt(glm::dvec3(0.0, -0.2, 0.0), 0.0, 0.0, body());
  const double pulled = solveLeg(hip, glm::dvec3(1, 0, 0), body(), leg);
  EXPECT_NEAR(pulled, 1.1 - (body().thigh + body().shank), 1e-6);
  EXPECT_NEAR(glm::length(leg.ankle - hip), body().thigh + body().shank, 1e-6);
  EXPECT_GT(dropToReach(hip, glm::dvec3(0.0, -0.2, 0.0), body()), 0.2);
  EXPECT_EQ(dropToReach(hip, glm::dvec3(0.0, 0.3, 0.0), body()), 0.0);
}

TEST(Rocker, TheEndOnTheGroundNeverMovesNorSinks) {
  const Footprint print{glm::dvec3(1.0, 0.0, 2.0), 0.7};
  const FootMarkers flat = footMarkers(footOnPrint(print, 0.0, body()), body());
  EXPECT_NEAR(flat.heel.y, body().footRadius, 1e-12);  // flat: both ends on the ground
  EXPECT_NEAR(flat.toe.y, body().footRadius, 1e-12);
  for (double pitch = -75.0; pitch <= 30.0; pitch += 5.0) {
    const FootMarkers m = footMarkers(footOnPrint(print, pitch, body()), body());
    const glm::dvec3& pivot = pitch >= 0.0 ? flat.heel : flat.toe;
    EXPECT_LT(glm::length((pitch >= 0.0 ? m.heel : m.toe) - pivot), 1e-12) << pitch;
    EXPECT_GE(std::min(m.heel.y, m.toe.y) - body().footRadius, -1e-12) << pitch;
    // The ankle's offset from the footprint is the same wherever the footprint is.
    EXPECT_LT(glm::length(footOnPrint(print, pitch, body()).ankle - print.ground - rockerOffset(print.yaw, pitch, body())), 1e-12);
  }
  // Toe up lifts the toe, toe down lifts the heel.
  EXPECT_GT(footMarkers(footOnPrint(print, 20.0, body()), body()).toe.y, flat.toe.y + 0.05);
  EXPECT_GT(footMarkers(footOnPrint(print, -40.0, body()), body()).heel.y, flat.heel.y + 0.1);
}

TEST(Bounce, FallsAtGravityInFlightAndAveragesZero) {
  const double step = 0.37, contact = 0.26;  // 10 km/h: a tenth of a second of flight
  double sum = 0.0, high = -1.0, highAt = 0.0, low = 1.0, lowAt = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double q = (k + 0.5) / n, z = bounceOffset(q, contact, step);
    sum += z / n;
    if (z > high) high = z, highAt = q;
    if (z < low) low = z, lowAt = q;
    const double a = bounceAcceleration(q, contact, step);
    if (q * step > contact) {
      EXPECT_DOUBLE_EQ(a, -9.81);
    } else {
      EXPECT_GE(a, -9.81 - 1e-9);
      EXPECT_LE(a, 25.0);
    }
    // Its second difference agrees with the acceleration away from the touch-down.
    const double h = 1e-4;
    if (q > 0.01 && q < 0.99) {
      EXPECT_NEAR((bounceOffset(q + h / step, contact, step) - 2 * z + bounceOffset(q - h / step, contact, step)) / (h * h), a, 0.05);
    }
  }
  EXPECT_NEAR(sum, 0.0, 1e-6);
  EXPECT_GT(highAt * step, contact);                                                              // highest in the air
  EXPECT_NEAR(lowAt * step, contact / 2, 0.01);                                                   // lowest mid-stance
  EXPECT_NEAR(bounceOffset(0.0, contact, step), bounceOffset(1.0 - 1e-12, contact, step), 1e-9);  // periodic
  EXPECT_GT(high - low, 0.03);
  EXPECT_LT(high - low, 0.12);
}

// A leap's take-off: landing at the run's 0.5 m/s down, leaving at 2 m/s up and 6 cm higher.
TEST(Bounce, AContactTurnsTheWaistRoundToTheSpeedAndHeightAsked) {
  const double T = 0.27, in = 0.5, out = 2.0, rise = 0.06, h = 1e-5;
  EXPECT_NEAR(contactHeight(0.0, T, in, out, rise), 0.0, 1e-12);
  EXPECT_NEAR(contactHeight(T, T, in, out, rise), rise, 1e-9);
  EXPECT_NEAR((contactHeight(h, T, in, out, rise) - contactHeight(0.0, T, in, out, rise)) / h, -in, 1e-3);
  EXPECT_NEAR((contactHeight(T, T, in, out, rise) - contactHeight(T - h, T, in, out, rise)) / h, out, 1e-3);
  double peak = -1e30;
  for (int k = 1; k < 100; ++k) {
    const double t = T * k / 100.0, hh = 1e-4;
    const double a = contactAcceleration(t, T, in, out, rise);
    peak = std::max(peak, a);
    EXPECT_NEAR(
        (contactHeight(t + hh, T, in, out, rise) - 2 * contactHeight(t, T, in, out, rise) + contactHeight(t - hh, T, in, out, rise)) / (hh * hh), a,
        0.05);
  }
  EXPECT_NEAR(peakContactAcceleration(T, in, out, rise), peak, 0.5);
  // The force starts and ends at zero: the waist accelerates at −g at both ends, as in the air.
  EXPECT_NEAR(contactAcceleration(0.0, T, in, out, rise), -9.81, 1e-9);
  EXPECT_NEAR(contactAcceleration(T, T, in, out, rise), -9.81, 1e-9);
}

// A contact that lands fast and leaves slowly (a leap's landing) cannot end where it began without
// the ground pulling the waist down; the nearest rise for which it only pushes is a little lower.
TEST(Bounce, APushingRiseKeepsTheGroundFromPulling) {
  const double T = 0.27;
  auto lowest = [&](double in, double out, double rise) {
    double low = 1e30;
    for (int k = 0; k <= 200; ++k) low = std::min(low, contactAcceleration(T * k / 200.0, T, in, out, rise));
    return low;
  };
  EXPECT_LT(lowest(2.5, 0.5, 0.0), -9.81 - 1.0);  // asked to end level, it would pull
  const double rise = nearestPushingRise(T, 2.5, 0.5, 0.0);
  EXPECT_LT(rise, 0.0);
  EXPECT_GE(lowest(2.5, 0.5, rise), -9.81 - 1e-6);
  EXPECT_NEAR(contactHeight(T, T, 2.5, 0.5, rise), rise, 1e-9);
  // A symmetric contact already only pushes: its rise is kept.
  EXPECT_NEAR(nearestPushingRise(T, 0.5, 0.5, 0.0), 0.0, 1e-12);
}

// A swinging foot near the end of the leg's reach is eased in along the hip–ankle line, smoothly
// and monotonically, never reaching full extension; one well within reach is left alone.
TEST(LegIk, ASwingingFootIsEasedInBeforeTheKneeLocks) {
  const BodyDimensions& b = body();
  const double reach = b.thigh + b.shank;
  const glm::dvec3 hip(0.0, 0.9, 0.0), direction = glm::normalize(glm::dvec3(-0.4, -1.0, 0.1));
  LegPose within = footAt(hip + direction * (0.9 * reach), 0.0, 0.0, b);
  const glm::dvec3 before = within.ankle;
  EXPECT_EQ(softReach(hip, b, within), 0.0);
  EXPECT_EQ(within.ankle, before);
  double previous = 0.93 * reach;
  for (double f = 0.935; f <= 1.3; f += 0.005) {
    LegPose foot = footAt(hip + direction * (f * reach), 0.0, 0.0, b);
    softReach(hip, b, foot);
    const double length = glm::length(foot.ankle - hip);
    EXPECT_LT(length, kSoftReachEnd * reach) << f;
    EXPECT_GE(length, previous) << f;                          // monotonic
    EXPECT_LT(length - previous, 0.005 * reach + 1e-12) << f;  // no faster than the target moves
    EXPECT_NEAR(glm::length(glm::cross(glm::normalize(foot.ankle - hip), direction)), 0.0, 1e-9);
    previous = length;
  }
}

}  // namespace
}  // namespace hashire::motion
