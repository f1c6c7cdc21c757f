#pragma once
// What `hashire sweep` writes beside the variants' sequences: metrics.csv and metrics.json (one row
// per variant: the value, whether it rendered and why not, the gait metrics, the render time) and
// plot.png (cadence and stride length against speed; flight time and waist rise against distance).

#include <optional>
#include <string>
#include <vector>

#include "motion/analysis/gait_metrics.h"

namespace hashire::sequence {

enum class SweepKind { kSpeed, kDistance };

struct SweepVariant {
  double value = 0.0;  // km/h or metres
  std::string label, folder, pattern;
  bool ok = false;
  std::string failure;  // why it did not render, when !ok
  std::vector<std::string> warnings;
  std::optional<motion::RunningMetrics> running;
  std::optional<motion::JumpMetrics> jump;
  int framesRendered = 0, framesSkipped = 0;
  double renderSeconds = 0.0;
};

// Throws UserError naming the file when one cannot be written.
void writeSweepReports(const std::string& dir, SweepKind kind, const std::vector<SweepVariant>& variants);

}  // namespace hashire::sequence
