#include "renderer/traceable_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "base/check.h"

namespace hashire::render {

namespace {

constexpr unsigned kCapsuleGeomId = 0;
constexpr unsigned kSphereGeomId = 1;
constexpr unsigned kGroundGeomId = 2;
constexpr unsigned kCapsuleEndGeomId = 3;
constexpr unsigned kFirstInstanceGeomId = 16;  // body g's instance in the top-level scene
constexpr float kGroundQuadHalfSize = 1e4f;    // "infinite" for any camera that frames a runner

RTCRayHit toEmbree(const Ray& ray) {
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = ray.tnear;
  rh.ray.tfar = ray.tfar;
  rh.ray.time = ray.time;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

glm::vec3 facing(glm::vec3 n, glm::vec3 direction) {
  n = glm::normalize(n);
  return glm::dot(n, direction) > 0.0f ? -n : n;
}

}  // namespace

TraceableScene::TraceableScene(const EmbreeDevice& device, const SceneDescription& scene, TraceOptions options)
    : TraceableScene(device, std::vector<SceneDescription>{scene}, options) {}

TraceableScene::TraceableScene(const EmbreeDevice& device, const std::vector<SceneDescription>& instants, TraceOptions options)
    : device_(device), options_(options) {
  if (!options_.analyticGround) options_.cullByBounds = false;
  build(instants);
}

TraceableScene::~TraceableScene() { release(); }

void TraceableScene::release() {
  for (Body& body : bodies_)
    if (body.scene != scene_) rtcReleaseScene(body.scene);
  bodies_.clear();
  if (scene_) rtcReleaseScene(scene_);
  scene_ = nullptr;
}

void TraceableScene::build(const std::vector<SceneDescription>& instants) {
  HASHIRE_CHECK(!instants.empty(), "TraceableScene: no instants");
  const SceneDescription& scene = instants.front();
  timeSteps_ = static_cast<unsigned>(instants.size());
  release();
  scene_ = rtcNewScene(device_.handle());
  capsuleCount_ = scene.capsules.size();
  sphereCount_ = scene.spheres.size();
  groups_ = scene.groups();
  bodies_.resize(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    Body& body = bodies_[g];
    for (std::size_t i = 0; i < capsuleCount_; ++i)
      if (scene.capsules[i].group == groups_[g]) body.capsuleSources.push_back(i), body.capsuleIds.push_back(static_cast<int>(1 + i));
    for (std::size_t i = 0; i < sphereCount_; ++i)
      if (scene.spheres[i].group == groups_[g]) body.sphereSources.push_back(i), body.sphereIds.push_back(static_cast<int>(1 + capsuleCount_ + i));
    body.scene = groups_.size() == 1 ? scene_ : rtcNewScene(device_.handle());
    buildBody(body);
    if (body.scene == scene_) continue;
    body.instance = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(body.instance, body.scene);
    constexpr float kIdentity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};  // bodies are placed in the world already
    rtcSetGeometryTransform(body.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, kIdentity);
    rtcAttachGeometryByID(scene_, body.instance, kFirstInstanceGeomId + static_cast<unsigned>(g));
    rtcReleaseGeometry(body.instance);
  }
  if (!options_.analyticGround && scene.ground.enabled) {
    RTCGeometry quad = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_QUAD);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(quad, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
    const float h = kGroundQuadHalfSize;
    const float corners[12] = {-h, 0, -h, -h, 0, h, h, 0, h, h, 0, -h};
    std::copy(corners, corners + 12, v);
    auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(quad, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 1));
    for (unsigned i = 0; i < 4; ++i) index[i] = i;
    rtcCommitGeometry(quad);
    rtcAttachGeometryByID(scene_, quad, kGroundGeomId);
    rtcReleaseGeometry(quad);
  }
  writeBuffers(instants);
}

