// Lanes of float or 32-bit integer (GCC/Clang vector extensions) and the operations the packet
// tracer needs, each the lane-wise image of a scalar one elsewhere in renderer/ (named beside it),
// made of the same IEEE operations in the same order, so that every lane has the bits the scalar
// code gives. Nothing here may be an approximation the scalar code does not make, nor a fused
// multiply-add (the kernels are built without -mfma).
//
// Not a header: kernel_sse2.cpp and kernel_avx2.cpp include it inside a namespace of their own, with
// HASHIRE_LANES 4 or 8 and their own instruction set, so that no inline function here is shared by
// the two (an AVX2 copy chosen by the linker for the SSE2 code would fault on an older CPU).

constexpr int kLanes = HASHIRE_LANES;
typedef float F __attribute__((vector_size(4 * kLanes)));
typedef std::int32_t I __attribute__((vector_size(4 * kLanes)));  // also a comparison's mask
typedef std::uint32_t U __attribute__((vector_size(4 * kLanes)));
struct V3 {
  F x, y, z;
};

inline F splat(float x) {
  F v{};
  for (int k = 0; k < kLanes; ++k) v[k] = x;
  return v;
}
inline U splat(std::uint32_t x) {
  U v{};
  for (int k = 0; k < kLanes; ++k) v[k] = x;
  return v;
}
inline I splat(std::int32_t x) {
  I v{};
  for (int k = 0; k < kLanes; ++k) v[k] = x;
  return v;
}
inline U laneIndices(std::uint32_t first) {
  U v{};
  for (int k = 0; k < kLanes; ++k) v[k] = first + static_cast<std::uint32_t>(k);
  return v;
}

// A C-style cast between vector types of one size is the extensions' bit reinterpretation.
inline U bits(F x) { return (U)x; }
inline F floats(U x) { return (F)x; }

// mask ? a : b, lane by lane; a mask's lanes are all ones or all zeros.
inline F select(I mask, F a, F b) { return floats((bits(a) & (U)mask) | (bits(b) & ~(U)mask)); }

// std::min, std::max and std::clamp exactly, NaN cases included (they are comparisons and picks).
inline F min(F a, F b) { return select(b < a, b, a); }
inline F max(F a, F b) { return select(a < b, b, a); }
inline F clamp(F v, F lo, F hi) { return select(v < lo, lo, select(hi < v, hi, v)); }
inline F abs(F x) { return floats(bits(x) & 0x7fffffffu); }

// Correctly rounded, as std::sqrt is.
inline F sqrt(F x) {
#if HASHIRE_LANES == 8
  return (F)_mm256_sqrt_ps((__m256)x);
#else
  return (F)_mm_sqrt_ps((__m128)x);
#endif
}

inline int signMask(I mask) {
#if HASHIRE_LANES == 8
  return _mm256_movemask_ps((__m256)mask);
#else
  return _mm_movemask_ps((__m128)mask);
#endif
}
inline bool any(I mask) { return signMask(mask) != 0; }
inline bool all(I mask) { return signMask(mask) == (1 << kLanes) - 1; }

// roundToNearest (shading.h) for |x| < 2^22, where it is the add and take away of 1.5·2^23; the
// callers' values are in range by construction (fractions of a turn) or checked first.
inline F roundSmall(F x) {
  constexpr float kMagic = 0x1.8p23f;
  return (x + kMagic) - kMagic;
}
inline F floorSmall(F x) {  // floorExact
  const F r = roundSmall(x);
  return select(r > x, r - 1.0f, r);
}

// sinCosTurn (shading.h) for u in [0, 1): the same reduction, polynomials and sign flips.
inline void sinCosTurn(F u, F& sine, F& cosine) {
  constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
  const F x = u - roundSmall(u);
  const F quadrant = roundSmall(4.0f * x);
  const F a = kTwoPi * (x - 0.25f * quadrant);
  const F a2 = a * a;
  const F sn = a * (1.0f + a2 * (-1.0f / 6 + a2 * (1.0f / 120 + a2 * (-1.0f / 5040 + a2 * (1.0f / 362880)))));
  const F cs = 1.0f + a2 * (-0.5f + a2 * (1.0f / 24 + a2 * (-1.0f / 720 + a2 * (1.0f / 40320))));
  const U q = (U) __builtin_convertvector(quadrant, I) & 3u;
  const I odd = (q & 1u) != 0u;
  const U sinSign = (q >> 1) << 31, cosSign = ((q ^ (q >> 1)) & 1u) << 31;
  sine = floats(bits(select(odd, cs, sn)) ^ sinSign);
  cosine = floats(bits(select(odd, sn, cs)) ^ cosSign);
}

// Frame::toWorld (shading.h).
inline V3 toWorld(const glm::vec3& t, const glm::vec3& b, const glm::vec3& n, const V3& v) {
  return {t.x * v.x + b.x * v.y + n.x * v.z, t.y * v.x + b.y * v.y + n.y * v.z, t.z * v.x + b.z * v.y + n.z * v.z};
}

