#pragma once
// How `hashire analyze` prints a MotionReport: a table for people, one JSON object for programs, and
// a page of plots (waist height, foot clearances, waist speed and vertical acceleration, trunk lean
// over time).

#include <string>

#include "motion/analysis/motion_analysis.h"

namespace hashire::sequence {

std::string analysisText(const motion::MotionReport& report);
std::string analysisJson(const motion::MotionReport& report);
// Writes DIR/analysis.png; throws UserError naming the file when it cannot be written.
void writeAnalysisPlots(const std::string& dir, const motion::MotionReport& report);

}  // namespace hashire::sequence
