#pragma once
// How one frame is rendered (not what: that is the SceneDescription), with its documented limits.

#include <cstdint>

namespace hashire::render {

enum class Packets { kOff, kSse2, kAvx2, kFastest };

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int spp = 16;             // samples per pixel; powers of two stratify best
  int bounces = 1;          // diffuse bounces after the first hit; the sun is sampled at every vertex
  int threads = 0;          // 0 = every core; the image does not depend on it
  std::uint32_t frame = 0;  // decorrelates noise between frames of a sequence
  std::uint64_t seed = 0;
  // Adaptive sampling (docs/renderer.md): 0 = off, every pixel takes `spp` samples. Otherwise `spp` is
  // the most a pixel takes, and it stops once its estimated relative error is below this.
  double noiseThreshold = 0.0;
  bool adaptive() const { return noiseThreshold > 0.0; }
  // With adaptive sampling, the open ground's known answer as a control variate (renderer/open_ground.h);
  // not a command-line option: `hashire bench --quality` turns it off to measure what it buys.
  bool openGroundModel = true;
  // Several samples at a time through the SIMD packet tracer where it applies (packet/packet_scene.h),
  // in the widest instruction set the CPU has; the image is the same to the bit whichever is used
  // (PacketTrace.*). Chosen only to measure them (`hashire bench`) and to test that.
  Packets packets = Packets::kFastest;
};

// Limits (docs/renderer.md). The memory one is what the film and the output conversion need, so a
// typo like 192000 is refused with an estimate before any allocation.
struct RenderLimits {
  static constexpr int kMaxSide = 16384;
  static constexpr int kMaxSpp = 65536;
  static constexpr int kMaxBounces = 64;
  static constexpr int kMaxThreads = 1024;
  static constexpr std::uint64_t kMaxImageBytes = 4'000'000'000ULL;
  // Camera samples in one frame: 1e11 is 1080p at 48000 spp, about 4 hours on two cores.
  static constexpr double kMaxFrameSamples = 1e11;
  static constexpr double kNominalSamplesPerSecond = 7.0e6;  // the bench frame on 2 cores, for estimates (about 7.4 M)
};

// Film plus the largest output buffer (the same size again), in bytes; with adaptive sampling, plus
// what each pixel carries between passes (AdaptiveFrame).
std::uint64_t estimateImageBytes(int width, int height, bool adaptive = false);

// Throws UserError naming the setting when a value is outside its limit.
void validate(const RenderSettings& settings);

}  // namespace hashire::render
