#include "motion/body/leg_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace hashire::motion {

namespace {

constexpr double kRadians = std::numbers::pi / 180.0;

// The foot frame pitched by `pitchDeg` from flat, for a flat foot `flat`.
LegPose pitched(const LegPose& flat, glm::dvec3 forward, double pitchDeg, glm::dvec3 pivot) {
  const glm::dvec3 lateral = glm::cross(forward, glm::dvec3(0.0, 1.0, 0.0));  // the foot's right
  const double a = pitchDeg * kRadians;                                       // toe up turns forward towards up: positive about the right
  LegPose leg = flat;
  leg.ankle = pivot + rotateAbout(flat.ankle - pivot, lateral, a);
  leg.footForward = rotateAbout(flat.footForward, lateral, a);
  leg.footUp = rotateAbout(flat.footUp, lateral, a);
  leg.kneeAxis = lateral;
  return leg;
}

}  // namespace

glm::dvec3 headingForward(double yaw) { return {std::cos(yaw), 0.0, -std::sin(yaw)}; }

LegPose footOnPrint(const Footprint& print, double pitchDeg, const BodyDimensions& body) {
  const glm::dvec3 forward = headingForward(print.yaw);
  const LegPose flat = flatFootOnGround(print.ground, forward, body);
  const FootMarkers m = footMarkers(flat, body);
  return pitched(flat, forward, pitchDeg, pitchDeg >= 0.0 ? m.heel : m.toe);
}

LegPose footAt(glm::dvec3 ankle, double yaw, double pitchDeg, const BodyDimensions& body) {
  const glm::dvec3 forward = headingForward(yaw);
  LegPose leg = pitched(flatFootOnGround(glm::dvec3(0.0), forward, body), forward, pitchDeg, glm::dvec3(0.0));
  leg.ankle = ankle;
  return leg;
}

glm::dvec3 rockerOffset(double yaw, double pitchDeg, const BodyDimensions& body) {
  return footOnPrint(Footprint{glm::dvec3(0.0), yaw}, pitchDeg, body).ankle;
}

double solveLeg(glm::dvec3 hip, glm::dvec3 pole, const BodyDimensions& b, LegPose& leg) {
  const double reach = b.thigh + b.shank;
  glm::dvec3 d = leg.ankle - hip;
  double length = glm::length(d);
  double pulled = 0.0;
  if (length > reach * (1.0 - 1e-9)) {
    pulled = length - reach * (1.0 - 1e-9);
    d *= reach * (1.0 - 1e-9) / length;
    length = reach * (1.0 - 1e-9);
    leg.ankle = hip + d;
  }
  const glm::dvec3 u = length > 1e-12 ? d / length : glm::dvec3(0.0, -1.0, 0.0);
  glm::dvec3 n = pole - u * glm::dot(pole, u);
  if (glm::length(n) < 1e-9) n = glm::cross(u, glm::dvec3(0.0, 0.0, 1.0));  // a pole along the leg: any bend
  n = glm::normalize(n);
  // Law of cosines: the knee's distance along the hip–ankle line and off it.
  const double along = std::clamp((b.thigh * b.thigh - b.shank * b.shank + length * length) / (2.0 * std::max(length, 1e-12)), -b.thigh, b.thigh);
  const double off = std::sqrt(std::max(0.0, b.thigh * b.thigh - along * along));
  leg.knee = hip + u * along + n * off;
  leg.kneeAxis = glm::normalize(glm::cross(u, n));
  return pulled;
}

double dropToReach(glm::dvec3 hip, glm::dvec3 ankle, const BodyDimensions& b, double fraction) {
  const double r = fraction * (b.thigh + b.shank);
  const glm::dvec3 d = hip - ankle;
  const double horizontal2 = d.x * d.x + d.z * d.z;
  if (horizontal2 + d.y * d.y <= r * r) return 0.0;
  if (horizontal2 >= r * r) return std::max(0.0, d.y);  // out of reach sideways: bring the hip down to the ankle's height
  return d.y - std::sqrt(r * r - horizontal2);
}

double softReach(glm::dvec3 hip, const BodyDimensions& b, LegPose& leg) {
  const double reach = b.thigh + b.shank, start = kSoftReachStart * reach, end = kSoftReachEnd * reach;
  const glm::dvec3 d = leg.ankle - hip;
  const double length = glm::length(d);
  if (length <= start) return 0.0;
  // Continuous in value and slope at `start`, approaching `end` and never passing it.
  const double eased = start + (end - start) * std::tanh((length - start) / (end - start));
  leg.ankle = hip + d * (eased / length);
  return length - eased;
}

}  // namespace hashire::motion
