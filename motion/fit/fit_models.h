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

// A running model is only valid where its feet behave: the stance foot, planted by the foot lock,
// slides less than this per stance (body height 1.70 m), and no foot scuffs the ground in its swing
// (which shows as extra stances). The fit shrinks the speed range to the longest contiguous span
// where that holds.
constexpr double kMaxStanceSlidingMetres = 0.02;

// Narrows p's valid speed range as above (in 0.25 km/h steps); UserError if no speed qualifies.
void limitToPlantedFeet(RunningModelParameters& p);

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
