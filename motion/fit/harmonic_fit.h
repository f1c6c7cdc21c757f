#pragma once
// Least-squares fit of several signals sampled at the same times by Fourier series that share one
// fundamental angular frequency ω: s_i(t) ≈ c_i + Σ_k a_ik·sin(kωt) + b_ik·cos(kωt), k = 1…K.
// For a fixed ω the fit is linear (Eigen's QR). ω itself is found by a grid search over a given band
// with K = 1, so that it is the fundamental (with more harmonics ω/2 would fit as well), then refined
// by golden-section search inside the best grid cell with kRefineHarmonics harmonics, so that the
// signals' overtones (a shank is far from a sine) do not pull ω off the true stride frequency.

#include <vector>

namespace hashire::motion {

struct FourierSeries {
  double c = 0.0;
  std::vector<double> a, b;  // a[k-1], b[k-1] for harmonic k

  double operator()(double omega, double t) const;
  // For K = 1: the paper's form A·sin(ωt − φ) + C. A ≥ 0, φ in (−π, π].
  double amplitude() const;
  double phase() const;
};

constexpr int kRefineHarmonics = 3;

struct SharedFrequencyFit {
  double omega = 0.0;  // rad/s
  std::vector<FourierSeries> series;
  double rss = 0.0;  // residual sum of squares over all signals
};

// The linear fit at a given ω.
SharedFrequencyFit fitAtFrequency(const std::vector<double>& t, const std::vector<std::vector<double>>& signals, double omega, int harmonics);

// ω searched in [omegaMin, omegaMax] with K = 1, then the series refitted with `harmonics`.
SharedFrequencyFit fitSharedFrequency(const std::vector<double>& t, const std::vector<std::vector<double>>& signals, double omegaMin, double omegaMax,
                                      int harmonics);

}  // namespace hashire::motion
