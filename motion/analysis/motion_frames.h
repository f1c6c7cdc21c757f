#pragma once
// A motion as `hashire analyze` measures it: per frame, the few points every measurement needs (the
// waist, the shoulder centre and each foot's ankle and ball), in metres with Y up, plus every joint's
// local rotation for the largest per-frame joint change. Captures and generated motion both arrive
// here through a BVH clip and the same joint names, so that one piece of code measures both
// (docs/analysis.md).

#include <array>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "motion/bvh/bvh.h"

namespace hashire::motion {

struct FootPoints {
  glm::dvec3 ankle{0.0}, ball{0.0};  // the ankle joint and the ball of the foot (CMU's toe base)
  glm::dvec3 tip{0.0};               // the toes' end: the ball joint's End Site
  glm::dvec3 heel{0.0};              // the heel joint's End Site, where the skeleton has one (hashire's)
  bool hasHeel = false;
};

struct AnalysisFrame {
  glm::dvec3 waist{0.0};  // midpoint of the hip joints
  glm::dvec3 rightHip{0.0}, leftHip{0.0};
  glm::dvec3 shoulderCentre{0.0};  // midpoint of the shoulder joints
  std::array<FootPoints, 2> feet;  // [0] right, [1] left
};

// Where the ground is. A capture does not say: its floor is *calibrated*, each foot point's planted
// height being the lowest it reaches in the clip (both feet pooled), so that penetration cannot be
// measured. Generated motion knows it exactly: the ground is y = 0 and the points' planted heights
// are the body's ankle height and foot radius.
struct Floor {
  bool exact = false;
  double ankleHeight = 0.0;  // the ankle point's height (y) when that foot is planted flat
  double ballHeight = 0.0;   // the ball point's height when planted
  double tipHeight = 0.0;    // the toe tip's height when planted
  // Exact floors only: the radius of the sole around the heel and ball points (hashire's foot is a
  // capsule from heel to ball), for penetration.
  double soleRadius = 0.0;
};

struct MotionFrames {
  std::string source;
  double frameTime = 0.0;  // seconds
  std::vector<AnalysisFrame> frames;
  Floor floor;
  std::vector<std::string> jointNames;             // joints with rotation channels
  std::vector<std::vector<glm::dmat3>> rotations;  // [frame][joint]: rotation relative to the parent
};

// Which joints stand for the points (CMU's names; hashire's BVH export uses the same).
struct AnalysisJoints {
  std::string rightHip = "RightUpLeg", leftHip = "LeftUpLeg";
  std::string rightShoulder = "RightArm", leftShoulder = "LeftArm";
  std::string rightAnkle = "RightFoot", leftAnkle = "LeftFoot";
  std::string rightBall = "RightToeBase", leftBall = "LeftToeBase";
  std::string rightHeel = "RightHeel", leftHeel = "LeftHeel";  // optional (hashire's only): the heel is its End Site
};

struct FramesFromBvh {
  double metresPerUnit = 1.0;
  int skipFrames = 0;      // CMU files start with a reference T-pose
  double frameTime = 0.0;  // > 0 overrides the file's (75_03 is labelled 120 fps but was captured at 60)
  AnalysisJoints joints;
};

// Throws UserError naming the file for a missing joint or fewer than 3 frames. The floor is
// calibrated (see Floor).
MotionFrames framesFromBvh(const BvhClip& clip, const FramesFromBvh& options);

// The calibrated floor of `frames` (Floor's rule).
Floor calibratedFloor(const std::vector<AnalysisFrame>& frames);

}  // namespace hashire::motion