// The sampler's integer hashing (sampler.h). With SSSE3 a byte permutation is one instruction, and
// so is reversing the bits of every nibble by table.
inline U reverseBits(U x) {
#if defined(__SSSE3__)
#if HASHIRE_LANES == 8
  const __m256i nibbles =
      _mm256_setr_epi8(0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15, 0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15);
  const __m256i swap = _mm256_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12, 3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12);
  const __m256i low = _mm256_set1_epi8(0x0f);
  const __m256i v = (__m256i)x;
  const __m256i r = _mm256_or_si256(_mm256_slli_epi16(_mm256_shuffle_epi8(nibbles, _mm256_and_si256(v, low)), 4),
                                    _mm256_shuffle_epi8(nibbles, _mm256_and_si256(_mm256_srli_epi16(v, 4), low)));
  return (U)_mm256_shuffle_epi8(r, swap);
#else
  const __m128i nibbles = _mm_setr_epi8(0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15);
  const __m128i swap = _mm_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12);
  const __m128i low = _mm_set1_epi8(0x0f);
  const __m128i v = (__m128i)x;
  const __m128i r = _mm_or_si128(_mm_slli_epi16(_mm_shuffle_epi8(nibbles, _mm_and_si128(v, low)), 4),
                                 _mm_shuffle_epi8(nibbles, _mm_and_si128(_mm_srli_epi16(v, 4), low)));
  return (U)_mm_shuffle_epi8(r, swap);
#endif
#else
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  return (x << 24) | ((x & 0xff00u) << 8) | ((x >> 8) & 0xff00u) | (x >> 24);
#endif
}
inline U laineKarras(U x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}
// reversedSobolDimension1 of indices with no bit above `mask`'s, column by column without a branch.
inline U reversedSobolDimension1(U i, std::uint32_t mask) {
  U r = splat(0u);
  for (std::uint32_t k = 0; k < 32 && (mask >> k) != 0; ++k) r ^= (0u - ((i >> k) & 1u)) & kReversedSobol.byte[k / 8][1u << (k % 8)];
  return r;
}
inline F toUnitFloat(U x) { return __builtin_convertvector((I)(x >> 8), F) * 0x1p-24f; }

// PixelSampler::get2D of the samples whose bit-reversed indices are `reversedIndex`.
inline void get2D(const PixelSampler& sampler, U reversedIndex, std::uint32_t pair, F& x, F& y) {
  const PixelSampler::Seeds& s = sampler.seeds(pair);
  const U i = reverseBits(laineKarras(reversedIndex, s.shuffle)) & sampler.indexMask();
  x = toUnitFloat(reverseBits(laineKarras(i, s.x)));
  y = toUnitFloat(reverseBits(laineKarras(reversedSobolDimension1(i, sampler.indexMask()), s.y)));
}

// Bounds::mayHit (traceable_scene.h): for rays of any directions, and for parallel ones given
// slabInverse of their direction.
inline I mayHit(const glm::vec3& boxLo, const glm::vec3& boxHi, const V3& origin, const V3& direction) {
  F tmin = splat(0.0f), tmax = splat(1e30f);
  const float lo[3] = {boxLo.x, boxLo.y, boxLo.z}, hi[3] = {boxHi.x, boxHi.y, boxHi.z};
  const F* o[3] = {&origin.x, &origin.y, &origin.z};
  const F* d[3] = {&direction.x, &direction.y, &direction.z};
  for (int a = 0; a < 3; ++a) {
    const F tiny = floats(bits(splat(1e-30f)) | (bits(*d[a]) & 0x80000000u));  // copysign
    const F inv = 1.0f / select(abs(*d[a]) < 1e-30f, tiny, *d[a]);
    const F t0 = (lo[a] - *o[a]) * inv, t1 = (hi[a] - *o[a]) * inv;
    tmin = max(tmin, min(t0, t1));
    tmax = min(tmax, max(t0, t1));
  }
  return ~(tmax < tmin);
}
inline I mayHitParallel(const glm::vec3& boxLo, const glm::vec3& boxHi, const V3& origin, const glm::vec3& inverseDirection) {
  F tmin = splat(0.0f), tmax = splat(1e30f);
  const float lo[3] = {boxLo.x, boxLo.y, boxLo.z}, hi[3] = {boxHi.x, boxHi.y, boxHi.z};
  const float inv[3] = {inverseDirection.x, inverseDirection.y, inverseDirection.z};
  const F* o[3] = {&origin.x, &origin.y, &origin.z};
  for (int a = 0; a < 3; ++a) {
    const F t0 = (lo[a] - *o[a]) * inv[a], t1 = (hi[a] - *o[a]) * inv[a];
    tmin = max(tmin, min(t0, t1));
    tmax = min(tmax, max(t0, t1));
  }
  return ~(tmax < tmin);
}
