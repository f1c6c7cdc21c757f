#include "renderer/sampler.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/render_frame.h"
#include "renderer/shading.h"

namespace hashire::render {
namespace {

// Owen-scrambled Sobol' points are a (0, m, 2)-net: each of the 2^m elementary intervals of every shape
// (1×16, 2×8, 4×4, 8×2, 16×1 for 16 points) holds exactly one point, in every pixel and pair.
TEST(Sampler, SixteenSamplesStratifyEveryElementaryInterval) {
  for (std::uint32_t px = 0; px < 8; ++px)
    for (std::uint32_t pair = 0; pair < 5; ++pair) {
      const PixelSampler sampler(px, 3, 0, 0, 16, 1);
      for (int bx = 1; bx <= 16; bx *= 2) {
        const int by = 16 / bx;
        std::set<int> cells;
        for (std::uint32_t i = 0; i < 16; ++i) {
          const glm::vec2 u = sampler.get2D(i, pair);
          ASSERT_GE(u.x, 0.0f);
          ASSERT_LT(u.x, 1.0f);
          ASSERT_GE(u.y, 0.0f);
          ASSERT_LT(u.y, 1.0f);
          cells.insert(static_cast<int>(u.x * static_cast<float>(bx)) * by + static_cast<int>(u.y * static_cast<float>(by)));
        }
        EXPECT_EQ(cells.size(), 16u) << "pixel " << px << " pair " << pair << " intervals " << bx << "x" << by;
      }
    }
}

// get2D as Burley's paper writes it, every reversal made.
glm::vec2 textbook2D(std::uint32_t sampleIndex, std::uint32_t shuffle, std::uint32_t sx, std::uint32_t sy, std::uint32_t mask) {
  auto reverse = [](std::uint32_t x) {
    std::uint32_t r = 0;
    for (int b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
    return r;
  };
  auto owen = [&](std::uint32_t x, std::uint32_t seed) {
    x = reverse(x);
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return reverse(x);
  };
  const std::uint32_t i = owen(sampleIndex, shuffle) & mask;
  return {toUnitFloat(owen(reverse(i), sx)), toUnitFloat(owen(sobolDimension1(i), sy))};
}

TEST(Sampler, TheFastFormIsTheTextbookOne) {
  for (std::uint32_t px = 0; px < 64; ++px)
    for (int spp : {1, 16, 100, 1024}) {
      const PixelSampler sampler(px, 7 * px, px % 3, px * 977u, spp, 2);
      // The seeds as the sampler hashes them (its constructor), for the textbook form.
      const std::uint64_t key = hashKey(hashKey(px * 977u, px % 3), (std::uint64_t{7 * px} << 32) | px);
      std::uint32_t block = 1;
      while (block < static_cast<std::uint32_t>(spp)) block <<= 1;
      for (std::uint32_t pair = 0; pair < dims::count(2); ++pair) {
        const std::uint64_t h = hashKey(key, pair);
        for (std::uint32_t index = 0; index < static_cast<std::uint32_t>(spp); index += 1 + index / 7) {
          const glm::vec2 fast = sampler.get2D(index, pair);
          const glm::vec2 slow = textbook2D(index, static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32),
                                            static_cast<std::uint32_t>(mix64(h) >> 32), block - 1);
          ASSERT_EQ(fast, slow) << "pixel " << px << " spp " << spp << " pair " << pair << " index " << index;
        }
      }
    }
  for (std::uint32_t x : {0u, 1u, 0x80000000u, 0x12345678u, 0xffffffffu}) EXPECT_EQ(reverseBits(sobolDimension1(x)), reversedSobolDimension1(x));
}

TEST(Sampler, TheTableIsTheLoop) {
  // Every index below 2^16 and a spread of larger ones, so that each of the four byte tables is used.
  for (std::uint32_t i = 0; i < (1u << 16); ++i) ASSERT_EQ(reversedSobolDimension1Fast(i), reversedSobolDimension1(i)) << i;
  for (std::uint64_t h = 1; h < 4096; ++h) {
    const auto i = static_cast<std::uint32_t>(mix64(h));
    ASSERT_EQ(reversedSobolDimension1Fast(i), reversedSobolDimension1(i)) << i;
  }
}

TEST(Sampler, PixelsAndPairsAreDecorrelated) {
  const PixelSampler a(0, 0, 0, 0, 16, 1), b(1, 0, 0, 0, 16, 1), c(0, 0, 1, 0, 16, 1);
  EXPECT_NE(a.get2D(0, 0), b.get2D(0, 0));
  EXPECT_NE(a.get2D(0, 0), a.get2D(0, 1));
  EXPECT_NE(a.get2D(0, 0), c.get2D(0, 0));                                // another frame
  EXPECT_EQ(a.get2D(5, 2), PixelSampler(0, 0, 0, 0, 16, 1).get2D(5, 2));  // and nothing else matters
}

// The libm-free rounding gives nearbyint's and floor's values (a zero may lose its sign: == ignores it).
TEST(Sampler, RoundingWithoutLibmIsExact) {
  std::vector<float> values = {0.0f,        -0.0f,   0.5f,     -0.5f,          1.5f,           2.5f,  -2.5f,
                               0.49999997f, 0x1p22f, -0x1p22f, 0x1p22f - 0.5f, 0x1p23f + 2.0f, 1e30f, -1e30f};
  for (int i = -100000; i <= 100000; ++i) values.push_back(static_cast<float>(i) * 0.0137f);
  for (std::uint32_t bits = 0; bits < 0xff000000u; bits += 0x00f1234u) {  // across every exponent, both signs
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (std::isfinite(f)) values.push_back(f);
  }
  for (float f : values) {
    ASSERT_EQ(roundToNearest(f), std::nearbyint(f)) << f;
    ASSERT_EQ(floorExact(f), std::floor(f)) << f;
  }
}

TEST(Sampler, SinCosTurnIsAccurate) {
  for (int i = -2000; i <= 2000; ++i) {
    const float u = static_cast<float>(i) / 1000.0f + 0.000123f;
    const glm::vec2 sc = sinCosTurn(u);
    EXPECT_NEAR(sc.x, std::sin(2.0 * std::numbers::pi * u), 1e-6);
    EXPECT_NEAR(sc.y, std::cos(2.0 * std::numbers::pi * u), 1e-6);
  }
}

TEST(Sampler, FilterOffsetsStayInsideTheRadiusWithGaussianSpread) {
  double sum2 = 0.0;
  const int n = 4096;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
    const PixelSampler s(i, 0, 0, 0, 1, 0);
    const glm::vec2 o = sampleFilterOffset(s.get2D(0, dims::kPixel));
    ASSERT_LE(glm::length(o), kFilterRadius * 1.0001f);
    sum2 += glm::dot(o, o);
  }
  // E[r²] of a 2D Gaussian truncated at 3σ is 2σ²·(1 − 4.5·e^−4.5/(1 − e^−4.5)) ≈ 1.899 σ².
  EXPECT_NEAR(sum2 / n, 1.899 * kFilterSigma * kFilterSigma, 0.05);
}

}  // namespace
}  // namespace hashire::render
