// The benchmark's metric and its interpolation, on numbers worked by hand.

#include "renderer/quality_benchmark.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hashire::render {
namespace {

Film constant(float value) {
  Film f(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < Film::kChannels; ++c) f.pixel(x, y)[c] = value;
  return f;
}

TEST(QualityBenchmark, RelativeMseIsTheSquaredErrorOverTheReferenceSquaredPlusAHundredth) {
  EXPECT_NEAR(relativeMse(constant(1.1f), constant(1.0f)), 0.01 / 1.01, 1e-7);
  EXPECT_NEAR(relativeMse(constant(0.05f), constant(0.0f)), 0.0025 / 0.01, 1e-7);  // dark: 0.01 keeps it finite
  EXPECT_EQ(relativeMse(constant(0.3f), constant(0.3f)), 0.0);
  // Only R, G and B count: an AOV that differs changes nothing.
  Film aov = constant(1.0f);
  aov.pixel(2, 1)[Film::kZ] = 7.0f;
  EXPECT_EQ(relativeMse(aov, constant(1.0f)), 0.0);
}

TEST(QualityBenchmark, TimeToReachInterpolatesLogLog) {
  const std::vector<QualityPoint> points = {{1, 0.0, 1.0, 2.0, 1e-2, 1.0}, {4, 0.0, 4.0, 8.0, 1e-4, 4.0}};
  EXPECT_NEAR(*timeToReach(points, 1e-3), 2.0, 1e-12);  // halfway in log error: halfway in log time
  EXPECT_NEAR(*timeToReach(points, 1e-3, &QualityPoint::cpuSeconds), 4.0, 1e-12);
  EXPECT_EQ(*timeToReach(points, 0.1), 1.0);  // the first point is already below
  EXPECT_FALSE(timeToReach(points, 1e-5).has_value());
}

}  // namespace
}  // namespace hashire::render
