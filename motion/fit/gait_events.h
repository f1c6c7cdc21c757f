#pragma once
// Events found in a foot's height over time. A foot strike is where the height falls through a
// threshold 10 % of its range above its lowest value (linearly interpolated between frames): with
// the ankle joint 6–8 cm above the ground in stance, that is the frame the foot reaches the ground,
// for heel and forefoot strikers alike, and it scales with each subject's own foot.

#include <vector>

namespace hashire::motion {

constexpr double kStrikeThreshold = 0.10;  // fraction of the height range above the minimum

// Times (seconds, `time` interpolated) at which `height` falls through the threshold.
std::vector<double> footStrikes(const std::vector<double>& time, const std::vector<double>& height);
// Times at which it rises through the same threshold (the foot leaves the ground).
std::vector<double> footLiftOffs(const std::vector<double>& time, const std::vector<double>& height);

}  // namespace hashire::motion
