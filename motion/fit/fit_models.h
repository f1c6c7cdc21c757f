#pragma once
// Everything `hashire fit` computes from a folder of captures: the paper's running model (sine), the
// richer Fourier running model with the number of harmonics chosen by held-out error, the jumping
// model, and per clip the measured and modelled curves and RMSE for the report. Held-out errors
// leave out one *subject* at a time (all of that runner's clips), so that they say how well a model
// would do for a runner it has never seen.

#include <string>
#include <vector>

#include "motion/fit/clip_manifest.h"
#include "motion/fit/fit_jumping.h"
#include "motion/fit/fit_running.h"
#include "motion/models/model_files.h"

namespace hashire::motion {

// Harmonic counts tried for the Fourier running model; the one with the lowest mean held-out RMSE
// is kept.
constexpr int kFourierCandidates[] = {2, 3, 4};
// Speed-slope shrinkage of the Fourier form's angle laws tried (1 = plain least squares).
constexpr double kSlopeShrinkCandidates[] = {1.0, 0.75, 0.5, 0.25, 0.0};
// The jumping model's: its angles stay linear in d (eq. 3), so 0 (one jump for every distance,
// which cannot crouch deeper for a longer jump) is not among them.
constexpr double kJumpSlopeShrinkCandidates[] = {1.0, 0.75, 0.5, 0.25};
// Real clips compared as models of each other when their speeds are this close.
constexpr double kRealVsRealMaxSpeedGapKmh = 3.5;

// One real clip made periodic (its own K = kFourierCandidates' best harmonics) as a model of another.
struct RealVsReal {
  std::string model, other;
  bool sameSubject = false;
  double meanRmseDeg = 0.0;
};

// A start from standing (kind "start"): when the runner set off and what the capture shows of it.
struct StartReport {
  std::string file;
  double steadyFrom = 0.0;  // s (clip time): from here on the clip fits the running model
  double steadySpeedKmh = 0.0;
  double accelerationMs2 = 0.0;  // mean horizontal acceleration from setting off to steady speed
  double setOff = 0.0;           // s: when the waist first moved faster than 0.3 m/s
  double maxTrunkLeanDeg = 0.0;  // forward, during the acceleration
};

struct FitResults {
  RunningModelParameters sine, fourier;
  ModelProvenance sineProvenance, fourierProvenance;
  struct Candidate {
    int harmonics = 0;
    double slopeShrink = 1.0, heldOutRmseDeg = 0.0;
  };
  std::vector<Candidate> fourierHeldOut;  // every (K, shrinkage) tried, with its mean held-out RMSE over subjects
  double fourierSlopeShrink = 1.0;
  std::string defaultForm;  // "sine" or "fourier": the lower held-out error
  JumpingModelParameters jumping;
  ModelProvenance jumpingProvenance;
  std::vector<Candidate> jumpingHeldOut;  // every shrinkage tried (harmonics 0)
  double jumpingSlopeShrink = 1.0;
  std::vector<RunClipFit> runs;
  std::vector<std::string> runFiles;
  std::vector<JumpClipFit> jumps;
  std::vector<RealVsReal> realVsReal;
  std::vector<StartReport> starts;
};

FitResults fitModels(const ClipManifest& manifest);

}  // namespace hashire::motion
