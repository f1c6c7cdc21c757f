#include "motion/body/bvh_skeleton.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#define GLM_ENABLE_EXPERIMENTAL  // gtx/: GLM's extensions, of which euler_angles is one
#include <glm/gtx/euler_angles.hpp>

#include "base/check.h"

namespace hashire::motion {

namespace {

using std::numbers::pi;
constexpr double kDegrees = 180.0 / pi;

// Each segment's orientation in the body frame (X forward, Y up, Z right) as a rotation about +Z, in
// degrees, from its rest direction. skeleton.cpp measures limbs from the downward vertical and
// forward-positive: turning −Y towards +X is a positive rotation about +Z. The trunk, neck and head
// are measured from the upward vertical: turning +Y towards +X is negative. The foot is measured
// from the horizontal forward, toe up: turning +X towards +Y is positive.
// kHips is the root's frame, the body frame itself.
enum Segment { kHips, kTrunkSeg, kNeckSeg, kHeadSeg, kUpperArmSeg, kForearmSeg, kThighSeg, kShankSeg, kFootSeg, kSegmentCount };

std::array<double, kSegmentCount> segmentAngles(const Angles& a) {
  return {0.0, -a[kTrunk], -a[kNeck], -a[kHead], a[kUpperArm], a[kForearm], a[kThigh], a[kShank], a[kFoot]};
}

// One side's joints in the order they are written (depth first), with the segment whose frame each
// one carries (the hand carries the forearm's: the model has no wrist angle) and its parent's.
struct Part {
  const char* name;  // after "Right"/"Left"; nullptr for an End Site
  int parent;        // index within the side's list; −1 = Hips
  Segment segment;
};
// The legs are written from their world positions (legChannels), not from angles: inverse kinematics
// takes them out of the sagittal plane. The heel and the ball (ToeBase) are rigid on the foot: their
// rotations are 0. The heel is a joint of its own at the ankle, with the heel point as its End Site,
// so that every joint has at most one End Site and an End Site is always its joint's only child.
constexpr std::array<Part, 7> kLeg = {{{"UpLeg", -1, kThighSeg},
                                       {"Leg", 0, kShankSeg},
                                       {"Foot", 1, kFootSeg},
                                       {"Heel", 2, kFootSeg} /* at the ankle */,
                                       {nullptr, 3, kFootSeg} /* the heel */,
                                       {"ToeBase", 2, kFootSeg} /* the ball */,
                                       {nullptr, 5, kFootSeg} /* the toes' tip */}};
constexpr std::array<Part, 8> kUpper = {{{"Spine", -1, kTrunkSeg},
                                         {"Neck", 0, kNeckSeg},
                                         {"Head", 1, kHeadSeg},
                                         {nullptr, 2, kHeadSeg} /* top */,
                                         {"Arm", 0, kUpperArmSeg},
                                         {"ForeArm", 4, kForearmSeg},
                                         {"Hand", 5, kForearmSeg},
                                         {nullptr, 6, kForearmSeg} /* fingertips */}};

// Rest positions of one side's parts, from markers() of the all-zero pose at the origin.
std::array<glm::dvec3, kLeg.size()> legRest(const SideMarkers& m) {
  return {m.hipJoint, m.p[kKnee], m.ankle, m.ankle, m.p[kHeel], m.p[kToe], m.toeTip};
}
std::array<glm::dvec3, kUpper.size()> upperRest(const SideMarkers& m, const BodyDimensions& b) {
  // The fingertips: the whole hand (Winter's wrist to fingertip) along the forearm, through the hand
  // sphere's centre.
  const glm::dvec3 fingertips = m.p[kWrist] + glm::normalize(m.hand - m.p[kWrist]) * b.hand;
  return {glm::dvec3(0.0), m.shoulderCentre, m.headJoint, m.headTop, m.p[kShoulder], m.p[kElbow], m.p[kWrist], fingertips};
}

constexpr std::array<BvhChannel, 3> kRotations = {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};

// Appends one side's parts; returns the joint index of each.
template <std::size_t N>
std::array<int, N> addParts(BvhClip& clip, const std::array<Part, N>& parts, const std::array<glm::dvec3, N>& rest, const std::string& side) {
  std::array<int, N> index{};
  for (std::size_t i = 0; i < N; ++i) {
    const Part& part = parts[i];
    BvhJoint joint;
    joint.parent = part.parent < 0 ? 0 : index[static_cast<std::size_t>(part.parent)];
    const glm::dvec3 parentRest = part.parent < 0 ? glm::dvec3(0.0) : rest[static_cast<std::size_t>(part.parent)];
    joint.offset = rest[i] - parentRest;
    if (part.name) {
      joint.name = side + part.name;
      joint.channels.assign(kRotations.begin(), kRotations.end());
      joint.firstChannel = clip.channelCount;
      clip.channelCount += 3;
    } else {
      joint.name = clip.joints[static_cast<std::size_t>(joint.parent)].name + "_End";  // as parseBvh names End Sites
      joint.endSite = true;
    }
    index[i] = static_cast<int>(clip.joints.size());
    clip.joints.push_back(joint);
  }
  return index;
}

// The rotation Rz(z)·Rx(x)·Ry(y) as three angles (radians), the order the channels are listed in
// (tests/motion/euler_angles_test.cpp: GLM's ZXY is the reader's Zrotation Xrotation Yrotation).
glm::dvec3 eulerZXY(const glm::dmat3& r) {
  glm::dvec3 e;
  glm::extractEulerAngleZXY(glm::dmat4(r), e.x, e.y, e.z);
  return e;
}

// Writes the Z rotation of each of one side's joints (its X and Y stay 0); returns the next joint's channels.
template <std::size_t N>
double* sideChannels(const std::array<Part, N>& parts, const std::array<double, kSegmentCount>& angles, double* v) {
  for (const Part& part : parts) {
    if (!part.name) continue;
    const Segment parent = part.parent < 0 ? kHips : parts[static_cast<std::size_t>(part.parent)].segment;
    *v = angles[part.segment] - angles[parent];
    v += 3;
  }
  return v;
}

// The world rotation of a limb segment whose rest direction is straight down with its hinge along
// +Z (the body's right), now pointing along `direction` with its hinge along `axis`.
glm::dmat3 limbRotation(glm::dvec3 direction, glm::dvec3 axis) {
  const glm::dvec3 f1 = glm::normalize(direction);
  const glm::dvec3 f3 = glm::normalize(axis - f1 * glm::dot(axis, f1));
  const glm::dvec3 f2 = glm::cross(f3, f1);
  // Rest frame: e1 = −Y (down), e3 = +Z, e2 = e3 × e1 = +X. R maps e_k to f_k.
  const glm::dmat3 world(f1, f2, f3), rest(glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1));
  return world * glm::transpose(rest);
}

// One leg's UpLeg, Leg, Foot, Heel and ToeBase rotations (ZXY Euler, degrees) relative to their parents.
// The rest pose's foot is flat, its ankle → toe line `flatDeg` from the horizontal.
double* legChannels(const glm::dmat3& hips, const glm::dvec3& hip, const LegPose& leg, double flatDeg, double* v) {
  const glm::dmat3 thigh = limbRotation(leg.knee - hip, leg.kneeAxis);
  const glm::dmat3 shank = limbRotation(leg.ankle - leg.knee, leg.kneeAxis);
  const glm::dmat3 rest(glm::eulerAngleZ(flatDeg / kDegrees));
  const glm::dmat3 foot = glm::dmat3(leg.footForward, leg.footUp, glm::cross(leg.footForward, leg.footUp)) * glm::transpose(rest);
  for (const glm::dmat3& local : {glm::transpose(hips) * thigh, glm::transpose(thigh) * shank, glm::transpose(shank) * foot}) {
    const glm::dvec3 e = eulerZXY(local) * kDegrees;
    v[0] = e.x, v[1] = e.y, v[2] = e.z;
    v += 3;
  }
  return v + 6;  // the heel and the ball: rigid, all zero
}

constexpr int kRootChannels = 6;
constexpr int kChannels = kRootChannels + 2 * 3 * (5 + 6);  // per side: 5 leg joints and 6 upper-body joints

// Moves each angle onto the turn nearest the same channel's value in the previous frame, so that
// curves in an animation editor stay continuous.
void unwrapAgainst(double* v, const double* previous) {
  for (int c = 0; c < kChannels; ++c)
    if (c >= 3) v[c] += 360.0 * std::round((previous[c] - v[c]) / 360.0);
}

}  // namespace

