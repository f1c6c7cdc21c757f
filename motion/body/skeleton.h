#pragma once
// Forward kinematics from the eight sagittal angles (both sides) to the paper's nine markers per side
// and to capsule limbs in the geometry schema. Each side's limbs move in a vertical plane parallel to
// the direction of travel (the paper's sagittal model), offset laterally by the shoulder and hip
// widths. Conventions: heading 0 = +X, counter-clockwise seen from above; the body's right is +Z at
// heading 0; `lean` rolls the whole body about the ground point below the root (positive = towards
// the left, as into a left turn).

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/scene_description.h"
#include "motion/angles.h"
#include "motion/body/body_dimensions.h"

namespace hashire::motion {

struct BodyPose {
  Angles right{}, left{};  // degrees
  glm::dvec3 root{0.0};    // waist (hip centre) in world; y = height above the ground
  double heading = 0.0;    // radians
  double lean = 0.0;       // radians
};

enum Marker { kEyeCorner = 0, kTemple, kShoulder, kElbow, kWrist, kWaist, kKnee, kHeel, kToe, kMarkerCount };

struct SideMarkers {
  std::array<glm::dvec3, kMarkerCount> p;
  glm::dvec3 ankle{0.0}, hipJoint{0.0}, headTop{0.0}, headJoint{0.0}, shoulderCentre{0.0}, hand{0.0};
};

struct BodyMarkers {
  SideMarkers right, left;
};

BodyMarkers markers(const BodyPose& pose, const BodyDimensions& body);

// The capsules and spheres of the body, named r_thigh, l_shank, trunk, head, … (docs/motion.md).
void appendBodyGeometry(const BodyMarkers& m, const BodyDimensions& body, std::vector<Capsule>& capsules,
                        std::vector<Sphere>& spheres);

// The lowest point of either foot's capsule (m above the ground).
double lowestFootPoint(const BodyMarkers& m, const BodyDimensions& body);

}  // namespace hashire::motion
