#include "motion/body/skeleton.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace hashire::motion {

namespace {

constexpr double kRadians = 3.14159265358979323846 / 180.0;

struct BodyFrame {
  glm::dvec3 forward, up{0, 1, 0}, right;
  explicit BodyFrame(double heading)
      : forward(std::cos(heading), 0.0, -std::sin(heading)), right(std::sin(heading), 0.0, std::cos(heading)) {}
  // Sagittal directions (forward-positive angles, degrees).
  glm::dvec3 fromUp(double deg) const { return forward * std::sin(deg * kRadians) + up * std::cos(deg * kRadians); }
  glm::dvec3 fromDown(double deg) const { return forward * std::sin(deg * kRadians) - up * std::cos(deg * kRadians); }
  glm::dvec3 fromForward(double deg) const { return forward * std::cos(deg * kRadians) + up * std::sin(deg * kRadians); }
};

SideMarkers side(const Angles& a, const BodyFrame& f, const BodyDimensions& b, glm::dvec3 root, double lateral) {
  SideMarkers m;
  const glm::dvec3 out = f.right * lateral;  // towards this side
  m.p[kWaist] = root + out * b.hipHalfWidth;
  m.shoulderCentre = root + f.fromUp(a[kTrunk]) * b.trunk;
  m.headJoint = m.shoulderCentre + f.fromUp(a[kNeck]) * b.neck;
  const glm::dvec3 headUp = f.fromUp(a[kHead]);
  m.headTop = m.headJoint + headUp * b.head;
  // Eye corner and temple: on the face side of the head, a little below its middle.
  const glm::dvec3 headForward = glm::normalize(glm::cross(headUp, f.right));  // head's forward, tilted with it
  const glm::dvec3 headCentre = m.headJoint + headUp * (0.5 * b.head);
  m.p[kEyeCorner] = headCentre + headForward * (0.8 * b.headRadius) + out * (0.45 * b.headRadius);
  m.p[kTemple] = headCentre + headUp * (0.15 * b.head) + headForward * (0.3 * b.headRadius) + out * (0.85 * b.headRadius);
  m.p[kShoulder] = m.shoulderCentre + out * b.shoulderHalfWidth;
  m.p[kElbow] = m.p[kShoulder] + f.fromDown(a[kUpperArm]) * b.upperArm;
  const glm::dvec3 forearm = f.fromDown(a[kForearm]);
  m.p[kWrist] = m.p[kElbow] + forearm * b.forearm;
  m.hand = m.p[kWrist] + forearm * (0.45 * b.hand);
  m.hipJoint = root + out * b.hipHalfWidth;
  m.p[kKnee] = m.hipJoint + f.fromDown(a[kThigh]) * b.thigh;
  m.ankle = m.p[kKnee] + f.fromDown(a[kShank]) * b.shank;
  const glm::dvec3 foot = f.fromForward(a[kFoot]);
  m.p[kToe] = m.ankle + foot * b.ankleToToe;
  // The heel: behind the ankle along the foot and down to the sole.
  // forward × right is down (right-handed, Y up: +X × +Z = −Y).
  const glm::dvec3 sole = glm::normalize(glm::cross(foot, f.right));  // perpendicular to the foot, downwards when flat
  m.p[kHeel] = m.ankle - foot * b.heelBehindAnkle + sole * (b.ankleHeight - b.footRadius);
  return m;
}

// Rolls p about the forward axis through the ground point below the root.
glm::dvec3 roll(glm::dvec3 p, glm::dvec3 pivot, glm::dvec3 axis, double angle) {
  const glm::dvec3 v = p - pivot;
  const double c = std::cos(angle), s = std::sin(angle);
  return pivot + v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

void rollSide(SideMarkers& m, glm::dvec3 pivot, glm::dvec3 axis, double angle) {
  for (auto& p : m.p) p = roll(p, pivot, axis, angle);
  for (glm::dvec3* p : {&m.ankle, &m.hipJoint, &m.headTop, &m.headJoint, &m.shoulderCentre, &m.hand}) *p = roll(*p, pivot, axis, angle);
}

}  // namespace

BodyMarkers markers(const BodyPose& pose, const BodyDimensions& body) {
  const BodyFrame f(pose.heading);
  BodyMarkers m{side(pose.right, f, body, pose.root, +1.0), side(pose.left, f, body, pose.root, -1.0)};
  if (pose.lean != 0.0) {
    // About +forward, a positive rotation tips up towards +right (forward × up = right); a lean to
    // the left is the negative rotation.
    const glm::dvec3 pivot(pose.root.x, 0.0, pose.root.z);
    rollSide(m.right, pivot, f.forward, -pose.lean);
    rollSide(m.left, pivot, f.forward, -pose.lean);
  }
  return m;
}

void appendBodyGeometry(const BodyMarkers& m, const BodyDimensions& b, std::vector<Capsule>& capsules,
                        std::vector<Sphere>& spheres) {
  auto limb = [&](const char* name, glm::dvec3 a, glm::dvec3 c, double r, const char* material) {
    capsules.push_back(Capsule{name, a, c, r, material});
  };
  for (int s = 0; s < 2; ++s) {
    const SideMarkers& x = s == 0 ? m.right : m.left;
    const std::string p = s == 0 ? "r_" : "l_";
    limb((p + "thigh").c_str(), x.hipJoint, x.p[kKnee], b.thighRadius, "body");
    limb((p + "shank").c_str(), x.p[kKnee], x.ankle, b.shankRadius, "body");
    // The foot runs heel to toe; the heel marker sits one foot radius above the sole line, so the
    // capsule's underside is the sole.
    limb((p + "foot").c_str(), x.p[kHeel], x.p[kToe], b.footRadius, "shoe");
    limb((p + "upper_arm").c_str(), x.p[kShoulder], x.p[kElbow], b.upperArmRadius, "body");
    limb((p + "forearm").c_str(), x.p[kElbow], x.p[kWrist], b.forearmRadius, "body");
    spheres.push_back(Sphere{p + "hand", x.hand, b.handRadius, "skin"});
  }
  const glm::dvec3 waist = 0.5 * (m.right.hipJoint + m.left.hipJoint);
  const glm::dvec3 shoulders = 0.5 * (m.right.shoulderCentre + m.left.shoulderCentre);
  limb("pelvis", m.right.hipJoint, m.left.hipJoint, b.pelvisRadius, "body");
  limb("trunk", waist, shoulders, b.trunkRadius, "body");
  limb("shoulders", m.right.p[kShoulder], m.left.p[kShoulder], b.shoulderRadius, "body");
  const glm::dvec3 headJoint = 0.5 * (m.right.headJoint + m.left.headJoint);
  const glm::dvec3 headTop = 0.5 * (m.right.headTop + m.left.headTop);
  limb("neck", shoulders, headJoint, b.neckRadius, "skin");
  spheres.push_back(Sphere{"head", 0.5 * (headJoint + headTop), b.headRadius, "skin"});
}

double lowestFootPoint(const BodyMarkers& m, const BodyDimensions& b) {
  double low = 1e30;
  for (const SideMarkers* x : {&m.right, &m.left})
    low = std::min({low, x->p[kHeel].y - b.footRadius, x->p[kToe].y - b.footRadius});
  return low;
}

}  // namespace hashire::motion
