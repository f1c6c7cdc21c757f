#pragma once
// The paper's eight sagittal segment angles θ1…θ8 (our definition, docs/motion.md), in degrees,
// positive = forward (towards the direction of travel); for the foot, positive = toe up.

#include <array>
#include <string_view>

namespace hashire::motion {

enum Angle { kHead = 0, kNeck, kTrunk, kUpperArm, kForearm, kThigh, kShank, kFoot, kAngleCount };

using Angles = std::array<double, kAngleCount>;

constexpr std::array<std::string_view, kAngleCount> kAngleNames = {"head", "neck", "trunk", "upper_arm",
                                                                   "forearm", "thigh", "shank", "foot"};

}  // namespace hashire::motion
