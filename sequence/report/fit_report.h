#pragma once
// `hashire fit`'s report: each model against the clips it was fitted to, as figures (PNG and SVG:
// measured samples as dots, the model at each clip's speed or distance as lines) and a Markdown table
// of the in-sample and held-out RMSE, the real-vs-real baseline and the starts.

#include <string>

#include "motion/fit/fit_models.h"

namespace hashire::sequence {

// Writes running_sine.png, running_fourier.png, jumping.png (each with its .svg) and rmse.md into
// `folder`, which must exist.
void writeFitReport(const std::string& folder, const motion::FitResults& results);

}  // namespace hashire::sequence
