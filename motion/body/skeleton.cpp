#include "motion/body/skeleton.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace hashire::motion {

namespace {

constexpr double kRadians = std::numbers::pi / 180.0;

double sideSign(int side) { return side == 0 ? 1.0 : -1.0; }

SideMarkers upperSide(const Angles& a, const PelvisFrame& f, const BodyDimensions& b, int side) {
  SideMarkers m;
  const glm::dvec3 out = f.right * sideSign(side);  // towards this side
  m.hipJoint = hipJoint(f, b, side);
  m.p[kWaist] = m.hipJoint;
  m.shoulderCentre = f.waist + f.fromUp(a[kTrunk]) * b.trunk;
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
  return m;
}

void placeLeg(SideMarkers& m, const LegPose& leg, const BodyDimensions& b) {
  m.leg = leg;
  m.p[kKnee] = leg.knee;
  m.ankle = leg.ankle;
  const FootMarkers foot = footMarkers(leg, b);
  m.p[kHeel] = foot.heel;
  m.p[kToe] = foot.toe;
  m.toeTip = foot.tip;
}

}  // namespace

glm::dvec3 rotateAbout(glm::dvec3 v, glm::dvec3 axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

glm::dvec3 PelvisFrame::fromUp(double deg) const { return forward * std::sin(deg * kRadians) + up * std::cos(deg * kRadians); }
glm::dvec3 PelvisFrame::fromDown(double deg) const { return forward * std::sin(deg * kRadians) - up * std::cos(deg * kRadians); }
glm::dvec3 PelvisFrame::fromForward(double deg) const { return forward * std::cos(deg * kRadians) + up * std::sin(deg * kRadians); }

PelvisFrame pelvisFrame(const BodyPose& pose) {
  PelvisFrame f;
  f.forward = {std::cos(pose.heading), 0.0, -std::sin(pose.heading)};
  f.right = {std::sin(pose.heading), 0.0, std::cos(pose.heading)};
  // About +forward, a positive rotation tips up towards +right (forward × up = right); a lean to the
  // left is the negative rotation.
  f.up = rotateAbout(glm::dvec3(0.0, 1.0, 0.0), f.forward, -pose.lean);
  f.right = rotateAbout(f.right, f.forward, -pose.lean);
  f.waist = glm::dvec3(pose.root.x, 0.0, pose.root.z) + f.up * pose.root.y;
  return f;
}

glm::dvec3 hipJoint(const PelvisFrame& f, const BodyDimensions& b, int side) { return f.waist + f.right * (sideSign(side) * b.hipHalfWidth); }

LegPose legFromAngles(const Angles& a, const PelvisFrame& f, const BodyDimensions& b, int side) {
  LegPose leg;
  leg.knee = hipJoint(f, b, side) + f.fromDown(a[kThigh]) * b.thigh;
  leg.ankle = leg.knee + f.fromDown(a[kShank]) * b.shank;
  leg.kneeAxis = f.right;
  // The model's foot angle is the sole's pitch from flat; this body's flat foot is flatFootDeg.
  leg.footForward = f.fromForward(a[kFoot] + flatFootDeg(b));
  leg.footUp = f.fromForward(a[kFoot] + flatFootDeg(b) + 90.0);
  return leg;
}

FootMarkers footMarkers(const LegPose& leg, const BodyDimensions& b) {
  FootMarkers m;
  m.toe = leg.ankle + leg.footForward * b.ankleToToe;
  // The heel: behind the ankle along the foot and down towards the sole, one foot radius above it, so
  // that the capsule's underside is the sole.
  m.heel = leg.ankle - leg.footForward * b.heelBehindAnkle - leg.footUp * (b.ankleHeight - b.footRadius);
  m.tip = m.toe + leg.footForward * b.footRadius;
  return m;
}

double flatFootDeg(const BodyDimensions& b) { return -std::atan2(b.ankleHeight - b.footRadius, b.ankleToToe + b.heelBehindAnkle) / kRadians; }

LegPose flatFootOnGround(glm::dvec3 ground, glm::dvec3 forward, const BodyDimensions& b) {
  const double flat = flatFootDeg(b) * kRadians;
  LegPose leg;
  const glm::dvec3 up(0.0, 1.0, 0.0);
  leg.footForward = forward * std::cos(flat) + up * std::sin(flat);
  leg.footUp = -forward * std::sin(flat) + up * std::cos(flat);
  leg.kneeAxis = glm::cross(forward, up);
  // The toe marker one foot radius above the ground.
  leg.ankle = glm::dvec3(ground.x, b.footRadius - b.ankleToToe * std::sin(flat), ground.z);
  return leg;
}

BodyMarkers markers(const BodyPose& pose, const BodyDimensions& body) {
  const PelvisFrame f = pelvisFrame(pose);
  BodyMarkers m{upperSide(pose.right, f, body, 0), upperSide(pose.left, f, body, 1)};
  for (int s = 0; s < 2; ++s) {
    const Angles& a = s == 0 ? pose.right : pose.left;
    placeLeg(s == 0 ? m.right : m.left, pose.legs ? (*pose.legs)[static_cast<std::size_t>(s)] : legFromAngles(a, f, body, s), body);
  }
  return m;
}

void appendBodyGeometry(const BodyMarkers& m, const BodyDimensions& b, std::vector<Capsule>& capsules, std::vector<Sphere>& spheres) {
  auto limb = [&](const char* name, glm::dvec3 a, glm::dvec3 c, double r, const char* material) {
    capsules.push_back(Capsule{name, a, c, r, material, {}});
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
    spheres.push_back(Sphere{p + "hand", x.hand, b.handRadius, "skin", {}});
  }
  const glm::dvec3 waist = 0.5 * (m.right.hipJoint + m.left.hipJoint);
  const glm::dvec3 shoulders = 0.5 * (m.right.shoulderCentre + m.left.shoulderCentre);
  limb("pelvis", m.right.hipJoint, m.left.hipJoint, b.pelvisRadius, "body");
  limb("trunk", waist, shoulders, b.trunkRadius, "body");
  limb("shoulders", m.right.p[kShoulder], m.left.p[kShoulder], b.shoulderRadius, "body");
  const glm::dvec3 headJoint = 0.5 * (m.right.headJoint + m.left.headJoint);
  const glm::dvec3 headTop = 0.5 * (m.right.headTop + m.left.headTop);
  limb("neck", shoulders, headJoint, b.neckRadius, "skin");
  spheres.push_back(Sphere{"head", 0.5 * (headJoint + headTop), b.headRadius, "skin", {}});
}

double lowestFootPoint(const BodyMarkers& m, const BodyDimensions& b) {
  double low = 1e30;
  for (const SideMarkers* x : {&m.right, &m.left}) low = std::min({low, x->p[kHeel].y - b.footRadius, x->p[kToe].y - b.footRadius});
  return low;
}

}  // namespace hashire::motion
