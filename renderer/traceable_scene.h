#pragma once
// The render-time form of a SceneDescription: capsules and spheres in one Embree scene, the ground
// plane y = 0 intersected analytically, and a bounding box of the body that lets most rays skip
// Embree entirely (the body covers a small part of the frame; the ground covers all of it).
// Every Embree call of the renderer lives in this class and in EmbreeDevice.

#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "geometry/scene_description.h"
#include "renderer/camera.h"
#include "renderer/embree_device.h"

namespace hashire::render {

struct Bounds {
  glm::vec3 lo{1e30f};
  glm::vec3 hi{-1e30f};
  bool empty() const { return lo.x > hi.x; }
  void extend(glm::vec3 p, float r) {
    lo = glm::min(lo, p - r);
    hi = glm::max(hi, p + r);
  }
  // Conservative: true unless the ray certainly misses the box within [tnear, tfar].
  bool mayHit(const Ray& ray) const;
};

// Object ids as written to the `id` channel: 0 the ground, 1.. the capsules then the spheres in file
// order (SceneDescription::objectNames()), −1 nothing (sky).
constexpr int kGroundId = 0;
constexpr int kNoObject = -1;

struct SurfaceHit {
  float t = 0.0f;
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit, facing the side the ray came from
  int object = kNoObject;
};

// The two shortcuts, switchable so that the benchmark can measure what each buys and tests can prove
// they change no pixel. Culling by the body's box needs the analytic ground (a ground quad would be
// outside the box).
struct TraceOptions {
  bool analyticGround = true;  // false: the ground is an Embree quad like any other geometry
  bool cullByBounds = true;    // skip Embree for rays that miss the body's bounding box
};

// Motion blur: a scene may be given at several instants spread evenly over the shutter (Embree's
// multi-segment motion blur); rays carry a time in [0, 1]. Every instant must hold the same capsules
// and spheres (names and materials come from the first).
class TraceableScene {
 public:
  TraceableScene(const EmbreeDevice& device, const SceneDescription& scene, TraceOptions options = {});
  TraceableScene(const EmbreeDevice& device, const std::vector<SceneDescription>& instants, TraceOptions options = {});
  ~TraceableScene();
  TraceableScene(const TraceableScene&) = delete;
  TraceableScene& operator=(const TraceableScene&) = delete;

  // Replaces the geometry: buffers are updated in place and the scene re-committed when the number of
  // capsules and spheres is unchanged (every frame of an animation), otherwise geometry is rebuilt.
  void update(const SceneDescription& scene);
  void update(const std::vector<SceneDescription>& instants);
  unsigned timeSteps() const { return timeSteps_; }

  bool intersect(const Ray& ray, SurfaceHit& hit) const;
  bool occluded(const Ray& ray) const;

  // Embree alone: the body, plus the ground quad when the ground is not analytic.
  bool intersectEmbree(const Ray& ray, SurfaceHit& hit) const;
  bool occludedEmbree(const Ray& ray) const;

  const Bounds& bodyBounds() const { return bounds_; }
  bool groundEnabled() const { return ground_; }

 private:
  void build(const std::vector<SceneDescription>& instants);
  void writeBuffers(const std::vector<SceneDescription>& instants);
  void writeStep(const SceneDescription& scene, unsigned step);
  bool intersectGround(const Ray& ray, float tfar, SurfaceHit& hit) const;

  const EmbreeDevice& device_;
  RTCScene scene_ = nullptr;
  RTCGeometry capsules_ = nullptr;
  RTCGeometry spheres_ = nullptr;
  RTCGeometry capsuleEnds_ = nullptr;  // a sphere at each capsule end (see build())
  TraceOptions options_;
  unsigned timeSteps_ = 1;
  std::size_t capsuleCount_ = 0;
  std::size_t sphereCount_ = 0;
  Bounds bounds_;
  bool ground_ = true;
};

}  // namespace hashire::render
