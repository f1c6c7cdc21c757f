#pragma once
// Fitting the running model to captures: per clip, the stride frequency and one sine (or K harmonics)
// per angle on whole strides, phase-referenced to a right foot strike; across clips, every parameter
// linear in the measured speed (least squares), as the paper's eq. (2).

#include <string>
#include <vector>

#include "motion/capture/sagittal.h"
#include "motion/fit/harmonic_fit.h"
#include "motion/models/running_model.h"

namespace hashire::motion {

// Stride frequencies searched (Hz): runners take 1.2–1.7 strides per second; the band leaves room
// on both sides and excludes the step frequency (twice the stride frequency).
constexpr double kMinStrideHz = 0.8, kMaxStrideHz = 2.2;

struct RunClipFit {
  std::string source;
  double speedKmh = 0.0;
  double strikeTime = 0.0;           // the right foot strike taken as phase 0 (s, clip time)
  double windowStart = 0.0, windowEnd = 0.0;  // whole strides fitted (s, clip time)
  int strides = 0;
  std::vector<double> time;          // window samples, seconds from the strike
  std::vector<std::vector<double>> angles;  // [angle][sample], degrees
  std::vector<double> rootHeight;    // [sample], in leg lengths (hip to ankle) so that it fits any body
  SharedFrequencyFit sine;           // K = 1
  SharedFrequencyFit rootFit;        // one sine at 2ω
};

// Throws UserError naming the clip when it has no right foot strike or less than one whole stride.
RunClipFit fitRunClip(const SagittalClip& clip);

// Eq. (2) across clips for the sine form, or K-harmonic Fourier form. Needs at least two clips at
// different speeds.
RunningModelParameters regressRunning(const std::vector<RunClipFit>& clips, RunningForm form, int harmonics);

// Per-angle RMSE (degrees) of a model at a clip's speed against the clip's measured window.
Angles rmse(const RunningModel& model, const RunClipFit& clip);

}  // namespace hashire::motion
