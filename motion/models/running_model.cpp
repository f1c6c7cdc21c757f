#include "motion/models/running_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/check.h"

namespace hashire::motion {

// The loader (model_files.cpp) refuses a file that breaks these, naming the field.
RunningModel::RunningModel(RunningModelParameters p) : p_(std::move(p)) {
  HASHIRE_CHECK(p_.harmonics >= 1 && p_.harmonics <= kMaxHarmonics, "running model: harmonics must be 1 to {}", kMaxHarmonics);
  if (p_.form == RunningForm::kFourier)
    for (int i = 0; i < kAngleCount; ++i)
      HASHIRE_CHECK(p_.sinTerms[i].size() == static_cast<std::size_t>(p_.harmonics) && p_.cosTerms[i].size() == p_.sinTerms[i].size(),
                    "running model: every angle needs K sine and K cosine terms");
  HASHIRE_CHECK(p_.minSpeedKmh < p_.maxSpeedKmh, "running model: empty valid speed range");
}

double saturate(double x, const AngleRange& r) {
  if (!(r.min < r.max)) return x;  // no range recorded
  const double m = std::min(kSaturationMarginDeg, 0.25 * (r.max - r.min));
  if (x > r.max - m) return r.max - m + m * std::tanh((x - (r.max - m)) / m);
  if (x < r.min + m) return r.min + m - m * std::tanh(((r.min + m) - x) / m);
  return x;
}

double RunningModel::strideSeconds(double v) const { return 2.0 * std::numbers::pi / omega(v); }

double RunningModel::rootSurge(double v, double phase) const {
  return p_.surgeSin(v) * std::sin(2.0 * phase) + p_.surgeCos(v) * std::cos(2.0 * phase);
}

double RunningModel::stanceFraction(double v) const { return std::clamp(p_.stanceFraction(v), 0.15, 0.6); }

Angles RunningModel::angles(double v, double phase) const {
  Angles out{};
  // The harmonics' sines and cosines are the same for every angle: computed once (the same calls
  // on the same values, so the same bits), not eight times; they were a third of building a timeline.
  std::array<double, kMaxHarmonics> sines{}, cosines{};
  if (p_.form == RunningForm::kFourier)
    for (int k = 0; k < p_.harmonics; ++k) {
      const double kp = (k + 1) * phase;
      sines[static_cast<std::size_t>(k)] = std::sin(kp), cosines[static_cast<std::size_t>(k)] = std::cos(kp);
    }
  for (int i = 0; i < kAngleCount; ++i) {
    if (p_.form == RunningForm::kSine) {
      // A fitted amplitude extrapolated below zero means "no oscillation", not a phase flip.
      out[i] = std::max(0.0, p_.amplitude[i](v)) * std::sin(phase - p_.phase[i](v)) + p_.offset[i](v);
    } else {
      double x = p_.offset[i](v);
      for (int k = 0; k < p_.harmonics; ++k)
        x += p_.sinTerms[i][k](v) * sines[static_cast<std::size_t>(k)] + p_.cosTerms[i][k](v) * cosines[static_cast<std::size_t>(k)];
      out[i] = x;
    }
    out[i] = saturate(out[i], p_.capturedRange[i]);
  }
  return out;
}

double RunningModel::rootHeight(double v, double phase) const {
  return p_.rootOffset(v) + p_.rootAmplitude(v) * std::sin(2.0 * phase - p_.rootPhase(v));
}

}  // namespace hashire::motion