BvhBody bvhBody(const BodyDimensions& body) {
  BvhBody bvh;
  bvh.clip.source = "hashire";
  bvh.clip.joints.push_back(BvhJoint{
      "Hips",
      -1,
      glm::dvec3(0.0),
      {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition, BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation},
      0,
      false});
  bvh.clip.channelCount = kRootChannels;
  // The rest pose at the origin, heading 0: the body frame is the world frame.
  const BodyMarkers rest = markers(BodyPose{}, body);
  // Legs first, then the upper halves, as in CMU's files.
  for (int s = 0; s < 2; ++s) {
    BvhSideJoints& j = s == 0 ? bvh.right : bvh.left;
    const auto leg = addParts(bvh.clip, kLeg, legRest(s == 0 ? rest.right : rest.left), s == 0 ? "Right" : "Left");
    j.hipJoint = leg[0], j.knee = leg[1], j.ankle = leg[2], j.heelJoint = leg[3], j.heel = leg[4], j.toe = leg[5], j.tip = leg[6];
  }
  for (int s = 0; s < 2; ++s) {
    BvhSideJoints& j = s == 0 ? bvh.right : bvh.left;
    const auto upper = addParts(bvh.clip, kUpper, upperRest(s == 0 ? rest.right : rest.left, body), s == 0 ? "Right" : "Left");
    j.spine = upper[0], j.shoulderCentre = upper[1], j.headJoint = upper[2], j.headTop = upper[3];
    j.shoulder = upper[4], j.elbow = upper[5], j.wrist = upper[6], j.fingertips = upper[7];
  }
  HASHIRE_CHECK(bvh.clip.channelCount == kChannels, "bvhBody: the channel layout changed without appendBvhFrame");
  return bvh;
}