void TraceableScene::buildBody(Body& body) {
  const std::size_t capsules = body.capsuleSources.size(), spheres = body.sphereSources.size();
  if (capsules > 0) {
    // Each capsule is one segment of a round linear curve: a cylinder with a sphere at each end when
    // the segment has no neighbours, which the flags buffer states explicitly. Embree 3.13's curve
    // test misses rays within ~0.01° of the segment's axis, though, and draws nothing for a = b; an
    // orthographic camera makes every ray parallel, so a limb pointing at the camera would vanish.
    // An explicit sphere at each end closes both holes (an axis-parallel ray inside the radius meets
    // a cap before the cylinder anyway): tests/renderer/end_caps_test.cpp.
    body.capsules = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    rtcSetGeometryTimeStepCount(body.capsules, timeSteps_);
    for (unsigned k = 0; k < timeSteps_; ++k)
      rtcSetNewGeometryBuffer(body.capsules, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 2 * capsules);
    auto* index =
        static_cast<unsigned*>(rtcSetNewGeometryBuffer(body.capsules, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), capsules));
    auto* flags = static_cast<unsigned char*>(rtcSetNewGeometryBuffer(body.capsules, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, 1, capsules));
    for (std::size_t i = 0; i < capsules; ++i) {
      index[i] = static_cast<unsigned>(2 * i);
      flags[i] = 0;  // no left or right neighbour: both ends capped
    }
    rtcAttachGeometryByID(body.scene, body.capsules, kCapsuleGeomId);
    rtcReleaseGeometry(body.capsules);  // the scene holds the reference
    body.capsuleEnds = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetGeometryTimeStepCount(body.capsuleEnds, timeSteps_);
    for (unsigned k = 0; k < timeSteps_; ++k)
      rtcSetNewGeometryBuffer(body.capsuleEnds, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 2 * capsules);
    rtcAttachGeometryByID(body.scene, body.capsuleEnds, kCapsuleEndGeomId);
    rtcReleaseGeometry(body.capsuleEnds);
  }
  if (spheres > 0) {
    body.spheres = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetGeometryTimeStepCount(body.spheres, timeSteps_);
    for (unsigned k = 0; k < timeSteps_; ++k)
      rtcSetNewGeometryBuffer(body.spheres, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT4, 4 * sizeof(float), spheres);
    rtcAttachGeometryByID(body.scene, body.spheres, kSphereGeomId);
    rtcReleaseGeometry(body.spheres);
  }
}

void TraceableScene::writeBuffers(const std::vector<SceneDescription>& instants) {
  bounds_ = Bounds{};
  parts_.assign(timeSteps_, {});
  ground_ = instants.front().ground.enabled;
  for (const auto& scene : instants)
    HASHIRE_CHECK(scene.capsules.size() == capsuleCount_ && scene.spheres.size() == sphereCount_,
                  "TraceableScene: every instant of the shutter needs the same capsules and spheres");
  for (Body& body : bodies_) {
    for (unsigned step = 0; step < timeSteps_; ++step) writeStep(body, instants[step], step);
    if (body.capsules) rtcCommitGeometry(body.capsules), rtcCommitGeometry(body.capsuleEnds);
    if (body.spheres) rtcCommitGeometry(body.spheres);
    if (body.instance) {
      rtcCommitScene(body.scene);
      rtcCommitGeometry(body.instance);  // its scene's bounds changed
    }
  }
  if (!bounds_.empty()) {
    // Float rounding in Embree's own bounds must never fall outside ours.
    const float pad = 1e-4f * (1.0f + glm::length(bounds_.hi - bounds_.lo));
    bounds_.lo -= pad;
    bounds_.hi += pad;
  }
  rtcCommitScene(scene_);
  device_.throwIfError();
}

