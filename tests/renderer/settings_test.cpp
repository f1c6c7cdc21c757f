#include "renderer/render_settings.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire::render {
namespace {

std::string errorOf(RenderSettings s) {
  try {
    validate(s);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RenderSettings, DefaultsAreTheBenchSettings) {
  const RenderSettings s;
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  EXPECT_EQ(s.spp, 16);
  EXPECT_EQ(s.bounces, 1);
  EXPECT_EQ(errorOf(s), "(no error)");
}

TEST(RenderSettings, RefusesEachOutOfRangeValue) {
  RenderSettings s;
  s.width = 0;
  EXPECT_EQ(errorOf(s), "width: must be in [1, 16384] (got 0)");
  s = {};
  s.height = -5;
  EXPECT_EQ(errorOf(s), "height: must be in [1, 16384] (got -5)");
  s = {};
  s.spp = 0;
  EXPECT_EQ(errorOf(s), "spp: must be in [1, 65536] (got 0)");
  s = {};
  s.bounces = 65;
  EXPECT_EQ(errorOf(s), "bounces: must be in [0, 64] (got 65)");
  s = {};
  s.threads = -1;
  EXPECT_EQ(errorOf(s), "threads: must be in [0, 1024] (got -1)");
}

TEST(RenderSettings, NoiseThresholdIsOffByDefaultAndMustBeARelativeErrorBelowOne) {
  RenderSettings s;
  EXPECT_FALSE(s.adaptive());
  for (double ok : {0.0, 1e-6, 0.05, 0.999}) {
    s.noiseThreshold = ok;
    EXPECT_EQ(errorOf(s), "(no error)") << ok;
  }
  s.noiseThreshold = 1.0;
  EXPECT_EQ(errorOf(s), "noise-threshold: must be 0 (off) or a relative error in (0, 1) (got 1)");
  s.noiseThreshold = -0.01;
  EXPECT_EQ(errorOf(s), "noise-threshold: must be 0 (off) or a relative error in (0, 1) (got -0.01)");
  s.noiseThreshold = std::nan("");
  EXPECT_EQ(errorOf(s), "noise-threshold: must be 0 (off) or a relative error in (0, 1) (got nan)");
  s.noiseThreshold = std::numeric_limits<double>::infinity();
  EXPECT_EQ(errorOf(s), "noise-threshold: must be 0 (off) or a relative error in (0, 1) (got inf)");
}

TEST(RenderSettings, RefusesResolutionsBeyondTheMemoryLimitWithAnEstimate) {
  RenderSettings s;
  s.width = 16384;
  s.height = 16384;
  EXPECT_EQ(errorOf(s), "resolution: 16384x16384 needs about 25.8 GB of image memory; the limit is 4.0 GB");
  s.width = 7680;
  s.height = 4320;  // 8K is fine
  EXPECT_EQ(errorOf(s), "(no error)");
  // Adaptive sampling keeps a state per pixel between passes, and counts it.
  s.noiseThreshold = 0.01;
  EXPECT_GT(estimateImageBytes(7680, 4320, true), estimateImageBytes(7680, 4320) + 7680ULL * 4320 * 100);
  EXPECT_EQ(errorOf(s).rfind("resolution: 7680x4320 needs about ", 0), 0u) << errorOf(s);
}

}  // namespace
}  // namespace hashire::render
