#include "renderer/traceable_scene.h"

#include <gtest/gtest.h>

#include "renderer/sampler.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

TEST(TraceableScene, ObjectIdsFollowTheDescriptionOrder) {
  const SceneDescription scene = testing::floatingObjects();
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  SurfaceHit hit;
  ASSERT_TRUE(traceable.intersect(Ray{{0.3f, 3.0f, 0.3f}, {0, -1, 0}}, hit));  // straight down onto the head
  EXPECT_EQ(hit.object, 2);
  EXPECT_NEAR(hit.position.y, 1.7f, 1e-4f);
  EXPECT_NEAR(hit.normal.y, 1.0f, 1e-4f);
  ASSERT_TRUE(traceable.intersect(Ray{{-0.05f, 1.0f, 3.0f}, {0, 0, -1}}, hit));
  EXPECT_EQ(hit.object, 1);
  EXPECT_FALSE(traceable.intersect(Ray{{3.0f, 3.0f, 3.0f}, {0, -1, 0}}, hit));  // no ground in this scene
}

TEST(TraceableScene, GroundIsThePlaneYZeroFromEitherSide) {
  SceneDescription scene = testing::floatingObjects();
  scene.ground.enabled = true;
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  SurfaceHit hit;
  ASSERT_TRUE(traceable.intersect(Ray{{5.0f, 2.0f, 1.0f}, glm::normalize(glm::vec3(1, -1, 0))}, hit));
  EXPECT_EQ(hit.object, kGroundId);
  EXPECT_EQ(hit.position.y, 0.0f);
  EXPECT_NEAR(hit.position.x, 7.0f, 1e-5f);
  EXPECT_EQ(hit.normal, glm::vec3(0, 1, 0));
  EXPECT_TRUE(traceable.occluded(Ray{{5.0f, 2.0f, 1.0f}, {0, -1, 0}}));
  EXPECT_FALSE(traceable.occluded(Ray{{5.0f, 2.0f, 1.0f}, {0, 1, 0}}));
  // The body shadows the ground beneath it.
  EXPECT_TRUE(traceable.occluded(Ray{{0.3f, 0.01f, 0.3f}, {0, 1, 0}}));
}

TEST(TraceableScene, UpdateMovesGeometryInPlaceOrRebuilds) {
  SceneDescription scene = testing::floatingObjects();
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  SurfaceHit hit;
  const Ray down{{0.3f, 3.0f, 0.3f}, {0, -1, 0}};
  scene.spheres[0].center.y = 2.0;  // same counts: buffers updated in place
  traceable.update(scene);
  ASSERT_TRUE(traceable.intersect(down, hit));
  EXPECT_NEAR(hit.position.y, 2.2f, 1e-4f);
  scene.spheres.push_back({"extra", {3.0, 1.0, 3.0}, 0.5, "white", ""});  // new count: rebuilt
  traceable.update(scene);
  ASSERT_TRUE(traceable.intersect(Ray{{3.0f, 3.0f, 3.0f}, {0, -1, 0}}, hit));
  EXPECT_EQ(hit.object, 3);
  EXPECT_NEAR(hit.position.y, 1.5f, 1e-4f);
}

TEST(TraceableScene, BoundsNeverCullARayThatHits) {
  const SceneDescription scene = testing::floatingObjects();
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  std::uint64_t state = 99;
  auto uniform = [&] { return static_cast<float>((state = mix64(state)) >> 40) * 0x1p-24f; };
  int hits = 0;
  for (int i = 0; i < 50000; ++i) {
    const glm::vec3 o(uniform() * 4 - 2, uniform() * 3, uniform() * 4 - 2);
    glm::vec3 d(uniform() - 0.5f, uniform() - 0.5f, uniform() - 0.5f);
    if (i % 7 == 0) d.x = 0.0f;  // axis-parallel rays too
    if (i % 11 == 0) d.y = d.z = 0.0f;
    d = glm::normalize(d + glm::vec3(1e-9f));
    SurfaceHit hit;
    if (traceable.intersectEmbree(Ray{o, d}, hit)) {
      ++hits;
      ASSERT_TRUE(traceable.bodyBounds().mayHit(Ray{o, d})) << "seed 99, ray " << i;
    }
  }
  EXPECT_GT(hits, 500);  // the property was exercised
}

}  // namespace
}  // namespace hashire::render
