#pragma once
// Forward kinematics from the eight sagittal angles (both sides) to the paper's nine markers per side
// and to capsule limbs in the geometry schema. Each side's upper body moves in a vertical plane
// parallel to the direction of travel (the paper's sagittal model), offset laterally by the shoulder
// and hip widths. The legs either do the same (from the thigh, shank and foot angles) or are given in
// the world, as inverse kinematics places them on their footprints (BodyPose::legs).
// Conventions: heading 0 = +X, counter-clockwise seen from above; the body's right is +Z at heading 0;
// `lean` rolls the pelvis and everything above it about the ground point below the root (positive =
// towards the left, as into a left turn).

#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/scene_description.h"
#include "motion/angles.h"
#include "motion/body/body_dimensions.h"

namespace hashire::motion {

// One leg below its hip joint, in the world. Lengths are the body's: the thigh and shank are rigid.
struct LegPose {
  glm::dvec3 knee{0.0}, ankle{0.0};
  glm::dvec3 kneeAxis{0.0, 0.0, 1.0};     // the knee's hinge: thigh and shank lie in the plane it is normal to
  glm::dvec3 footForward{1.0, 0.0, 0.0};  // unit, ankle towards the ball (the toe marker)
  glm::dvec3 footUp{0.0, 1.0, 0.0};       // unit, perpendicular to footForward, towards the instep
};

struct BodyPose {
  Angles right{}, left{};  // degrees
  glm::dvec3 root{0.0};    // waist (hip centre) before the lean: x, z its ground point, y its height
  double heading = 0.0;    // radians
  double lean = 0.0;       // radians
  // [0] right, [1] left. When empty, the legs follow the thigh, shank and foot angles.
  std::optional<std::array<LegPose, 2>> legs;
};

// Rotates v about the unit axis by `radians` (right-handed).
glm::dvec3 rotateAbout(glm::dvec3 v, glm::dvec3 axis, double radians);

// The pelvis in the world: the body frame after heading and lean, and the waist (hip centre) rolled
// with it about the ground point below it.
struct PelvisFrame {
  glm::dvec3 forward{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0}, right{0.0, 0.0, 1.0};
  glm::dvec3 waist{0.0};
  // Sagittal directions (degrees, forward-positive) in this frame.
  glm::dvec3 fromUp(double deg) const;
  glm::dvec3 fromDown(double deg) const;
  glm::dvec3 fromForward(double deg) const;
};
PelvisFrame pelvisFrame(const BodyPose& pose);
// Side 0 right, 1 left.
glm::dvec3 hipJoint(const PelvisFrame& pelvis, const BodyDimensions& body, int side);
// The leg the angles give (thigh, shank, foot), hanging from its hip joint.
LegPose legFromAngles(const Angles& angles, const PelvisFrame& pelvis, const BodyDimensions& body, int side);

// The foot's points for a leg: heel marker, toe marker (the ball) and the toes' tip, one foot radius
// beyond the ball. The heel and toe markers lie on the foot capsule's axis.
struct FootMarkers {
  glm::dvec3 heel{0.0}, toe{0.0}, tip{0.0};
};
FootMarkers footMarkers(const LegPose& leg, const BodyDimensions& body);

// The foot angle (θ8, degrees) at which this body's foot is flat: heel and ball capsule ends at the
// same height. The toe marker is a little lower than the ankle then, so it is slightly negative.
double flatFootDeg(const BodyDimensions& body);
// The leg's foot flat on the ground (sole at y = 0) with its ankle above `ground` (y ignored), facing
// `forward` (horizontal, unit), the knee's hinge horizontal and to its right. The knee is not placed.
LegPose flatFootOnGround(glm::dvec3 ground, glm::dvec3 forward, const BodyDimensions& body);

enum Marker { kEyeCorner = 0, kTemple, kShoulder, kElbow, kWrist, kWaist, kKnee, kHeel, kToe, kMarkerCount };

struct SideMarkers {
  std::array<glm::dvec3, kMarkerCount> p;
  glm::dvec3 ankle{0.0}, hipJoint{0.0}, headTop{0.0}, headJoint{0.0}, shoulderCentre{0.0}, hand{0.0};
  glm::dvec3 toeTip{0.0};
  LegPose leg;  // the leg the markers come from (knee, ankle and the foot's frame)
};

struct BodyMarkers {
  SideMarkers right, left;
};

BodyMarkers markers(const BodyPose& pose, const BodyDimensions& body);

// The capsules and spheres of the body, named r_thigh, l_shank, trunk, head, … (docs/motion.md).
void appendBodyGeometry(const BodyMarkers& m, const BodyDimensions& body, std::vector<Capsule>& capsules, std::vector<Sphere>& spheres);

// The lowest point of either foot's capsule (m above the ground).
double lowestFootPoint(const BodyMarkers& m, const BodyDimensions& body);

}  // namespace hashire::motion
