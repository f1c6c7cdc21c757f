#pragma once
// Legs placed where the feet must be: an analytic two-bone solver (hip, knee, ankle) and the stance
// foot as a rocker on its footprint.
//
// The rocker: a footprint is where the foot stands flat (its ankle's ground point and its yaw). The
// sole's pitch from flat comes from the model; toe up (heel strike), the foot turns about its heel
// marker, toe down (push-off) about its toe marker, the centres of the capsule's two end spheres, so
// that the end on the ground never moves and never dips below it: a planted foot cannot slide or
// sink whatever the model says.

#include <glm/vec3.hpp>

#include "motion/body/body_dimensions.h"
#include "motion/body/skeleton.h"

namespace hashire::motion {

struct Footprint {
  glm::dvec3 ground{0.0};  // the ankle's ground point when the foot is flat (y = 0)
  double yaw = 0.0;        // the foot's heading (radians; 0 = +X, counter-clockwise from above)
};

glm::dvec3 headingForward(double yaw);

// The foot on `print` with its sole pitched `pitchDeg` from flat (toe up positive). The knee is not
// placed (solveLeg does that).
LegPose footOnPrint(const Footprint& print, double pitchDeg, const BodyDimensions& body);

// The foot, not on the ground, with its ankle at `ankle`, yaw `yaw` and sole pitch `pitchDeg`.
LegPose footAt(glm::dvec3 ankle, double yaw, double pitchDeg, const BodyDimensions& body);

// Where the ankle sits relative to the footprint's ground point for a pitch: footOnPrint(p).ankle −
// print.ground, the same for any footprint of that yaw.
glm::dvec3 rockerOffset(double yaw, double pitchDeg, const BodyDimensions& body);

// Places the knee for a leg whose foot is `foot` (its ankle, footForward and footUp are kept) hanging
// from `hip`, bending towards `pole` (the knee's forward direction). An ankle beyond the leg's reach
// is pulled in along the hip–ankle line (the foot with it); returns how far (m, 0 when reached).
double solveLeg(glm::dvec3 hip, glm::dvec3 pole, const BodyDimensions& body, LegPose& foot);

// A swinging foot the leg could only reach straight (or not at all) is eased towards the hip along
// the hip–ankle line: from kSoftReachStart of the leg's length it approaches kSoftReachEnd smoothly,
// so that the knee never locks straight and then snaps. Returns how far it moved (m).
constexpr double kSoftReachStart = 0.93, kSoftReachEnd = 0.99;
double softReach(glm::dvec3 hip, const BodyDimensions& body, LegPose& foot);

// How far the hip must come down (m, ≥ 0) for the leg to reach `ankle` with `fraction` of its
// length; 0 when it already does.
constexpr double kReachFraction = 0.995;
double dropToReach(glm::dvec3 hip, glm::dvec3 ankle, const BodyDimensions& body, double fraction = kReachFraction);

}  // namespace hashire::motion
