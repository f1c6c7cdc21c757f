// The EXR packing's fast path (F16C) gives exactly the bytes of Imath's conversion, in the layout the
// file's header declares.

#include "renderer/exr_pixels.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <Imath/half.h>
#include <gtest/gtest.h>

#include "renderer/film.h"

namespace hashire::render {
namespace {

TEST(ExrPixels, FastPathMatchesImathBitForBit) {
  if (!cpuHasF16c()) GTEST_SKIP() << "no F16C here: both paths are the portable one";
  std::vector<float> values = {0.0f,
                               -0.0f,
                               1.0f,
                               -1.0f,
                               0.5f,
                               65504.0f,
                               65519.0f,
                               65520.0f,
                               1e10f,
                               -1e10f,
                               std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(),
                               6e-8f,
                               3e-8f,
                               1e-5f,
                               -6.1e-5f,
                               1e-30f,
                               std::numeric_limits<float>::denorm_min()};
  // Ties between two halves (round to even goes down for 1 + 2^-11, up for 1 + 3 * 2^-11).
  values.push_back(1.0f + std::ldexp(1.0f, -11));
  values.push_back(1.0f + 3.0f * std::ldexp(1.0f, -11));
  std::mt19937 random(7);
  std::uniform_real_distribution<float> exponent(-30.0f, 20.0f), sign(-1.0f, 1.0f);
  while (values.size() % Film::kChannels != 0 || values.size() < 120000) values.push_back(std::copysign(std::exp2(exponent(random)), sign(random)));
  const std::size_t pixels = values.size() / Film::kChannels;
  std::vector<unsigned char> fast(pixels * kExrPixelBytes, 0xAB), portable(pixels * kExrPixelBytes, 0xCD);
  packExrPixels(values.data(), pixels, fast.data());
  packExrPixelsPortable(values.data(), pixels, portable.data());
  ASSERT_EQ(fast.size(), portable.size());
  for (std::size_t i = 0; i < fast.size(); ++i) ASSERT_EQ(fast[i], portable[i]) << "byte " << i << " of pixel " << i / kExrPixelBytes;
}

TEST(ExrPixels, LayoutIsHalfColourFloatZHalfNormalAlbedoFloatId) {
  float pixel[Film::kChannels];
  for (int c = 0; c < Film::kChannels; ++c) pixel[c] = 0.25f * static_cast<float>(c + 1);
  pixel[Film::kZ] = 12.345678f;  // needs 32 bits
  pixel[Film::kId] = 3.0f;
  unsigned char out[kExrPixelBytes];
  packExrPixels(pixel, 1, out);
  auto halfAt = [&](int offset) {
    unsigned short bits = 0;
    std::memcpy(&bits, out + offset, 2);
    Imath::half h;
    h.setBits(bits);
    return static_cast<float>(h);
  };
  auto floatAt = [&](int offset) {
    float f = 0.0f;
    std::memcpy(&f, out + offset, 4);
    return f;
  };
  for (int c = 0; c < 4; ++c) EXPECT_EQ(halfAt(2 * c), pixel[c]) << c;
  EXPECT_EQ(floatAt(8), pixel[Film::kZ]);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(halfAt(12 + 2 * c), pixel[Film::kNormal + c]) << c;
  EXPECT_EQ(floatAt(24), pixel[Film::kId]);
}

}  // namespace
}  // namespace hashire::render
