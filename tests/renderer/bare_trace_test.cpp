// The bench's floors cast the rays a frame casts: one camera ray per sample, a bounce from every
// surface the path reaches (the ground fills the bench view, so every camera ray hits), a shadow ray
// wherever the sun is above the surface. Both random-number sources draw the same dimensions, so they
// cast the same camera and bounce rays and nearly the same shadow rays.

#include <gtest/gtest.h>

#include "geometry/scene_json.h"
#include "renderer/bare_trace.h"
#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

TEST(BareTrace, BothFloorsCastTheRaysAFrameCasts) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  const EmbreeDevice device;
  const RenderSettings s = testing::settings(128, 72, 4, 1);
  const FloorResult hashed = traceFloor(device, scene, s, FloorRandom::kHash);
  const FloorResult sobol = traceFloor(device, scene, s, FloorRandom::kRendererSampler);
  const TraceableScene traceable(device, scene);
  const FrameResult frame = renderFrame(traceable, scene, s);
  const std::uint64_t samples = 128u * 72u * 4u;
  for (const RayCounts& rays : {hashed.rays, sobol.rays, frame.rays}) {
    EXPECT_EQ(rays.camera, samples);
    EXPECT_EQ(rays.bounce, samples);
    EXPECT_GT(rays.shadow, samples / 2);
    EXPECT_LE(rays.shadow, 2 * samples);
  }
  // The renderer's sampler in the floor makes exactly the frame's decisions.
  EXPECT_EQ(sobol.rays.shadow, frame.rays.shadow);
  // The hash draws other numbers: the sun's disc is small, so the shadow rays differ by little.
  EXPECT_NEAR(static_cast<double>(hashed.rays.shadow), static_cast<double>(sobol.rays.shadow), 0.01 * static_cast<double>(samples));
  EXPECT_GT(hashed.seconds, 0.0);
}

}  // namespace
}  // namespace hashire::render
