// The same inputs give bit-identical images whatever the thread count; shortcuts change no pixel
// beyond float rounding.

#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "geometry/scene_json.h"
#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

RenderSettings settings(int threads) { return testing::settings(200, 120, 8, 2, threads); }

TEST(Determinism, BitIdenticalWithOneOrTwoThreadsAndRepeatedRuns) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const Film one = renderFrame(traceable, scene, settings(1)).film;
  const Film two = renderFrame(traceable, scene, settings(2)).film;
  const Film again = renderFrame(traceable, scene, settings(2)).film;
  ASSERT_EQ(one.data().size(), two.data().size());
  EXPECT_EQ(0, std::memcmp(one.data().data(), two.data().data(), one.data().size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(two.data().data(), again.data().data(), two.data().size() * sizeof(float)));
}

// A sequence renders into the film of a frame already written, without clearing it: every value must
// be overwritten, whatever the film held.
TEST(Determinism, ARecycledFilmGivesTheSameImageAsAFreshOne) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const Film fresh = renderFrame(traceable, scene, settings(2)).film;
  Film stale(fresh.width(), fresh.height());
  for (int y = 0; y < stale.height(); ++y)
    for (int x = 0; x < stale.width(); ++x)
      for (int c = 0; c < Film::kChannels; ++c) stale.pixel(x, y)[c] = std::numeric_limits<float>::quiet_NaN();
  const float* before = stale.data().data();
  const Film reused = renderFrame(traceable, scene, settings(2), nullptr, std::move(stale)).film;
  EXPECT_EQ(before, reused.data().data()) << "the recycled film's memory was not used";
  ASSERT_EQ(fresh.data().size(), reused.data().size());
  EXPECT_EQ(0, std::memcmp(fresh.data().data(), reused.data().data(), fresh.data().size() * sizeof(float)));
  // A film of another size is not used: the frame comes out at the settings' size.
  const Film resized = renderFrame(traceable, scene, settings(2), nullptr, Film(7, 5)).film;
  EXPECT_EQ(fresh.width(), resized.width());
  EXPECT_EQ(0, std::memcmp(fresh.data().data(), resized.data().data(), fresh.data().size() * sizeof(float)));
}

TEST(Determinism, FrameAndSeedChangeTheNoiseButNotTheMean) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  RenderSettings a = settings(0), b = settings(0);
  b.frame = 7;
  const Film fa = renderFrame(traceable, scene, a).film, fb = renderFrame(traceable, scene, b).film;
  double meanA = 0, meanB = 0;
  int differing = 0;
  for (std::size_t i = 0; i < fa.data().size(); i += Film::kChannels) {
    meanA += fa.data()[i];
    meanB += fb.data()[i];
    differing += fa.data()[i] != fb.data()[i];
  }
  EXPECT_GT(differing, 1000);
  EXPECT_NEAR(meanA / meanB, 1.0, 0.01);
}

// The analytic ground and the bounding-box culling are optimisations: against a scene where every ray
// goes through Embree (ground as a quad), the image must be the same up to float rounding.
TEST(Determinism, ShortcutsDoNotChangeTheImage) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene fast(device, scene), plain(device, scene, TraceOptions{.analyticGround = false, .cullByBounds = false});
  const Film a = renderFrame(fast, scene, settings(0)).film, b = renderFrame(plain, scene, settings(0)).film;
  int far = 0;
  for (std::size_t i = 0; i < a.data().size(); ++i)
    if (i % Film::kChannels != Film::kZ) far += std::abs(a.data()[i] - b.data()[i]) > 1e-3f;
  // A handful of samples may land on the other side of a shadow edge after a 1-ulp difference.
  EXPECT_LT(far, static_cast<int>(a.data().size() / 2000));
}

}  // namespace
}  // namespace hashire::render
