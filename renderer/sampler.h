#pragma once
// Deterministic low-discrepancy samples from a counter-based hash of (pixel, sample, frame, seed).
// Nothing here has state that depends on which thread or in which order pixels are rendered, so an
// image is bit-identical for any thread count or tile order.
//
// Each pair of dimensions is a 2D Sobol' point set (the first two Sobol' dimensions), Owen-scrambled
// with a per-pixel, per-pair seed, and the sample index is shuffled per pair so that pairs are
// decorrelated ("padded" Sobol'): Burley, "Practical Hash-based Owen Scrambling", JCGT 2020.

#include <cstdint>

#include <glm/vec2.hpp>

namespace hashire::render {

// SplitMix64's finaliser: a good 64-bit mixing function (Steele, Lea, Flood 2014).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t hashKey(std::uint64_t a, std::uint64_t b) { return mix64(a ^ mix64(b + 0x9e3779b97f4a7c15ULL)); }

// The bits within each byte reversed, then the bytes swapped (one instruction).
constexpr std::uint32_t reverseBits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  return __builtin_bswap32(x);
}

// The Laine–Karras permutation: every bit is flipped depending only on the bits below it.
constexpr std::uint32_t laineKarras(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

// Nested uniform (Owen) scrambling of a 32-bit fixed-point value: Laine–Karras on the reversed bits,
// so that every bit is flipped depending only on the bits above it.
constexpr std::uint32_t owenScramble(std::uint32_t x, std::uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

// Second Sobol' dimension (the first is the van der Corput sequence, reverseBits(i)).
constexpr std::uint32_t sobolDimension1(std::uint32_t i) {
  std::uint32_t r = 0;
  for (std::uint32_t v = 1u << 31; i != 0; i >>= 1, v ^= v >> 1)
    if (i & 1u) r ^= v;
  return r;
}

// reverseBits(sobolDimension1(i)), made directly: the generator's columns reversed.
constexpr std::uint32_t reversedSobolDimension1(std::uint32_t i) {
  std::uint32_t r = 0;
  for (std::uint32_t v = 1u; i != 0; i >>= 1, v ^= v << 1)
    if (i & 1u) r ^= v;
  return r;
}

// reversedSobolDimension1 a byte of the index at a time: the loop above takes a branch per bit of a
// random index (mispredicted half the time), four table lookups take none. The same bits
// (Sampler.TheTableIsTheLoop).
struct ReversedSobolTable {
  std::uint32_t byte[4][256];
  constexpr ReversedSobolTable() : byte{} {
    for (std::uint32_t k = 0; k < 4; ++k)
      for (std::uint32_t b = 0; b < 256; ++b) byte[k][b] = reversedSobolDimension1(b << (8 * k));
  }
};
inline constexpr ReversedSobolTable kReversedSobol;
inline std::uint32_t reversedSobolDimension1Fast(std::uint32_t i) {
  const auto& t = kReversedSobol.byte;
  return t[0][i & 0xffu] ^ t[1][(i >> 8) & 0xffu] ^ t[2][(i >> 16) & 0xffu] ^ t[3][i >> 24];
}

// [0, 1) from the top 24 bits, so the result is exactly representable and never rounds up to 1.
constexpr float toUnitFloat(std::uint32_t x) { return static_cast<float>(x >> 8) * 0x1p-24f; }

// Which pair of dimensions each decision of a path uses. The pixel position comes first so that it is
// best stratified; pair 1 is kept for the shutter time (motion blur); then (sun, bounce) per vertex.
namespace dims {
constexpr std::uint32_t kPixel = 0;
constexpr std::uint32_t kTime = 1;
constexpr std::uint32_t sun(std::uint32_t vertex) { return 2 + 2 * vertex; }
constexpr std::uint32_t bounce(std::uint32_t vertex) { return 3 + 2 * vertex; }
constexpr std::uint32_t count(int bounces) { return bounce(static_cast<std::uint32_t>(bounces)); }  // pairs a path may use
}  // namespace dims

// The samples of one pixel in one frame. The per-pair seeds are hashed once per pixel, not per sample.
class PixelSampler {
 public:
  static constexpr std::uint32_t kMaxPairs = dims::count(64);

  PixelSampler(std::uint32_t px, std::uint32_t py, std::uint32_t frame, std::uint64_t seed, int spp, int bounces) : pairs_(dims::count(bounces)) {
    const std::uint64_t key = hashKey(hashKey(seed, frame), (std::uint64_t{py} << 32) | px);
    for (std::uint32_t pair = 0; pair < pairs_; ++pair) {
      const std::uint64_t h = hashKey(key, pair);
      seeds_[pair] = {static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32), static_cast<std::uint32_t>(mix64(h) >> 32)};
    }
    // The shuffle permutes indices within the smallest power-of-two block holding every sample; keeping
    // the index small keeps the Sobol' loop short.
    std::uint32_t block = 1;
    while (block < static_cast<std::uint32_t>(spp)) block <<= 1;
    indexMask_ = block - 1;
  }

  // The shuffled index i = owenScramble(sampleIndex, shuffle), then the point (owenScramble(
  // reverseBits(i), x), owenScramble(sobolDimension1(i), y)): written with laineKarras so that the
  // reversals that cancel are not made (4 reversals a pair instead of 7; the same bits,
  // Sampler.TheFastFormIsTheTextbookOne).
  glm::vec2 get2D(std::uint32_t sampleIndex, std::uint32_t pair) const {
    const Seeds& s = seeds_[pair];
    const std::uint32_t i = reverseBits(laineKarras(reverseBits(sampleIndex), s.shuffle)) & indexMask_;
    return {toUnitFloat(reverseBits(laineKarras(i, s.x))), toUnitFloat(reverseBits(laineKarras(reversedSobolDimension1Fast(i), s.y)))};
  }

  // The per-pair seeds and the shuffle's index mask, for the packet kernel's get2D (lanes.inl).
  struct Seeds {
    std::uint32_t shuffle, x, y;
  };
  const Seeds& seeds(std::uint32_t pair) const { return seeds_[pair]; }
  std::uint32_t indexMask() const { return indexMask_; }

 private:
  Seeds seeds_[kMaxPairs];
  std::uint32_t pairs_;
  std::uint32_t indexMask_;
};

}  // namespace hashire::render
