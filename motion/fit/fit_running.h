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
// The running models cover at least a jog to a fast run (docs/motion.md, "Valid ranges").
constexpr double kSlowestRunKmh = 7.0, kFastestRunKmh = 20.0;

struct RunClipFit {
  std::string source;
  double speedKmh = 0.0;
  double strikeTime = 0.0;                    // the right foot strike taken as phase 0 (s, clip time)
  double windowStart = 0.0, windowEnd = 0.0;  // whole strides fitted (s, clip time)
  int strides = 0;
  std::vector<double> time;                 // window samples, seconds from the strike
  std::vector<std::vector<double>> angles;  // [angle][sample], degrees
  std::vector<double> rootHeight;           // [sample], in leg lengths (hip to ankle) so that it fits any body
  std::vector<double> rootSurge;            // [sample], leg lengths ahead of steady travel over the window
  SharedFrequencyFit sine;                  // K = 1
  SharedFrequencyFit rootFit;               // one sine at 2ω
  SharedFrequencyFit surgeFit;              // one sine at 2ω
  // One foot's ground contact as a fraction of the stride, as `hashire analyze` measures it (set by
  // fitModels, which has the capture's joints).
  double stanceFraction = 0.0;
  std::string subject;
  double footFlatDeg = 0.0;  // the capture's flat foot angle, taken off its foot angles (sagittal.h)
};

// Throws UserError naming the clip when it has no right foot strike or less than one whole stride.
// `touchDowns`: the right foot's touch-down times (clip time), phase 0 of the fit; when empty, the
// times the right ankle falls through kStrikeThreshold of its range (gait_events.h).
RunClipFit fitRunClip(const SagittalClip& clip, const std::vector<double>& touchDowns = {});

// Eq. (2) across clips for the sine form, or K-harmonic Fourier form. Needs at least two clips at
// different speeds. `slopeShrink` in [0, 1] scales the speed slopes of the angles' laws about the
// clips' mean (1: plain least squares, the paper's): between-subject differences swamp the speed
// trends, and fitModels chooses it by held-out error.
RunningModelParameters regressRunning(const std::vector<RunClipFit>& clips, RunningForm form, int harmonics, double slopeShrink = 1.0);

// Per-angle RMSE (degrees) of a model at a clip's speed against the clip's measured window.
Angles rmse(const RunningModel& model, const RunClipFit& clip);

// How far one real runner is from another as a model of them: `model`'s own periodic curves
// (K harmonics at its stride frequency, phase 0 at its strike) against `other`'s window, sampled at
// other's phases. Per-angle RMSE (degrees).
Angles realVsRealRmse(const RunClipFit& model, const RunClipFit& other, int harmonics);

}  // namespace hashire::motion
