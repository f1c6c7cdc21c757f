#pragma once
// The paper's eight sagittal segment angles θ1…θ8 (our definition, docs/motion.md), in degrees,
// positive = forward (towards the direction of travel); for the foot, the sole's pitch from flat,
// positive = toe up (so that any body's foot stands flat at 0, whatever its skeleton's ankle height).

#include <array>
#include <string_view>

namespace hashire::motion {

enum Angle { kHead = 0, kNeck, kTrunk, kUpperArm, kForearm, kThigh, kShank, kFoot, kAngleCount };

using Angles = std::array<double, kAngleCount>;

struct AngleRange {
  double min = 0.0, max = 0.0;  // degrees
};

constexpr std::array<std::string_view, kAngleCount> kAngleNames = {"head", "neck", "trunk", "upper_arm", "forearm", "thigh", "shank", "foot"};

}  // namespace hashire::motion
