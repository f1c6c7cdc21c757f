#include "renderer/filtered_checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/render_frame.h"

namespace hashire::render {

namespace {

constexpr double kSigma = kFilterSigma, kRadius = kFilterRadius;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// More lines than this across one footprint (a checker far smaller than a pixel) is left to the
// samples: the caller falls back.
constexpr std::size_t kMaxLines = 16;

// Nodes and weights on [−1, 1], by Newton's method on the Legendre polynomial: 24 nodes integrate a
// polynomial of degree 47 exactly, and the pieces here are analytic, so the error is at rounding.
constexpr int kNodes = 24;
struct GaussLegendre {
  std::array<double, kNodes> x{}, w{};
};
const GaussLegendre& gaussLegendre() {
  static const GaussLegendre rule = [] {
    GaussLegendre g;
    for (int i = 0; i < kNodes; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (kNodes + 0.5)), dp = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = x;  // P_0, P_1, then up to P_n by the three-term recurrence
        for (int n = 2; n <= kNodes; ++n) {
          const double p2 = ((2.0 * n - 1.0) * x * p1 - (n - 1.0) * p0) / n;
          p0 = p1, p1 = p2;
        }
        dp = kNodes * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / dp;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      g.x[i] = x;
      g.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    return g;
  }();
  return rule;
}

// A checker line in film space, relative to the pixel centre: the points q with normal·q = distance.
struct Line {
  glm::dvec2 normal;
  double distance;
};

double radialTail(double r) { return std::exp(-r * r / (2.0 * kSigma * kSigma)); }  // the mass beyond r, unnormalised

// The parity-signed filter mass along direction θ: the ray from the centre is cut at each line it
// crosses inside the disc, and each piece carries its cell's sign.
double signedMassAlong(double theta, const std::vector<Line>& lines, const FilmToGround& map, double size) {
  const glm::dvec2 u(std::cos(theta), std::sin(theta));
  std::array<double, kMaxLines + 2> radii{};
  std::size_t n = 0;
  radii[n++] = 0.0;
  for (const Line& line : lines)
    if (const double c = glm::dot(line.normal, u); c != 0.0)
      if (const double r = line.distance / c; r > 0.0 && r < kRadius) radii[n++] = r;
  std::sort(radii.begin() + 1, radii.begin() + static_cast<std::ptrdiff_t>(n));
  radii[n++] = kRadius;
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double mid = 0.5 * (radii[i] + radii[i + 1]);
    sum += checkerParity(map.at(u * mid), size) * (radialTail(radii[i]) - radialTail(radii[i + 1]));
  }
  return sum;
}

double wrapAngle(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

}  // namespace

double checkerParity(glm::dvec2 xz, double size) {
  const double cells = std::floor(xz.x / size) + std::floor(xz.y / size);
  return std::fmod(std::abs(cells), 2.0) == 0.0 ? 1.0 : -1.0;
}

double filteredCheckerParity(const FilmToGround& map, double size) {
  // The lines x = k·size, then z = k·size, that come within the filter's radius of the centre.
  std::vector<Line> lines;
  for (int axis = 0; axis < 2; ++axis) {
    const glm::dvec2 gradient(map.perFilmX[axis], map.perFilmY[axis]);
    const double length = glm::length(gradient);
    if (length == 0.0) continue;
    const double centre = map.centre[axis], reach = kRadius * length;
    for (double k = std::ceil((centre - reach) / size); k * size <= centre + reach; k += 1.0) {
      if (lines.size() == kMaxLines) return std::nan("");
      lines.push_back({gradient / length, (k * size - centre) / length});
    }
  }
  if (lines.empty()) return checkerParity(map.centre, size);

  // The integrand over θ is smooth except where a line enters the disc and where two lines cross.
  std::vector<double> breaks = {0.0, kTwoPi};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double towards = std::atan2(lines[i].normal.y, lines[i].normal.x);
    if (const double c = lines[i].distance / kRadius; std::abs(c) < 1.0) {
      breaks.push_back(wrapAngle(towards + std::acos(c)));
      breaks.push_back(wrapAngle(towards - std::acos(c)));
    }
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const glm::dvec2 a = lines[i].normal, b = lines[j].normal;
      const double det = a.x * b.y - a.y * b.x;
      if (std::abs(det) < 1e-12) continue;  // parallel
      const glm::dvec2 q((lines[i].distance * b.y - lines[j].distance * a.y) / det, (a.x * lines[j].distance - b.x * lines[i].distance) / det);
      if (glm::length(q) < kRadius) breaks.push_back(wrapAngle(std::atan2(q.y, q.x)));
    }
  }
  std::sort(breaks.begin(), breaks.end());

  const GaussLegendre& rule = gaussLegendre();
  double integral = 0.0;
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double half = 0.5 * (breaks[p + 1] - breaks[p]), mid = 0.5 * (breaks[p + 1] + breaks[p]);
    if (half <= 0.0) continue;
    for (int i = 0; i < kNodes; ++i) integral += rule.w[i] * half * signedMassAlong(mid + half * rule.x[i], lines, map, size);
  }
  return integral / (kTwoPi * (1.0 - radialTail(kRadius)));
}

}  // namespace hashire::render