void TraceableScene::writeStep(Body& body, const SceneDescription& scene, unsigned step) {
  if (body.capsules) {
    auto* v = static_cast<float*>(rtcGetGeometryBufferData(body.capsules, RTC_BUFFER_TYPE_VERTEX, step));
    for (std::size_t i = 0; i < body.capsuleSources.size(); ++i) {
      const auto& c = scene.capsules[body.capsuleSources[i]];
      const glm::vec3 a(c.a), b(c.b);
      const auto r = static_cast<float>(c.radius);
      float* q = v + 8 * i;
      q[0] = a.x, q[1] = a.y, q[2] = a.z, q[3] = r;
      q[4] = b.x, q[5] = b.y, q[6] = b.z, q[7] = r;
      bounds_.extend(a, r);
      bounds_.extend(b, r);
      parts_[step].push_back({a, b, r});
    }
    rtcUpdateGeometryBuffer(body.capsules, RTC_BUFFER_TYPE_VERTEX, step);
    // The same (x, y, z, r) records, read as points: each end's sphere.
    auto* ends = static_cast<float*>(rtcGetGeometryBufferData(body.capsuleEnds, RTC_BUFFER_TYPE_VERTEX, step));
    std::copy(v, v + 8 * body.capsuleSources.size(), ends);
    rtcUpdateGeometryBuffer(body.capsuleEnds, RTC_BUFFER_TYPE_VERTEX, step);
  }
  if (body.spheres) {
    auto* v = static_cast<float*>(rtcGetGeometryBufferData(body.spheres, RTC_BUFFER_TYPE_VERTEX, step));
    for (std::size_t i = 0; i < body.sphereSources.size(); ++i) {
      const auto& s = scene.spheres[body.sphereSources[i]];
      const glm::vec3 c(s.center);
      const auto r = static_cast<float>(s.radius);
      float* q = v + 4 * i;
      q[0] = c.x, q[1] = c.y, q[2] = c.z, q[3] = r;
      bounds_.extend(c, r);
      parts_[step].push_back({c, c, r});
    }
    rtcUpdateGeometryBuffer(body.spheres, RTC_BUFFER_TYPE_VERTEX, step);
  }
}

void TraceableScene::update(const SceneDescription& scene) { update(std::vector<SceneDescription>{scene}); }

void TraceableScene::update(const std::vector<SceneDescription>& instants) {
  const SceneDescription& scene = instants.front();
  const bool sameGround = options_.analyticGround || scene.ground.enabled == ground_;
  // The same objects in the same groups (every frame of an animation): buffers are rewritten.
  bool sameObjects = instants.size() == timeSteps_ && scene.capsules.size() == capsuleCount_ && scene.spheres.size() == sphereCount_;
  if (sameObjects && groups_.size() > 1) {
    for (std::size_t g = 0; g < bodies_.size() && sameObjects; ++g) {
      for (std::size_t i : bodies_[g].capsuleSources) sameObjects = sameObjects && scene.capsules[i].group == groups_[g];
      for (std::size_t i : bodies_[g].sphereSources) sameObjects = sameObjects && scene.spheres[i].group == groups_[g];
    }
  } else if (sameObjects) {
    sameObjects = scene.groups().size() == groups_.size();
  }
  if (sameObjects && sameGround)
    writeBuffers(instants);
  else
    build(instants);
}

bool TraceableScene::intersectEmbree(const Ray& ray, SurfaceHit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = toEmbree(ray);
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.position = ray.origin + ray.direction * hit.t;
  // An instance's transform is the identity: its normal is the world's.
  hit.normal = facing(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), ray.direction);
  const unsigned instance = rh.hit.instID[0];
  if (instance == RTC_INVALID_GEOMETRY_ID && rh.hit.geomID == kGroundGeomId) {
    hit.object = kGroundId;
    hit.position.y = 0.0f;
    return true;
  }
  const Body& body = instance == RTC_INVALID_GEOMETRY_ID ? bodies_.front() : bodies_[instance - kFirstInstanceGeomId];
  const std::size_t prim = rh.hit.primID;
  switch (rh.hit.geomID) {
    case kCapsuleGeomId: hit.object = body.capsuleIds[prim]; break;
    case kCapsuleEndGeomId: hit.object = body.capsuleIds[prim / 2]; break;
    default: hit.object = body.sphereIds[prim]; break;
  }
  return true;
}

bool TraceableScene::occludedEmbree(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = toEmbree(ray).ray;
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.0f;  // Embree sets tfar = −inf on a hit
}

}  // namespace hashire::render
