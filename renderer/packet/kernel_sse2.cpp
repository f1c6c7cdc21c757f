// The packet kernel in SSE2, four lanes: every x86-64 CPU runs it (packet_scene.h).

#include <cmath>
#include <cstdint>
#include <numbers>

#include <emmintrin.h>

#include "renderer/packet/packet_scene.h"
#include "renderer/render_frame.h"

namespace hashire::render::sse2 {
#define HASHIRE_LANES 4
#include "renderer/packet/lanes.inl"
// (after the lanes it is written in)
#include "renderer/packet/kernel.inl"
#undef HASHIRE_LANES
}  // namespace hashire::render::sse2
