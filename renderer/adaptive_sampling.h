#pragma once
// Adaptive sampling (RenderSettings::noiseThreshold > 0; docs/renderer.md, "Adaptive sampling").
//
// The frame is sampled in passes. The first gives every pixel a round of kAdaptiveFirstRound
// samples; each later pass doubles the samples of every pixel that is not yet below the threshold,
// or has a neighbour (3x3) that is not, up to `spp`. Doubling keeps each pixel's samples a
// power-of-two prefix of its own shuffled Sobol' sequence, so well stratified. The neighbourhood is
// Cycles' answer to a pixel whose first round happened to miss something rare (a bounce meeting a
// thin limb) and so shows no variance at all: its neighbours have seen it.
//
// Determinism: a pixel's samples are its own counter-based ones, whichever pass takes them; what a
// pass does to a pixel depends only on flags written by the pass before (two buffers), and a pass
// ends for every tile before the next starts. So the image does not depend on threads or tiles.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "renderer/camera.h"
#include "renderer/film.h"
#include "renderer/integrator.h"
#include "renderer/open_ground.h"
#include "renderer/packet/packet_scene.h"
#include "renderer/pixel_accumulator.h"
#include "renderer/render_settings.h"

namespace hashire::render {

// The first round: enough samples that a zero variance is likely a flat pixel.
constexpr int kAdaptiveFirstRound = 16;

// The error is estimated from the means of this many equal blocks of a pixel's samples: each block
// is an aligned run of the shuffled Sobol' sequence, so itself a stratified point set, and the
// blocks' spread shows the error that stratified sampling makes (for the smooth parts of an image
// far below what the per-sample variance over n would say). Eight blocks: 7 degrees of freedom.
constexpr int kErrorBlocks = 8;

// The estimated relative error of a pixel's mean from its blocks' mean luminances: the standard
// error of their mean over sqrt(mean² + 0.01), the per-pixel term of the relative MSE that
// `hashire bench --quality` measures (renderer/quality_benchmark.h). `mean` is the pixel's luminance.
double relativeError(const float (&blockMeans)[kErrorBlocks], double mean);

struct AdaptiveJob {
  const SampleTracer& tracer;  // camera, integrator, packets
  const RenderSettings& settings;
  const OpenGround* ground;  // the control variate (open_ground.h), or null
};

class AdaptiveFrame {
 public:
  AdaptiveFrame(const AdaptiveJob& job, Film& film);

  // This pass's work for one pixel, writing its film record whenever it takes samples. Any pixel
  // may run on any thread, in any order, within a pass.
  void samplePixel(int px, int py, RayCounts& counts);
  // Ends a pass; false when no pixel needs another.
  bool nextPass();

  static constexpr std::uint64_t bytesPerPixel();

 private:
  // Everything a pixel carries from pass to pass (about 116 bytes).
  struct PixelState {
    PixelAccumulator acc;
    float blocks[kErrorBlocks];          // luminance sums of the blocks of the samples so far
    glm::vec3 baseRadiance, baseAlbedo;  // the open ground's expectation, with the control variate
    int taken;
    bool controlVariate;
  };
  // Raw storage, so that the states' pages are first touched by the pass that fills them, in
  // parallel, not by a serial constructor (as renderFrame's recycled film avoids).
  struct alignas(PixelState) StateStorage {
    unsigned char bytes[sizeof(PixelState)];
  };

  void startPixel(PixelState& state, int px, int py) const;
  void sampleUpTo(PixelState& state, int px, int py, int target, RayCounts& counts) const;
  bool needsMore(const PixelState& state) const;
  bool neighbourhoodNeedsMore(int px, int py) const;
  void write(const PixelState& state, float* out) const;

  const AdaptiveJob& job_;
  Film& film_;
  int width_, height_;
  int pass_ = 0;
  std::unique_ptr<StateStorage[]> states_;
  // Per pixel, whether it needs more samples: written by this pass into one buffer, read from the
  // other (the pass before's).
  std::vector<std::uint8_t> needsMore_[2];
  std::atomic<bool> anyNeedsMore_{false};
};

// The state and the two flags.
constexpr std::uint64_t AdaptiveFrame::bytesPerPixel() { return sizeof(PixelState) + 2; }

}  // namespace hashire::render
