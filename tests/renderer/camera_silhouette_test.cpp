// The camera silhouette may only leave out pixels no camera sample of which meets a body.

#include <gtest/gtest.h>

#include "geometry/scene_json.h"
#include "renderer/camera_silhouette.h"
#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

struct Counts {
  int pixelsSeeingABody = 0, keptPixels = 0, boxPixels = 0;
};

// Every pixel's camera samples against Embree; fails on a pixel left out whose sample meets a body.
Counts expectConservative(const TraceableScene& scene, const SceneDescription& desc, int width, int height, int spp, bool blur) {
  const OrthographicCamera camera = makeCamera(desc.camera, width, height, scene.bodyBounds());
  const CameraSilhouette silhouette(scene.bodyParts(), camera, width, height);
  Counts n;
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const PixelSampler sampler(px, py, 0, 5, spp, 1);
      bool sees = false, box = false;
      for (int s = 0; s < spp; ++s) {
        const CameraSample c = cameraSample(camera, sampler, static_cast<std::uint32_t>(s), px, py, blur);
        SurfaceHit hit;
        sees = sees || scene.intersectEmbree(c.ray, hit);
        box = box || scene.bodyBounds().mayHit(c.ray);
      }
      n.pixelsSeeingABody += sees;
      n.keptPixels += silhouette.mayBeSeen(px, py);
      n.boxPixels += box;
      if (sees) {
        EXPECT_TRUE(silhouette.mayBeSeen(px, py)) << "pixel " << px << ", " << py << " sees a body but was left out";
      }
    }
  return n;
}

TEST(CameraSilhouette, KeepsEveryPixelThatSeesABodyAndFewOthers) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  const TraceableScene traceable(device, scene);
  const Counts n = expectConservative(traceable, scene, 320, 180, 64, false);
  EXPECT_GT(n.pixelsSeeingABody, 1000);
  // Tighter than the box by far, and not much more than the body with the filter's reach round it.
  EXPECT_LT(n.keptPixels, n.boxPixels / 2) << n.keptPixels << " kept, " << n.boxPixels << " in the box";
  EXPECT_LT(n.keptPixels, 2 * n.pixelsSeeingABody) << n.keptPixels << " kept, " << n.pixelsSeeingABody << " see a body";
}

TEST(CameraSilhouette, CoversTheWholeShutter) {
  SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  SceneDescription later = scene;
  for (auto& c : later.capsules) c.a.x += 0.4, c.b.x += 0.4, c.a.z -= 0.3, c.b.z -= 0.3;
  for (auto& s : later.spheres) s.center.x += 0.4, s.center.z -= 0.3;
  EmbreeDevice device;
  const TraceableScene traceable(device, std::vector<SceneDescription>{scene, later});
  ASSERT_EQ(traceable.bodyParts().size(), 2u);  // the parts at each instant
  EXPECT_EQ(traceable.bodyParts()[1].size(), scene.capsules.size() + scene.spheres.size());
  const Counts n = expectConservative(traceable, scene, 160, 90, 64, true);
  EXPECT_GT(n.pixelsSeeingABody, 200);
}

// Far from the origin a ray's origin is rounded by more than a pixel: the silhouette must cover that.
TEST(CameraSilhouette, KeepsThePixelsOfABodyFarFromTheOrigin) {
  SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  const glm::dvec3 away(4e4, 0.0, -2.8e4);  // the float step there is 3.9 mm
  for (auto& c : scene.capsules) c.a += away, c.b += away;
  for (auto& s : scene.spheres) s.center += away;
  scene.camera.target += away;
  scene.camera.view_height = 0.25;  // 1.4 mm pixels at 180 rows, a close-up of the hips
  EmbreeDevice device;
  const TraceableScene traceable(device, scene);
  const Counts n = expectConservative(traceable, scene, 320, 180, 16, false);
  EXPECT_GT(n.pixelsSeeingABody, 1000);
}

// A part far outside the frame (kilometres off, beyond an int's pixels) marks nothing and breaks
// nothing (the sanitized build checks the conversions).
TEST(CameraSilhouette, APartFarOutOfTheFrameKeepsNothing) {
  SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  for (auto& c : scene.capsules) c.a.x += 9e3, c.b.x += 9e3;
  for (auto& s : scene.spheres) s.center.x -= 9e3;
  scene.camera.view_height = 1e-5;  // ten micrometres: the parts are 10^10 pixels away
  EmbreeDevice device;
  const TraceableScene traceable(device, scene);
  const OrthographicCamera camera = makeCamera(scene.camera, 64, 36, traceable.bodyBounds());
  EXPECT_EQ(CameraSilhouette(traceable.bodyParts(), camera, 64, 36).coverage(), 0.0);
}

TEST(CameraSilhouette, AFrameWithoutBodiesKeepsNothing) {
  SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  scene.capsules.clear();
  scene.spheres.clear();
  EmbreeDevice device;
  const TraceableScene traceable(device, scene);
  const OrthographicCamera camera = makeCamera(scene.camera, 64, 36, traceable.bodyBounds());
  EXPECT_EQ(CameraSilhouette(traceable.bodyParts(), camera, 64, 36).coverage(), 0.0);
}

}  // namespace
}  // namespace hashire::render
