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
constexpr float kGroundQuadHalfSize = 1e4f;  // "infinite" for any camera that frames a runner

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

TraceableScene::~TraceableScene() {
  if (scene_) rtcReleaseScene(scene_);
}

void TraceableScene::build(const std::vector<SceneDescription>& instants) {
  HASHIRE_CHECK(!instants.empty(), "TraceableScene: no instants");
  const SceneDescription& scene = instants.front();
  timeSteps_ = static_cast<unsigned>(instants.size());
  if (scene_) rtcReleaseScene(scene_);
  scene_ = rtcNewScene(device_.handle());
  capsuleCount_ = scene.capsules.size();
  sphereCount_ = scene.spheres.size();
  capsules_ = spheres_ = capsuleEnds_ = nullptr;
  if (capsuleCount_ > 0) {
    // Each capsule is one segment of a round linear curve: a cylinder with a sphere at each end when
    // the segment has no neighbours, which the flags buffer states explicitly. Embree 3.13's curve
    // test misses rays within ~0.01° of the segment's axis, though, and draws nothing for a = b; an
    // orthographic camera makes every ray parallel, so a limb pointing at the camera would vanish.
    // An explicit sphere at each end closes both holes (an axis-parallel ray inside the radius meets
    // a cap before the cylinder anyway): tests/renderer/end_caps_test.cpp.
    capsules_ = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    rtcSetGeometryTimeStepCount(capsules_, timeSteps_);
    for (unsigned k = 0; k < timeSteps_; ++k)
      rtcSetNewGeometryBuffer(capsules_, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 2 * capsuleCount_);
    auto* index =
        static_cast<unsigned*>(rtcSetNewGeometryBuffer(capsules_, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), capsuleCount_));
    auto* flags = static_cast<unsigned char*>(rtcSetNewGeometryBuffer(capsules_, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, 1, capsuleCount_));
    for (std::size_t i = 0; i < capsuleCount_; ++i) {
      index[i] = static_cast<unsigned>(2 * i);
      flags[i] = 0;  // no left or right neighbour: both ends capped
    }
    rtcAttachGeometryByID(scene_, capsules_, kCapsuleGeomId);
    rtcReleaseGeometry(capsules_);  // the scene holds the reference
    capsuleEnds_ = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetGeometryTimeStepCount(capsuleEnds_, timeSteps_);
    for (unsigned k = 0; k < timeSteps_; ++k)
      rtcSetNewGeometryBuffer(capsuleEnds_, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 2 * capsuleCount_);
    rtcAttachGeometryByID(scene_, capsuleEnds_, kCapsuleEndGeomId);
    rtcReleaseGeometry(capsuleEnds_);
  }
  if (sphereCount_ > 0) {
    spheres_ = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetGeometryTimeStepCount(spheres_, timeSteps_);
    for (unsigned k = 0; k < timeSteps_; ++k)
      rtcSetNewGeometryBuffer(spheres_, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT4, 4 * sizeof(float), sphereCount_);
    rtcAttachGeometryByID(scene_, spheres_, kSphereGeomId);
    rtcReleaseGeometry(spheres_);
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

void TraceableScene::writeBuffers(const std::vector<SceneDescription>& instants) {
  bounds_ = Bounds{};
  ground_ = instants.front().ground.enabled;
  for (const auto& scene : instants)
    HASHIRE_CHECK(scene.capsules.size() == capsuleCount_ && scene.spheres.size() == sphereCount_,
                  "TraceableScene: every instant of the shutter needs the same capsules and spheres");
  for (unsigned step = 0; step < timeSteps_; ++step) writeStep(instants[step], step);
  if (capsules_) rtcCommitGeometry(capsules_), rtcCommitGeometry(capsuleEnds_);
  if (spheres_) rtcCommitGeometry(spheres_);
  if (!bounds_.empty()) {
    // Float rounding in Embree's own bounds must never fall outside ours.
    const float pad = 1e-4f * (1.0f + glm::length(bounds_.hi - bounds_.lo));
    bounds_.lo -= pad;
    bounds_.hi += pad;
  }
  rtcCommitScene(scene_);
  device_.throwIfError();
}

void TraceableScene::writeStep(const SceneDescription& scene, unsigned step) {
  if (capsules_) {
    auto* v = static_cast<float*>(rtcGetGeometryBufferData(capsules_, RTC_BUFFER_TYPE_VERTEX, step));
    for (std::size_t i = 0; i < capsuleCount_; ++i) {
      const auto& c = scene.capsules[i];
      const glm::vec3 a(c.a), b(c.b);
      const auto r = static_cast<float>(c.radius);
      float* q = v + 8 * i;
      q[0] = a.x, q[1] = a.y, q[2] = a.z, q[3] = r;
      q[4] = b.x, q[5] = b.y, q[6] = b.z, q[7] = r;
      bounds_.extend(a, r);
      bounds_.extend(b, r);
    }
    rtcUpdateGeometryBuffer(capsules_, RTC_BUFFER_TYPE_VERTEX, step);
    // The same (x, y, z, r) records, read as points: each end's sphere.
    auto* ends = static_cast<float*>(rtcGetGeometryBufferData(capsuleEnds_, RTC_BUFFER_TYPE_VERTEX, step));
    std::copy(v, v + 8 * capsuleCount_, ends);
    rtcUpdateGeometryBuffer(capsuleEnds_, RTC_BUFFER_TYPE_VERTEX, step);
  }
  if (spheres_) {
    auto* v = static_cast<float*>(rtcGetGeometryBufferData(spheres_, RTC_BUFFER_TYPE_VERTEX, step));
    for (std::size_t i = 0; i < sphereCount_; ++i) {
      const auto& s = scene.spheres[i];
      const glm::vec3 c(s.center);
      const auto r = static_cast<float>(s.radius);
      float* q = v + 4 * i;
      q[0] = c.x, q[1] = c.y, q[2] = c.z, q[3] = r;
      bounds_.extend(c, r);
    }
    rtcUpdateGeometryBuffer(spheres_, RTC_BUFFER_TYPE_VERTEX, step);
  }
}

void TraceableScene::update(const SceneDescription& scene) { update(std::vector<SceneDescription>{scene}); }

void TraceableScene::update(const std::vector<SceneDescription>& instants) {
  const SceneDescription& scene = instants.front();
  const bool sameGround = options_.analyticGround || scene.ground.enabled == ground_;
  if (instants.size() == timeSteps_ && scene.capsules.size() == capsuleCount_ && scene.spheres.size() == sphereCount_ && sameGround)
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
  hit.normal = facing(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), ray.direction);
  if (rh.hit.geomID == kGroundGeomId) {
    hit.object = kGroundId;
    hit.position.y = 0.0f;
    return true;
  }
  const int prim = static_cast<int>(rh.hit.primID);
  switch (rh.hit.geomID) {
    case kCapsuleGeomId: hit.object = 1 + prim; break;
    case kCapsuleEndGeomId: hit.object = 1 + prim / 2; break;
    default: hit.object = 1 + static_cast<int>(capsuleCount_) + prim; break;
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
