#include "renderer/exr_pixels.h"

#include <cstring>

#include <Imath/half.h>

#include "renderer/film.h"

#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace hashire::render {

// The layout below is the Film's channel order; a change there must change both loops.
static_assert(Film::kR == 0 && Film::kA == 3 && Film::kZ == 4 && Film::kNormal == 5 && Film::kAlbedo == 8 && Film::kId == 11 &&
              Film::kChannels == 12);

namespace {

inline void putHalf(unsigned char*& q, float v) {
  const Imath::half h(v);
  const unsigned short bits = h.bits();
  std::memcpy(q, &bits, 2);
  q += 2;
}

inline void putFloat(unsigned char*& q, float v) {
  std::memcpy(q, &v, 4);
  q += 4;
}

#if defined(__x86_64__)
// Per pixel: R G B A through one 4-wide conversion, Z copied, the six N/albedo values through two
// overlapping 4-wide conversions (5-8 and 7-10, which write halves 7 and 8 twice, identically), so
// that no load reads past the pixel's own 12 floats.
__attribute__((target("f16c,sse2"))) void packF16c(const float* p, std::size_t count, unsigned char* q) {
  constexpr int kRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  for (std::size_t i = 0; i < count; ++i, p += Film::kChannels, q += kExrPixelBytes) {
    _mm_storel_epi64(reinterpret_cast<__m128i*>(q), _mm_cvtps_ph(_mm_loadu_ps(p), kRound));
    std::memcpy(q + 8, p + Film::kZ, 4);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(q + 12), _mm_cvtps_ph(_mm_loadu_ps(p + 5), kRound));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(q + 16), _mm_cvtps_ph(_mm_loadu_ps(p + 7), kRound));
    std::memcpy(q + 24, p + Film::kId, 4);
  }
}
#endif

}  // namespace

void packExrPixelsPortable(const float* p, std::size_t count, unsigned char* q) {
  for (std::size_t i = 0; i < count; ++i, p += Film::kChannels) {
    for (int c = 0; c < 4; ++c) putHalf(q, p[c]);
    putFloat(q, p[Film::kZ]);
    for (int c = Film::kNormal; c < Film::kId; ++c) putHalf(q, p[c]);
    putFloat(q, p[Film::kId]);
  }
}

bool cpuHasF16c() {
#if defined(__x86_64__)
  // F16C is VEX-encoded: it needs the AVX register state enabled by the OS (OSXSAVE, and XCR0's SSE
  // and AVX bits), not just the CPUID bit. By hand, as clang 14's __builtin_cpu_supports has no
  // "f16c".
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return false;
  const bool osxsave = c & (1u << 27), avx = c & (1u << 28), f16c = c & (1u << 29);
  if (!(osxsave && avx && f16c)) return false;
  unsigned lo = 0, hi = 0;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (lo & 0x6u) == 0x6u;
#else
  return false;
#endif
}

void packExrPixels(const float* pixels, std::size_t count, unsigned char* out) {
#if defined(__x86_64__)
  static const bool hasF16c = cpuHasF16c();
  if (hasF16c) return packF16c(pixels, count, out);
#endif
  packExrPixelsPortable(pixels, count, out);
}

}  // namespace hashire::render
