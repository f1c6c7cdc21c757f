#pragma once
// The running model: the paper's eq. (1)–(2), θi = Ai(v)·sin(ω(v)·t − φi(v)) + Ci(v), every parameter
// linear in the speed v (km/h), plus a richer selectable form with K harmonics per angle. One stride
// frequency ω(v) is shared by all eight angles (the one constraint we add to the paper: separate ωi
// would drift the limbs out of step over a long run). The stride phase is measured from the right
// foot strike; the left side is the right side half a stride later.
//
// Raw vs built (ozz style): RunningModel is an immutable value built from its parameter table and
// validated once; sampling it is cheap and never fails (speeds are clamped by the caller, see
// validSpeeds()).

#include <array>
#include <string>
#include <vector>

#include "motion/angles.h"

namespace hashire::motion {

// X(v) = slope·v + intercept.
struct Linear {
  double slope = 0.0, intercept = 0.0;
  double operator()(double v) const { return slope * v + intercept; }
};

enum class RunningForm { kSine, kFourier };

constexpr int kMaxHarmonics = 16;  // a Fourier form with more would fit the noise of one stride

struct RunningModelParameters {
  RunningForm form = RunningForm::kSine;
  int harmonics = 1;  // K, 1 to kMaxHarmonics; 1 for the sine form
  Linear omega;       // rad/s
  // Sine form: per angle amplitude (deg), phase (rad), offset (deg).
  std::array<Linear, kAngleCount> amplitude{}, phase{}, offset{};
  // Fourier form: per angle offset c (deg) and harmonic coefficients a_k, b_k (deg), k = 1…K.
  std::array<std::vector<Linear>, kAngleCount> sinTerms{}, cosTerms{};
  // Root height above the ground in leg lengths (hip to ankle):
  // offset + amplitude·sin(2·phase − rootPhase): it bounces twice per stride.
  Linear rootOffset, rootAmplitude, rootPhase;
  // The root's forward surge about steady travel, in leg lengths: surgeSin·sin(2·phase) +
  // surgeCos·cos(2·phase) (each stance brakes, then pushes).
  Linear surgeSin, surgeCos;
  // One foot's ground contact as a fraction of the stride: the right foot touches down at phase 0
  // and lifts at 2π·stanceFraction.
  Linear stanceFraction;
  // Every angle's extremes over the captures fitted: extrapolated speeds saturate into them.
  std::array<AngleRange, kAngleCount> capturedRange{};
  double minSpeedKmh = 0.0, maxSpeedKmh = 0.0;  // where the model is valid (see docs/motion.md)
};

// Soft saturation of `x` into [range.min, range.max]: unchanged more than kSaturationMarginDeg inside
// the range, then bending smoothly (C¹) towards the bound, which it never reaches.
constexpr double kSaturationMarginDeg = 3.0;
double saturate(double x, const AngleRange& range);

class RunningModel {
 public:
  explicit RunningModel(RunningModelParameters p);  // throws std::invalid_argument if inconsistent

  const RunningModelParameters& parameters() const { return p_; }
  double omega(double speedKmh) const { return p_.omega(speedKmh); }
  double strideSeconds(double speedKmh) const;

  // Right-side angles (degrees) at stride phase `phase` (radians; 0 = right foot strike), saturated
  // into the captured ranges.
  Angles angles(double speedKmh, double phase) const;
  double rootHeight(double speedKmh, double phase) const;                           // leg lengths: the fitted sine
  double rootMeanHeight(double speedKmh) const { return p_.rootOffset(speedKmh); }  // leg lengths
  double rootSurge(double speedKmh, double phase) const;                            // leg lengths, zero mean over a stride
  double stanceFraction(double speedKmh) const;                                     // clamped to [0.15, 0.6]

  // Speed range within which every amplitude is positive and ω > 0, intersected with the range
  // stored when fitting.
  double minSpeed() const { return p_.minSpeedKmh; }
  double maxSpeed() const { return p_.maxSpeedKmh; }

 private:
  RunningModelParameters p_;
};

}  // namespace hashire::motion
