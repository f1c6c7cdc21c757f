#include "motion/fit/gait_events.h"

#include <algorithm>

namespace hashire::motion {

namespace {

std::vector<double> crossings(const std::vector<double>& time, const std::vector<double>& height, bool falling) {
  std::vector<double> out;
  if (height.size() < 2) return out;
  const auto [lo, hi] = std::minmax_element(height.begin(), height.end());
  const double threshold = *lo + kStrikeThreshold * (*hi - *lo);
  for (std::size_t i = 1; i < height.size(); ++i) {
    const double h0 = height[i - 1], h1 = height[i];
    const bool crossed = falling ? (h0 > threshold && h1 <= threshold) : (h0 <= threshold && h1 > threshold);
    if (!crossed) continue;
    const double s = (threshold - h0) / (h1 - h0);
    out.push_back(time[i - 1] + s * (time[i] - time[i - 1]));
  }
  return out;
}

}  // namespace

std::vector<double> footStrikes(const std::vector<double>& time, const std::vector<double>& height) { return crossings(time, height, true); }

std::vector<double> footLiftOffs(const std::vector<double>& time, const std::vector<double>& height) { return crossings(time, height, false); }

}  // namespace hashire::motion
