#include "motion/fit/harmonic_fit.h"

#include <cmath>

#include <Eigen/Dense>

namespace hashire::motion {

double FourierSeries::operator()(double omega, double t) const {
  double v = c;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double x = static_cast<double>(k + 1) * omega * t;
    v += a[k] * std::sin(x) + b[k] * std::cos(x);
  }
  return v;
}

// a·sin x + b·cos x = A·sin(x − φ) with A cos φ = a, −A sin φ = b.
double FourierSeries::amplitude() const { return std::hypot(a.at(0), b.at(0)); }
double FourierSeries::phase() const { return std::atan2(-b.at(0), a.at(0)); }

SharedFrequencyFit fitAtFrequency(const std::vector<double>& t, const std::vector<std::vector<double>>& signals, double omega, int harmonics) {
  const auto n = static_cast<Eigen::Index>(t.size());
  const Eigen::Index columns = 1 + 2 * harmonics;
  Eigen::MatrixXd design(n, columns);
  for (Eigen::Index i = 0; i < n; ++i) {
    design(i, 0) = 1.0;
    for (int k = 1; k <= harmonics; ++k) {
      const double x = k * omega * t[static_cast<std::size_t>(i)];
      design(i, 2 * k - 1) = std::sin(x);
      design(i, 2 * k) = std::cos(x);
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  SharedFrequencyFit fit;
  fit.omega = omega;
  for (const auto& s : signals) {
    const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(s.data(), n);
    const Eigen::VectorXd x = qr.solve(y);
    fit.rss += (design * x - y).squaredNorm();
    FourierSeries series;
    series.c = x(0);
    for (int k = 1; k <= harmonics; ++k) {
      series.a.push_back(x(2 * k - 1));
      series.b.push_back(x(2 * k));
    }
    fit.series.push_back(std::move(series));
  }
  return fit;
}

SharedFrequencyFit fitSharedFrequency(const std::vector<double>& t, const std::vector<std::vector<double>>& signals, double omegaMin, double omegaMax,
                                      int harmonics) {
  auto rss = [&](double w) { return fitAtFrequency(t, signals, w, 1).rss; };
  constexpr int kSteps = 400;
  const double step = (omegaMax - omegaMin) / kSteps;
  double best = omegaMin, bestRss = rss(omegaMin);
  for (int i = 1; i <= kSteps; ++i) {
    const double w = omegaMin + step * i;
    if (const double r = rss(w); r < bestRss) best = w, bestRss = r;
  }
  // Golden-section search in the bracketing grid cells, with overtones.
  auto refined = [&](double w) { return fitAtFrequency(t, signals, w, kRefineHarmonics).rss; };
  double lo = std::max(omegaMin, best - step), hi = std::min(omegaMax, best + step);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = refined(x1), f2 = refined(x2);
  for (int i = 0; i < 60; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = refined(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = refined(x2);
    }
  }
  return fitAtFrequency(t, signals, 0.5 * (lo + hi), harmonics);
}

}  // namespace hashire::motion
