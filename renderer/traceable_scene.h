#pragma once
// The render-time form of a SceneDescription: capsules and spheres in one Embree scene, the ground
// plane y = 0 intersected analytically, and a bounding box of the body that lets most rays skip
// Embree entirely (the body covers a small part of the frame; the ground covers all of it).
// Every Embree call of the renderer lives in this class and in EmbreeDevice.

#include <algorithm>
#include <cmath>
#include <string>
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

// A capsule (a sphere when a = b) of a body at one instant of the shutter, as Embree was given it.
// TraceableScene::bodyParts holds them instant by instant, each instant's in the same order.
struct BodyPart {
  glm::vec3 a, b;
  float radius;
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
// Several bodies (SceneDescription::groups(), a race's runners): each group is an Embree scene of
// its own, instanced into a top-level one, so that a ray's traversal culls whole bodies by their
// boxes (logarithmic in the number of bodies) and a frame rebuilds each body's small BVH apart. One
// group is traced as it always was, with no instance level.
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

  // Every body's box together, and every part of every body at every instant.
  const Bounds& bodyBounds() const { return bounds_; }
  const std::vector<std::vector<BodyPart>>& bodyParts() const { return parts_; }
  bool groundEnabled() const { return ground_; }
  const TraceOptions& options() const { return options_; }
  std::size_t groupCount() const { return bodies_.size(); }

 private:
  // One group's geometry: its capsules (and their end spheres) and spheres, in `scene` (the top
  // level for a single group, else its own), with the object ids of each.
  struct Body {
    RTCScene scene = nullptr;
    RTCGeometry capsules = nullptr;
    RTCGeometry spheres = nullptr;
    RTCGeometry capsuleEnds = nullptr;                       // a sphere at each capsule end (see build())
    RTCGeometry instance = nullptr;                          // in the top-level scene, when there are several bodies
    std::vector<std::size_t> capsuleSources, sphereSources;  // indices into the description's
    std::vector<int> capsuleIds, sphereIds;                  // the id channel's
  };
  void build(const std::vector<SceneDescription>& instants);
  void buildBody(Body& body);
  void writeBuffers(const std::vector<SceneDescription>& instants);
  void writeStep(Body& body, const SceneDescription& scene, unsigned step);
  bool intersectGround(const Ray& ray, float tfar, SurfaceHit& hit) const;
  void release();

  const EmbreeDevice& device_;
  RTCScene scene_ = nullptr;
  std::vector<Body> bodies_;
  std::vector<std::string> groups_;  // the groups the bodies were built for
  TraceOptions options_;
  unsigned timeSteps_ = 1;
  std::size_t capsuleCount_ = 0;
  std::size_t sphereCount_ = 0;
  Bounds bounds_;
  std::vector<std::vector<BodyPart>> parts_;  // [instant][part]
  bool ground_ = true;
};

// The per-ray tests, here so that the integrator's loop inlines them (they run for every ray; the
// Embree calls behind them for one in eight).
inline bool Bounds::mayHit(const Ray& ray) const {
  // Slab test without branches on the direction (slabInverse).
  float tmin = ray.tnear, tmax = ray.tfar;
  for (int a = 0; a < 3; ++a) {
    const float inv = slabInverse(ray.direction[a]);
    const float t0 = (lo[a] - ray.origin[a]) * inv, t1 = (hi[a] - ray.origin[a]) * inv;
    tmin = std::max(tmin, std::min(t0, t1));
    tmax = std::min(tmax, std::max(t0, t1));
  }
  return !(tmax < tmin);  // NaN compares false: keep the ray
}

inline bool TraceableScene::intersectGround(const Ray& ray, float tfar, SurfaceHit& hit) const {
  if (!ground_ || ray.direction.y == 0.0f) return false;
  const float t = -ray.origin.y / ray.direction.y;
  if (!(t > ray.tnear && t < tfar)) return false;
  hit.t = t;
  hit.position = ray.origin + ray.direction * t;
  hit.position.y = 0.0f;  // exactly on the plane, whatever the rounding
  hit.normal = glm::vec3(0.0f, ray.direction.y < 0.0f ? 1.0f : -1.0f, 0.0f);
  hit.object = kGroundId;
  return true;
}

inline bool TraceableScene::intersect(const Ray& ray, SurfaceHit& hit) const {
  if (!options_.analyticGround) return intersectEmbree(ray, hit);
  const bool body = (!options_.cullByBounds || bounds_.mayHit(ray)) && intersectEmbree(ray, hit);
  return intersectGround(ray, body ? hit.t : ray.tfar, hit) || body;
}

inline bool TraceableScene::occluded(const Ray& ray) const {
  if (!options_.analyticGround) return occludedEmbree(ray);
  if (ground_ && ray.direction.y != 0.0f) {
    const float t = -ray.origin.y / ray.direction.y;
    if (t > ray.tnear && t < ray.tfar) return true;
  }
  if (options_.cullByBounds && !bounds_.mayHit(ray)) return false;
  return occludedEmbree(ray);
}

}  // namespace hashire::render
