// The packet kernel in AVX2, eight lanes, with a 32-bit multiply and a byte shuffle (packet_scene.h).
// Built with -mavx2 and without -mfma (renderer/CMakeLists.txt), so that no multiply-add is fused and
// the bits are the SSE2 kernel's; called only when the CPU has AVX2.

#if !defined(__AVX2__) || defined(__FMA__)
#error "kernel_avx2.cpp is built with -mavx2 and without -mfma"
#endif

#include <cmath>
#include <cstdint>
#include <numbers>

#include <immintrin.h>

#include "renderer/packet/packet_scene.h"
#include "renderer/render_frame.h"

namespace hashire::render::avx2 {
#define HASHIRE_LANES 8
#include "renderer/packet/lanes.inl"
// (after the lanes it is written in)
#include "renderer/packet/kernel.inl"
#undef HASHIRE_LANES
}  // namespace hashire::render::avx2
