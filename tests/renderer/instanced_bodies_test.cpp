// Several bodies (groups) are traced as Embree instances under a top-level scene. An instance's
// transform is the identity, so nothing a ray meets may change: the same objects in one group or in
// several give the same image bit for bit, with the same object ids, for any thread count; and a
// frame whose groups change is rebuilt.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/render_frame.h"
#include "renderer/traceable_scene.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

// Three bodies of two capsules and a sphere each, side by side on the ground, lit by the sun.
SceneDescription threeBodies(bool grouped) {
  SceneDescription s;
  for (int k = 0; k < 3; ++k) {
    const double z = 1.2 * k;
    const std::string name = fmt::format("b{}", k);
    const std::string group = grouped ? name : "";
    s.capsules.push_back({fmt::format("{}/leg", name), {0.0, 0.1, z}, {0.1, 0.9, z + 0.05}, 0.08, "body", group});
    s.capsules.push_back({fmt::format("{}/trunk", name), {0.1, 0.9, z + 0.05}, {0.15, 1.5, z}, 0.14, "shirt", group});
    s.spheres.push_back({fmt::format("{}/head", name), {0.15, 1.72, z}, 0.12, "skin", group});
  }
  s.camera.target = {0.1, 0.9, 1.2};
  s.camera.view_height = 4.0;
  return s;
}

TEST(InstancedBodies, GroupsAreTheirDescriptionsDistinctNamesInOrder) {
  EXPECT_EQ(threeBodies(true).groups(), (std::vector<std::string>{"b0", "b1", "b2"}));
  EXPECT_EQ(threeBodies(false).groups(), (std::vector<std::string>{""}));
  EXPECT_TRUE(SceneDescription{}.groups().empty());
}

TEST(InstancedBodies, AnImageIsTheSameWhetherItsBodiesAreGroupedOrNot) {
  EmbreeDevice device;
  const SceneDescription flat = threeBodies(false), grouped = threeBodies(true);
  const TraceableScene one(device, flat), three(device, grouped);
  EXPECT_EQ(one.groupCount(), 1u);
  EXPECT_EQ(three.groupCount(), 3u);
  for (int threads : {1, 2}) {
    const RenderSettings settings = testing::settings(96, 54, 8, 1, threads);
    const FrameResult a = renderFrame(one, flat, settings), b = renderFrame(three, grouped, settings);
    ASSERT_EQ(a.film.data().size(), b.film.data().size());
    EXPECT_TRUE(a.film.data() == b.film.data()) << threads << " threads";
    // The bodies are in the picture, and their ids too: every object id appears somewhere.
    std::vector<bool> seen(1 + flat.capsules.size() + flat.spheres.size(), false);
    for (int y = 0; y < 54; ++y)
      for (int x = 0; x < 96; ++x)
        if (const int id = static_cast<int>(b.film.pixel(x, y)[Film::kId]); id > 0) seen[static_cast<std::size_t>(id)] = true;
    for (std::size_t id = 1; id < seen.size(); ++id) EXPECT_TRUE(seen[id]) << "object " << id;
  }
}

TEST(InstancedBodies, RaysMeetEachBodysObjectsByTheirIds) {
  EmbreeDevice device;
  const SceneDescription scene = threeBodies(true);
  const TraceableScene traceable(device, scene);
  for (int k = 0; k < 3; ++k) {
    SurfaceHit hit;
    const float z = 1.2f * static_cast<float>(k);
    ASSERT_TRUE(traceable.intersect(Ray{{0.15f, 3.0f, z}, {0, -1, 0}}, hit)) << k;  // down onto the head
    EXPECT_EQ(hit.object, 1 + 6 + k) << k;                                          // ids: the six capsules, then the spheres
    EXPECT_NEAR(hit.position.y, 1.84f, 1e-4f);
    ASSERT_TRUE(traceable.intersect(Ray{{-3.0f, 0.4f, z + 0.01f}, {1, 0, 0}}, hit)) << k;  // sideways into the leg
    EXPECT_EQ(hit.object, 1 + 2 * k) << k;
    EXPECT_TRUE(traceable.occluded(Ray{{0.15f, 3.0f, z}, {0, -1, 0}}));
  }
}

TEST(InstancedBodies, ChangedGroupsRebuildAndMovedBodiesUpdate) {
  EmbreeDevice device;
  SceneDescription scene = threeBodies(true);
  TraceableScene traceable(device, scene);
  const Ray down{{0.15f, 3.0f, 2.4f}, {0, -1, 0}};
  SurfaceHit hit;
  scene.spheres[2].center.y = 2.0;  // the third head rises: same groups, buffers rewritten
  traceable.update(scene);
  ASSERT_TRUE(traceable.intersect(down, hit));
  EXPECT_NEAR(hit.position.y, 2.12f, 1e-4f);
  EXPECT_NEAR(traceable.bodyBounds().hi.y, 2.12f, 1e-3f);
  scene.spheres[2].group = "b0";  // the same counts, another grouping: rebuilt
  traceable.update(scene);
  EXPECT_EQ(traceable.groupCount(), 3u);
  ASSERT_TRUE(traceable.intersect(down, hit));
  EXPECT_EQ(hit.object, 9);
  for (auto& c : scene.capsules) c.group.clear();
  for (auto& s : scene.spheres) s.group.clear();
  traceable.update(scene);  // one group again
  EXPECT_EQ(traceable.groupCount(), 1u);
  ASSERT_TRUE(traceable.intersect(down, hit));
  EXPECT_EQ(hit.object, 9);
}

}  // namespace
}  // namespace hashire::render
