#pragma once
// From a BVH clip to what the models are fitted on: per frame, the eight sagittal angles of the right
// side, the root's position along the direction of travel and its height above the ground, and the
// feet heights. The sagittal plane is the vertical plane containing the direction of travel: the
// horizontal displacement of the root over the analysed frames.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "motion/angles.h"
#include "motion/bvh/bvh.h"

namespace hashire::motion {

// Which joints of the capture stand for the paper's nine markers (defaults: the CMU skeleton).
struct MarkerJoints {
  std::string root = "Hips";  // the capture's root (checked to exist)
  std::string head = "Head";  // head joint; its End Site is the top of the head
  std::string rightShoulder = "RightArm", leftShoulder = "LeftArm";
  std::string rightElbow = "RightForeArm", rightWrist = "RightHand";
  // The waist marker is the midpoint of the hip joints (CMU's Hips joint sits ~10 cm above them).
  std::string rightHip = "RightUpLeg", leftHip = "LeftUpLeg";
  std::string rightKnee = "RightLeg", rightAnkle = "RightFoot", rightToe = "RightToeBase";
  std::string leftAnkle = "LeftFoot", leftToe = "LeftToeBase";
};

struct CaptureSettings {
  double metresPerUnit = 0.056444;  // CMU's units (≈ 1/0.45 inch... per the database notes)
  int skipFrames = 1;               // CMU's BVH conversion starts with a T-pose reference frame
  MarkerJoints joints;
};

struct SagittalFrame {
  double time = 0.0;         // seconds from the first analysed frame
  Angles angles{};           // degrees, right side; the foot's pitch from flat (see SagittalClip::footFlatDeg)
  double rootForward = 0.0;  // waist (hip-joint midpoint), metres along travel from its first position
  double rootHeight = 0.0;   // waist, metres above the ground
  double rightAnkleHeight = 0.0, rightToeHeight = 0.0, leftAnkleHeight = 0.0, leftToeHeight = 0.0;
  double rightAnkleForward = 0.0, leftAnkleForward = 0.0;  // metres along travel from the first frame's root
};

struct SagittalClip {
  std::string source;
  double frameTime = 0.0;
  glm::dvec3 forward{1.0, 0.0, 0.0};  // unit, horizontal, in the capture's axes
  double speedKmh = 0.0;              // mean horizontal root speed along `forward`
  double groundHeight = 0.0;          // capture height (metres) taken as the ground: the lowest foot joint
  double legLength = 0.0;             // right hip to knee to ankle (metres), to scale heights between bodies
  // The ankle → toe-base angle while the right foot stands flat (both joints within kFlatFootMetres
  // of their lowest): −17° to −25° in CMU's skeletons, whose ankle joint sits far above the toe base.
  // Frames store the foot angle less this, the sole's pitch from flat, so that any body's foot can
  // take it (docs/motion.md, "The eight angles").
  double footFlatDeg = 0.0;
  std::vector<SagittalFrame> frames;
};

constexpr double kFlatFootMetres = 0.015;

// Throws UserError naming the file for a missing joint, too few frames or a clip that does not move
// horizontally (no direction of travel).
SagittalClip analyseClip(const BvhClip& clip, const CaptureSettings& settings);

}  // namespace hashire::motion
