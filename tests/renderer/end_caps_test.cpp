// Embree's round linear curve with no neighbours must be a closed capsule: rays aimed at either end,
// along the axis or off it, hit the hemispherical cap where a sphere of the same radius would be hit.

#include <cmath>

#include <gtest/gtest.h>

#include "renderer/integrator.h"
#include "renderer/sampler.h"
#include "renderer/shading.h"
#include "renderer/traceable_scene.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

class EndCaps : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = testing::floatingObjects();
    scene_.spheres.clear();
    scene_.capsules = {{"limb", {a_.x, a_.y, a_.z}, {b_.x, b_.y, b_.z}, r_, "white", ""}};
    traceable_ = std::make_unique<TraceableScene>(device_, scene_);
  }

  // Distance at which a ray meets the sphere of radius r about c (the cap's sphere), or −1.
  static float sphereHit(const Ray& ray, glm::vec3 c, float r) {
    const glm::vec3 oc = ray.origin - c;
    const float b = glm::dot(oc, ray.direction), disc = b * b - (glm::dot(oc, oc) - r * r);
    return disc < 0 ? -1.0f : -b - std::sqrt(disc);
  }

  const glm::vec3 a_{-0.4f, 1.0f, 0.1f}, b_{0.5f, 1.3f, -0.2f};
  const float r_ = 0.1f;
  SceneDescription scene_;
  EmbreeDevice device_;
  std::unique_ptr<TraceableScene> traceable_;
};

TEST_F(EndCaps, BothCapsAreClosedAlongAndOffTheAxis) {
  const glm::vec3 axis = glm::normalize(b_ - a_);
  const Frame frame(axis);
  for (int end = 0; end < 2; ++end) {
    const glm::vec3 cap = end == 0 ? a_ : b_;
    const glm::vec3 outward = end == 0 ? -axis : axis;
    // Rays travelling inwards along the axis, offset from it by up to 0.9 r in several directions.
    for (float offset : {0.0f, 0.3f, 0.6f, 0.9f})
      for (int k = 0; k < 8; ++k) {
        const float phi = static_cast<float>(k) * kPi / 4;
        const glm::vec3 lateral = (frame.t * std::cos(phi) + frame.b * std::sin(phi)) * (offset * r_);
        const Ray ray{cap + outward * 2.0f + lateral, -outward};
        SurfaceHit hit;
        ASSERT_TRUE(traceable_->intersectEmbree(ray, hit)) << "end " << end << " offset " << offset << " k " << k;
        EXPECT_NEAR(hit.t, sphereHit(ray, cap, r_), 2e-4f) << "end " << end << " offset " << offset;
        EXPECT_NEAR(glm::length(hit.position - cap), r_, 2e-4f);
        EXPECT_GT(glm::dot(hit.normal, outward), 0.0f);  // the normal points out of the cap
      }
  }
}

// An orthographic camera looking straight down a limb: every ray is parallel to the axis. The limb
// must show as a disc of radius r, and a zero-length capsule as a sphere.
TEST_F(EndCaps, CapsuleSeenEndOnOrDegenerateIsStillThere) {
  for (const glm::vec3 b : {glm::vec3(1.0f, 1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)}) {
    SceneDescription scene = testing::floatingObjects();
    scene.spheres.clear();
    scene.capsules = {{"limb", {0.0, 1.0, 0.0}, glm::dvec3(b), 0.1, "white", ""}};
    const TraceableScene traceable(device_, scene);
    for (float dy : {0.0f, 0.05f, 0.099f}) {
      SurfaceHit hit;
      EXPECT_TRUE(traceable.intersectEmbree(Ray{{5.0f, 1.0f + dy, 0.0f}, {-1, 0, 0}}, hit)) << "b.x " << b.x << " dy " << dy;
      EXPECT_EQ(hit.object, 1);
    }
    SurfaceHit hit;
    EXPECT_FALSE(traceable.intersectEmbree(Ray{{5.0f, 1.101f, 0.0f}, {-1, 0, 0}}, hit));
  }
}

TEST_F(EndCaps, RaysPastTheCapsMiss) {
  const glm::vec3 axis = glm::normalize(b_ - a_);
  const Frame frame(axis);
  // Just beyond each cap's apex, perpendicular to the axis: outside the capsule, so no hit.
  for (const glm::vec3 apex : {a_ - axis * (r_ * 1.01f), b_ + axis * (r_ * 1.01f)}) {
    SurfaceHit hit;
    EXPECT_FALSE(traceable_->intersectEmbree(Ray{apex - frame.t * 1.0f, frame.t}, hit));
  }
}

TEST_F(EndCaps, RaysLeavingTheSurfaceNeverHitItAgain) {
  // Seeded property test (pbrt style): from random points on the capsule, rays into the outer
  // hemisphere, offset as the integrator offsets them, must escape the convex capsule.
  std::uint64_t state = 12345;
  auto uniform = [&] { return static_cast<float>((state = mix64(state)) >> 40) * 0x1p-24f; };
  for (int i = 0; i < 20000; ++i) {
    // A point on the surface: found by casting a ray from outside towards a random axis point.
    const glm::vec3 target = a_ + (b_ - a_) * uniform();
    const glm::vec3 from = target + glm::normalize(glm::vec3(uniform() - 0.5f, uniform() - 0.5f, uniform() - 0.5f)) * 2.0f;
    SurfaceHit hit;
    ASSERT_TRUE(traceable_->intersectEmbree(Ray{from, glm::normalize(target - from)}, hit));
    const glm::vec3 wi = sampleCosineHemisphere(Frame(hit.normal), {uniform(), uniform()});
    SurfaceHit again;
    ASSERT_FALSE(traceable_->intersectEmbree(Ray{offsetFromSurface(hit.position, hit.normal), wi}, again)) << "seed 12345, iteration " << i;
  }
}

}  // namespace
}  // namespace hashire::render
