#pragma once
// Four lanes of float or 32-bit integer (GCC/Clang vector extensions: one SSE2 register on x86-64,
// the baseline every Debian amd64 machine has) and the few operations the packet tracer needs.
//
// Each function is the lane-wise image of a scalar one elsewhere in renderer/ (named beside it),
// made of the same IEEE operations in the same order, so that every lane has the bits the scalar
// code gives (Simd.* tests check each against its scalar twin on many inputs; PacketTrace.* checks
// whole paths). Nothing here may be an approximation the scalar code does not make.

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hashire::render::simd {

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));  // also the type of a comparison's mask
using U4 = std::uint32_t __attribute__((vector_size(16)));

inline F4 splat(float x) { return F4{x, x, x, x}; }
inline U4 splat(std::uint32_t x) { return U4{x, x, x, x}; }
inline I4 splat(std::int32_t x) { return I4{x, x, x, x}; }

// Reinterpretations (same size, bits unchanged).
// (A C-style cast between vector types of one size is the extensions' bit reinterpretation.)
inline U4 bits(F4 x) { return (U4)x; }
inline F4 floats(U4 x) { return (F4)x; }

// mask ? a : b, lane by lane; `mask` lanes are all ones or all zeros (a comparison's result).
inline F4 select(I4 mask, F4 a, F4 b) {
  const U4 m = (U4)mask;
  return floats((bits(a) & m) | (bits(b) & ~m));
}
inline U4 select(I4 mask, U4 a, U4 b) {
  const U4 m = (U4)mask;
  return (a & m) | (b & ~m);
}

// std::min, std::max and std::clamp exactly, NaN cases included (they are comparisons and picks).
inline F4 min(F4 a, F4 b) { return select(b < a, b, a); }
inline F4 max(F4 a, F4 b) { return select(a < b, b, a); }
inline F4 clamp(F4 v, F4 lo, F4 hi) { return select(v < lo, lo, select(hi < v, hi, v)); }
inline F4 abs(F4 x) { return floats(bits(x) & 0x7fffffffu); }

// Correctly rounded, as std::sqrt is.
inline F4 sqrt(F4 x) {
#if defined(__SSE2__)
  return (F4)_mm_sqrt_ps((__m128)x);
#else
  return F4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

inline bool any(I4 mask) { return (mask[0] | mask[1] | mask[2] | mask[3]) != 0; }
inline bool all(I4 mask) { return (mask[0] & mask[1] & mask[2] & mask[3]) != 0; }
inline int count(I4 mask) { return (mask[0] & 1) + (mask[1] & 1) + (mask[2] & 1) + (mask[3] & 1); }

// roundToNearest (shading.h) for |x| < 2^22, where it is the add and take away of 1.5·2^23; the
// callers' values are in range by construction (fractions of a turn, or checked first).
inline F4 roundSmall(F4 x) {
  constexpr float kMagic = 0x1.8p23f;
  return (x + kMagic) - kMagic;
}
inline bool small(F4 x) { return all(abs(x) < 0x1p22f); }
inline F4 floorSmall(F4 x) {  // floorExact
  const F4 r = roundSmall(x);
  return select(r > x, r - 1.0f, r);
}

// sinCosTurn (shading.h) for u in [0, 1): the same reduction, polynomials and sign flips.
struct SinCos4 {
  F4 sin, cos;
};
inline SinCos4 sinCosTurn(F4 u) {
  constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
  const F4 x = u - roundSmall(u);
  const F4 quadrant = roundSmall(4.0f * x);
  const F4 a = kTwoPi * (x - 0.25f * quadrant);
  const F4 a2 = a * a;
  const F4 sn = a * (1.0f + a2 * (-1.0f / 6 + a2 * (1.0f / 120 + a2 * (-1.0f / 5040 + a2 * (1.0f / 362880)))));
  const F4 cs = 1.0f + a2 * (-0.5f + a2 * (1.0f / 24 + a2 * (-1.0f / 720 + a2 * (1.0f / 40320))));
  const U4 q = (U4) __builtin_convertvector(quadrant, I4) & 3u;
  const I4 odd = (q & 1u) != 0u;
  const F4 s = select(odd, cs, sn), c = select(odd, sn, cs);
  const U4 sinSign = (q >> 1) << 31, cosSign = ((q ^ (q >> 1)) & 1u) << 31;
  return {floats(bits(s) ^ sinSign), floats(bits(c) ^ cosSign)};
}

// Four 3-vectors, one lane each.
struct V4 {
  F4 x, y, z;
};

}  // namespace hashire::render::simd
