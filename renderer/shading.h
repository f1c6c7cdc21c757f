#pragma once
// What a surface point reflects and what lights it: per-object diffuse albedo, the ground checker,
// the sun (a cone of directions sampled uniformly) and the sky gradient, prepared once per frame
// from the description so that the per-sample code does no lookups by name.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/scene_description.h"
#include "renderer/traceable_scene.h"

namespace hashire::render {

constexpr float kPi = std::numbers::pi_v<float>;

// An orthonormal basis around a unit vector n (Duff et al., "Building an Orthonormal Basis,
// Revisited", JCGT 2017): no branch on the direction other than its sign.
struct Frame {
  glm::vec3 t, b, n;
  explicit Frame(glm::vec3 normal) : n(normal) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
  }
  glm::vec3 toWorld(glm::vec3 v) const { return t * v.x + b * v.y + n * v.z; }
};

// std::nearbyint and std::floor without a libm call (the x86-64 baseline has no SSE4.1 round): adding
// and taking away 1.5·2^23 rounds to the nearest integer, ties to even, as nearbyint does in the
// default rounding mode. Exact for every float: those beyond 2^22 are whole or halves, and go to libm.
// (A zero comes out +0 where nearbyint keeps −0: every caller here casts it or subtracts it.)
inline float roundToNearest(float x) {
  if (!(std::abs(x) < 0x1p22f)) return std::nearbyint(x);
  constexpr float kMagic = 0x1.8p23f;  // IEEE arithmetic: the compiler may not fold (x + m) − m to x
  return (x + kMagic) - kMagic;
}
inline float floorExact(float x) {
  const float r = roundToNearest(x);
  return r > x ? r - 1.0f : r;
}

// sin(2πu) and cos(2πu) for any finite u, without a libm call (every angle the sampler makes is a
// fraction of a turn). Reduced to an eighth of a turn, then Taylor to degree 9/8: error below 4e-7.
inline glm::vec2 sinCosTurn(float u) {
  const float x = u - roundToNearest(u);                // [-1/2, 1/2] turn
  const float quadrant = roundToNearest(4.0f * x);      // -2..2
  const float a = 2.0f * kPi * (x - 0.25f * quadrant);  // [-π/4, π/4]
  const float a2 = a * a;
  const float sn = a * (1.0f + a2 * (-1.0f / 6 + a2 * (1.0f / 120 + a2 * (-1.0f / 5040 + a2 * (1.0f / 362880)))));
  const float cs = 1.0f + a2 * (-0.5f + a2 * (1.0f / 24 + a2 * (-1.0f / 720 + a2 * (1.0f / 40320))));
  // The quadrant picks, without a branch (it is as random as u, so a branch would mispredict three
  // times in four): quadrants 1 and 3 swap sine and cosine; the sine is negative in 2 and 3, the
  // cosine in 1 and 2. Sign flips by xor, so the values are exactly those of {±sn, ±cs}.
  const auto q = static_cast<std::uint32_t>(static_cast<int>(quadrant)) & 3u;
  const float s = (q & 1u) ? cs : sn, c = (q & 1u) ? sn : cs;
  const std::uint32_t sinSign = (q >> 1) << 31, cosSign = ((q ^ (q >> 1)) & 1u) << 31;
  return {std::bit_cast<float>(std::bit_cast<std::uint32_t>(s) ^ sinSign), std::bit_cast<float>(std::bit_cast<std::uint32_t>(c) ^ cosSign)};
}

// Cosine-weighted direction about n; with this pdf the diffuse throughput is exactly the albedo.
inline glm::vec3 sampleCosineHemisphere(const Frame& frame, glm::vec2 u) {
  const float r = std::sqrt(u.x);
  const glm::vec2 sc = sinCosTurn(u.y);
  const float z = std::sqrt(std::max(0.0f, 1.0f - u.x));
  return frame.toWorld(glm::vec3(r * sc.y, r * sc.x, z));
}

class Sunlight {
 public:
  explicit Sunlight(const Sun& sun)
      : frame_(glm::normalize(glm::vec3(sun.direction))),
        cosMax_(std::cos(glm::radians(static_cast<float>(sun.angular_diameter_deg)) * 0.5f)),
        irradiance_(sun.irradiance) {}

  // A direction towards a uniformly chosen point of the sun's disc. With this pdf (1/solid angle),
  // the estimate of direct light is albedo/π · irradiance · cosθ: no division by the solid angle.
  glm::vec3 sampleDirection(glm::vec2 u) const {
    const float cosTheta = 1.0f - u.x * (1.0f - cosMax_);
    const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
    const glm::vec2 sc = sinCosTurn(u.y);
    return frame_.toWorld(glm::vec3(sinTheta * sc.y, sinTheta * sc.x, cosTheta));
  }
  glm::vec3 irradiance() const { return irradiance_; }
  bool enabled() const { return irradiance_.x > 0.0f || irradiance_.y > 0.0f || irradiance_.z > 0.0f; }
  const Frame& frame() const { return frame_; }  // about the sun's centre
  float cosMax() const { return cosMax_; }       // of the disc's angular radius

 private:
  Frame frame_;
  float cosMax_;
  glm::vec3 irradiance_;
};

class Skylight {
 public:
  explicit Skylight(const Sky& sky) : zenith_(sky.zenith), horizon_(sky.horizon) {}
  // Linear in the direction's height above the horizon; below it (only seen without ground), horizon.
  glm::vec3 radiance(glm::vec3 direction) const {
    const float h = std::clamp(direction.y, 0.0f, 1.0f);
    return horizon_ + (zenith_ - horizon_) * h;
  }
  glm::vec3 zenith() const { return zenith_; }
  glm::vec3 horizon() const { return horizon_; }

 private:
  glm::vec3 zenith_, horizon_;
};

class SurfaceAlbedo {
 public:
  explicit SurfaceAlbedo(const SceneDescription& scene)
      : ground_(scene.ground.albedo), checker_(scene.ground.checker_albedo), invChecker_(static_cast<float>(1.0 / scene.ground.checker_size_m)) {
    for (const auto& c : scene.capsules) objects_.emplace_back(scene.materials.at(c.material).albedo);
    for (const auto& s : scene.spheres) objects_.emplace_back(scene.materials.at(s.material).albedo);
  }

  glm::vec3 at(int object, glm::vec3 p) const {
    if (object != kGroundId) return objects_[static_cast<std::size_t>(object - 1)];
    const auto cx = static_cast<long>(floorExact(p.x * invChecker_));
    const auto cz = static_cast<long>(floorExact(p.z * invChecker_));
    return ((cx + cz) & 1) ? checker_ : ground_;
  }
  glm::vec3 ground() const { return ground_; }  // the ground's albedo, and the checker's other cells'
  glm::vec3 checker() const { return checker_; }
  float cellsPerMetre() const { return invChecker_; }

 private:
  glm::vec3 ground_, checker_;
  float invChecker_;
  std::vector<glm::vec3> objects_;
};

}  // namespace hashire::render
