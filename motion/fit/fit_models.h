#pragma once
// Everything `hashire fit` computes from a folder of captures: the paper's running model (sine), the
// richer Fourier running model with the number of harmonics chosen by leave-one-out error, the
// jumping model, and per clip the measured and modelled curves and RMSE for the report.

#include <string>
#include <vector>

#include "motion/fit/clip_manifest.h"
#include "motion/fit/fit_jumping.h"
#include "motion/fit/fit_running.h"
#include "motion/models/model_files.h"

namespace hashire::motion {

// Harmonic counts tried for the Fourier running model; the one with the lowest mean
// leave-one-out RMSE is kept.
constexpr int kFourierCandidates[] = {2, 3, 4};

struct FitResults {
  RunningModelParameters sine, fourier;
  ModelProvenance sineProvenance, fourierProvenance;
  std::vector<std::pair<int, double>> fourierLeaveOneOut;  // (K, mean LOO RMSE over clips and angles)
  double sineLeaveOneOut = 0.0;
  JumpingModelParameters jumping;
  ModelProvenance jumpingProvenance;
  std::vector<RunClipFit> runs;
  std::vector<JumpClipFit> jumps;
};

FitResults fitModels(const ClipManifest& manifest);

}  // namespace hashire::motion
