#include "renderer/camera_silhouette.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/render_frame.h"

namespace hashire::render {

namespace {

// Distance from p to the segment ab, in the image plane (metres).
double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

double cross(glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; }

bool insideTriangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

// Whether p is within r of the convex hull of four points: inside one of the four triangles they
// make (which together cover the hull), or within r of one of the six segments between them.
bool nearHull(glm::dvec2 p, const glm::dvec2 (&q)[4], double r) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (distanceToSegment(p, q[i], q[j]) <= r) return true;
  return insideTriangle(p, q[0], q[1], q[2]) || insideTriangle(p, q[0], q[1], q[3]) || insideTriangle(p, q[0], q[2], q[3]) ||
         insideTriangle(p, q[1], q[2], q[3]);
}

}  // namespace

CameraSilhouette::CameraSilhouette(const std::vector<std::vector<BodyPart>>& parts, const OrthographicCamera& camera, int width, int height)
    : width_(width), height_(height), covered_(static_cast<std::size_t>(width) * height, 0) {
  const glm::dvec3 origin(camera.planeOrigin()), right(camera.right()), up(camera.up());
  const double viewW = camera.viewWidth(), viewH = camera.viewHeight();
  // A sample lands within kFilterRadius of its pixel's centre, and a pixel more is a margin. Beside
  // that, the ray's origin is float arithmetic on coordinates of the plane's size: a few float steps
  // of them, which far from the origin is more than a pixel (3.9 mm at 40 km) and must be covered.
  const glm::dvec3 far = glm::abs(origin);
  const double floatStep = (std::max({far.x, far.y, far.z}) + viewW + viewH) * 0x1p-23;
  const double reach = (kFilterRadius + 1.0) * std::max(viewW / width, viewH / height) + 8.0 * floatStep;
  // The image plane's coordinates, in metres from its centre: x right, y up.
  auto project = [&](glm::vec3 p) {
    const glm::dvec3 d = glm::dvec3(p) - origin;
    return glm::dvec2(glm::dot(d, right), glm::dot(d, up));
  };
  // One part between two instants (the same instant twice without motion blur).
  auto rasterise = [&](const BodyPart& from, const BodyPart& to) {
    const glm::dvec2 q[4] = {project(from.a), project(from.b), project(to.a), project(to.b)};
    const double r = std::max(from.radius, to.radius) + reach;
    glm::dvec2 lo = q[0], hi = q[0];
    for (const glm::dvec2& p : q) lo = glm::min(lo, p), hi = glm::max(hi, p);
    lo -= r, hi += r;
    // Column x has its centre at ((x + 0.5) / width − 0.5) · viewWidth, row y at
    // (0.5 − (y + 0.5) / height) · viewHeight (OrthographicCamera::generate).
    // Clamped as doubles first: a part far out of the frame (a race's runner kilometres away) would
    // not fit an int.
    auto column = [&](double x) { return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(width))); };
    auto row = [&](double y) { return static_cast<int>(std::clamp(y, -1.0, static_cast<double>(height))); };
    const int x0 = std::max(0, column(std::floor((lo.x / viewW + 0.5) * width - 0.5)));
    const int x1 = std::min(width - 1, column(std::ceil((hi.x / viewW + 0.5) * width - 0.5)));
    const int y0 = std::max(0, row(std::floor((0.5 - hi.y / viewH) * height - 0.5)));
    const int y1 = std::min(height - 1, row(std::ceil((0.5 - lo.y / viewH) * height - 0.5)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        std::uint8_t& covered = covered_[static_cast<std::size_t>(y) * width + x];
        if (!covered && nearHull(glm::dvec2(((x + 0.5) / width - 0.5) * viewW, (0.5 - (y + 0.5) / height) * viewH), q, r)) covered = 1;
      }
  };
  for (std::size_t step = 0; step < parts.size(); ++step) {
    const std::vector<BodyPart>& now = parts[step];
    const std::vector<BodyPart>& next = step + 1 < parts.size() ? parts[step + 1] : now;
    if (step + 1 < parts.size() || parts.size() == 1)
      for (std::size_t i = 0; i < now.size(); ++i) rasterise(now[i], next[i]);
  }
}

double CameraSilhouette::coverage() const {
  if (covered_.empty()) return 0.0;
  return static_cast<double>(std::count(covered_.begin(), covered_.end(), std::uint8_t{1})) / static_cast<double>(covered_.size());
}

}  // namespace hashire::render
