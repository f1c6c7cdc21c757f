// Motion blur with known answers: a sphere of radius r moving L during the shutter covers, averaged
// over the shutter, exactly its own area πr² (coverage is conserved), spread over the swept stadium
// of area πr² + 2rL.

#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>

#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

struct Areas {
  double mean = 0.0, touched = 0.0;
};

Areas render(const std::vector<SceneDescription>& instants, int threads = 0) {
  EmbreeDevice device;
  TraceableScene traceable(device, instants);
  const FrameResult frame = renderFrame(traceable, instants.front(), testing::settings(320, 240, 64, 0, threads));
  Areas a;
  for (int y = 0; y < frame.film.height(); ++y)
    for (int x = 0; x < frame.film.width(); ++x) {
      const float coverage = frame.film.pixel(x, y)[Film::kA];
      a.mean += coverage;
      a.touched += coverage > 0.0f;
    }
  a.mean *= frame.camera.pixelArea();
  a.touched *= frame.camera.pixelArea();
  return a;
}

std::vector<SceneDescription> movingSphere(double r, double L, int steps) {
  std::vector<SceneDescription> instants;
  for (int k = 0; k < steps; ++k) {
    SceneDescription s = testing::floatingObjects();
    s.capsules.clear();
    s.spheres = {{"ball", {-0.5 * L + L * k / (steps - 1), 1.1, 0.0}, r, "white", ""}};
    s.camera.azimuth_deg = 0;
    s.camera.elevation_deg = 0;  // looking along +Z: the motion is across the image
    instants.push_back(s);
  }
  return instants;
}

TEST(MotionBlur, CoverageIsConservedAndSpreadOverTheSweep) {
  const double r = 0.2, L = 0.8;
  const Areas blurred = render(movingSphere(r, L, 3));
  const Areas still = render(movingSphere(r, 0.0, 2));
  EXPECT_NEAR(blurred.mean, std::numbers::pi * r * r, 0.01 * std::numbers::pi * r * r);
  EXPECT_NEAR(still.mean, std::numbers::pi * r * r, 0.01 * std::numbers::pi * r * r);
  // The pixels touched at all cover the swept stadium πr² + 2rL; the reconstruction filter adds at
  // most a rim as wide as the still sphere's (its edges are covered the whole shutter; the stadium's
  // long edges only briefly, so fewer samples reach them).
  const double swept = std::numbers::pi * r * r + 2 * r * L;
  const double rim = (still.touched - std::numbers::pi * r * r) / (2 * std::numbers::pi * r);
  ASSERT_GT(rim, 0.0);
  EXPECT_GE(blurred.touched, 0.98 * swept);
  EXPECT_LE(blurred.touched, 1.02 * (swept + (2 * std::numbers::pi * r + 2 * L) * rim));
}

TEST(MotionBlur, BlurredFramesAreDeterministicAcrossThreadCounts) {
  const auto instants = movingSphere(0.2, 0.5, 3);
  EmbreeDevice device;
  TraceableScene traceable(device, instants);
  const Film one = renderFrame(traceable, instants.front(), testing::settings(120, 80, 8, 1, 1)).film;
  const Film two = renderFrame(traceable, instants.front(), testing::settings(120, 80, 8, 1, 2)).film;
  EXPECT_EQ(0, std::memcmp(one.data().data(), two.data().data(), one.data().size() * sizeof(float)));
}

}  // namespace
}  // namespace hashire::render
