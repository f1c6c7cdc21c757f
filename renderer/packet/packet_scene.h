#pragma once
// The SIMD packet tracer: a pixel's camera samples traced several at a time in the lanes of a vector
// register, along the path nearly every sample of a frame takes (the camera ray comes down on the
// open ground, the sun is sampled there, the bounce escapes to the sky), with the same bits as
// cameraSample + Integrator::trace give one by one (PacketTrace.* tests). A lane that leaves that
// path goes on alone through the Integrator's own code.
//
// Two builds of one kernel (kernel.inl): SSE2, which every x86-64 CPU has, four lanes; and AVX2,
// eight lanes with a 32-bit multiply and a byte shuffle, chosen when the CPU has it. Both are exact
// IEEE arithmetic without fused multiply-adds, so the instruction set changes the speed, never a bit.

#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/camera.h"
#include "renderer/camera_silhouette.h"
#include "renderer/integrator.h"
#include "renderer/render_settings.h"

namespace hashire::render {

// What the kernel needs of a frame, as plain numbers, gathered once per frame.
struct PacketScene {
  const TraceableScene* scene = nullptr;
  const Integrator* integrator = nullptr;
  // OrthographicCamera::generate's numbers; every ray has the direction `forward`.
  glm::vec3 planeOrigin, right, up, forward, inverseForward;  // inverseForward: slabInverse of each component
  float viewWidth = 0, viewHeight = 0, invWidth = 0, invHeight = 0;
  bool motionBlur = false;
  glm::vec3 boxLo, boxHi;  // TraceableScene::bodyBounds
  // CameraSilhouette::pixels, a byte a pixel, `width` to a row: where a camera ray may meet a body.
  const std::uint8_t* silhouette = nullptr;
  int width = 0;
  // SurfaceAlbedo's ground, Sunlight, Skylight, and the Frame about the ground's normal.
  glm::vec3 groundAlbedo, checkerAlbedo;
  float cellsPerMetre = 0;
  bool sun = false;
  glm::vec3 sunT, sunB, sunN, irradiance;
  float sunCosMax = 1;
  glm::vec3 zenith, horizon;
  glm::vec3 groundT, groundB, groundN;
  int bounces = 0;
};

// The packet scene of a frame, or nothing when the packet path does not apply: the ground is not
// the analytic one, the box does not cull, or the camera does not look down.
// `silhouette` is the frame's, kept alive by the caller (camera_silhouette.h).
std::optional<PacketScene> makePacketScene(const TraceableScene& scene, const Integrator& integrator, const OrthographicCamera& camera,
                                           bool motionBlur, const CameraSilhouette& silhouette, int width);

// Whether `packets` runs as asked on this CPU (kFastest and kSse2 always do; kAvx2 needs AVX2, and
// without it runs the SSE2 build).
bool packetsSupported(Packets packets);

// Samples first..first+count−1 of pixel (px, py) in packets, as many as whole packets hold: each
// one's PathSample and filter offset in samples[i], offsets[i] (i from 0), its rays in `counts`.
// Returns how many it did; the caller traces the rest alone.
int tracePackets(Packets packets, const PacketScene& scene, const PixelSampler& sampler, int px, int py, std::uint32_t first, int count,
                 PathSample* samples, glm::vec2* offsets, RayCounts& counts);

// A pixel's samples as fixed and adaptive sampling take them: in packets where they apply, the
// rest alone (cameraSample + Integrator::trace), the same bits either way.
struct SampleTracer {
  const Integrator& integrator;
  const OrthographicCamera& camera;
  bool motionBlur = false;
  const PacketScene* packets = nullptr;  // null: every sample alone
  Packets build = Packets::kFastest;
  // Samples first..first+count−1 of pixel (px, py): each PathSample and filter offset at i − first.
  void trace(const PixelSampler& sampler, int px, int py, std::uint32_t first, int count, PathSample* samples, glm::vec2* offsets,
             RayCounts& counts) const;
};

// The two builds (kernel_sse2.cpp, kernel_avx2.cpp).
namespace sse2 {
int tracePackets(const PacketScene&, const PixelSampler&, int px, int py, std::uint32_t first, int count, PathSample*, glm::vec2*, RayCounts&);
}
namespace avx2 {
int tracePackets(const PacketScene&, const PixelSampler&, int px, int py, std::uint32_t first, int count, PathSample*, glm::vec2*, RayCounts&);
}

}  // namespace hashire::render