void appendBvhFrame(BvhBody& bvh, const BodyPose& pose, const BodyDimensions& body) {
  BvhClip& clip = bvh.clip;
  HASHIRE_CHECK(clip.channelCount == kChannels, "appendBvhFrame: not a clip made by bvhBody");
  const std::size_t at = clip.values.size();
  clip.values.resize(at + kChannels, 0.0);  // X and Y rotations of the upper body stay 0
  double* v = clip.values.data() + at;
  // The root: heading turns the body frame about +Y; the lean then rolls the pelvis and all above it
  // about the forward axis through the ground point below the waist, by −lean (skeleton.cpp).
  // Rolling about the world's forward axis after the heading is rolling about the body's +X before it.
  // (glm::eulerAngleYX is Ry·Rx.)
  const glm::dmat3 hips(glm::eulerAngleYX(pose.heading, -pose.lean));
  const PelvisFrame pelvis = pelvisFrame(pose);
  const glm::dvec3 euler = eulerZXY(hips) * kDegrees;
  for (int i = 0; i < 3; ++i) v[i] = pelvis.waist[i], v[3 + i] = euler[i];
  double* channel = v + kRootChannels;
  for (int s = 0; s < 2; ++s) {
    const LegPose leg = pose.legs ? (*pose.legs)[static_cast<std::size_t>(s)] : legFromAngles(s == 0 ? pose.right : pose.left, pelvis, body, s);
    channel = legChannels(hips, hipJoint(pelvis, body, s), leg, flatFootDeg(body), channel);
  }
  // The upper halves: each segment's angle less its parent's, about the lateral axis (Z).
  for (int s = 0; s < 2; ++s) channel = sideChannels(kUpper, segmentAngles(s == 0 ? pose.right : pose.left), channel);
  if (at >= static_cast<std::size_t>(kChannels)) unwrapAgainst(v, v - kChannels);
}

}  // namespace hashire::motion
