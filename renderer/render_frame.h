#pragma once
// Renders one frame: tiles in parallel (oneTBB), every pixel from its own counter-based samples, so the
// result is bit-identical for any thread count and tile order.

#include <atomic>

#include "geometry/scene_description.h"
#include "renderer/camera.h"
#include "renderer/film.h"
#include "renderer/integrator.h"
#include "renderer/render_settings.h"
#include "renderer/sampler.h"
#include "renderer/traceable_scene.h"

namespace hashire::render {

// The reconstruction filter: a Gaussian of σ = 0.5 px truncated at 1.5 px, importance-sampled (each
// sample lands where the filter puts weight, with weight 1), so pixels never share samples.
constexpr float kFilterSigma = 0.5f;
constexpr float kFilterRadius = 1.5f;
constexpr float kFilterTail = 1.0f - 0.011108996538242306f;  // 1 − exp(−R²/2σ²): the share of the Gaussian within R = 3σ
glm::vec2 sampleFilterOffset(glm::vec2 u);
inline glm::vec2 pixelCentre(int px, int py) { return {static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f}; }

// Sample `index` of pixel (px, py), as fixed and adaptive sampling both take it: where the filter
// puts it from the pixel's centre, and its camera ray (at its shutter time when there is blur).
struct CameraSample {
  glm::vec2 offset;
  Ray ray;
};
inline CameraSample cameraSample(const OrthographicCamera& camera, const PixelSampler& sampler, std::uint32_t index, int px, int py,
                                 bool motionBlur) {
  const glm::vec2 offset = sampleFilterOffset(sampler.get2D(index, dims::kPixel));
  Ray ray = camera.generate(pixelCentre(px, py) + offset);
  if (motionBlur) ray.time = sampler.get2D(index, dims::kTime).x;
  return {offset, ray};
}

// Samples are traced kSampleBatch at a time into a pixel's own arrays (on the stack), then added up.
constexpr int kSampleBatch = 32;

// The camera for a description and resolution, its ray-start plane clear of everything in `bounds`.
OrthographicCamera makeCamera(const ObliqueOrthographicCamera& desc, int width, int height, const Bounds& bounds);

struct FrameResult {
  Film film;
  OrthographicCamera camera;
  RayCounts rays;
  double seconds = 0.0;
  bool cancelled = false;  // `cancel` was raised: the film is incomplete and must not be written
};

// `cancel`, when given, is polled once per tile, so that an interrupted sequence (SIGINT) stops
// within a tile's time rather than a frame's.
// `recycled`, when it has the frame's size, is the film rendered into (every value of it is
// overwritten): a sequence hands back the film of a frame already written instead of allocating a
// new one. A fresh film is 48 bytes a pixel of new pages, and faulting them in was serial work
// before the tiles started (0.12 s at 1280x720 on the development VM): it is now left unzeroed
// (Film::toBeOverwritten), so that the tiles fault in their own pages, on every core.
FrameResult renderFrame(const TraceableScene& scene, const SceneDescription& desc, const RenderSettings& settings,
                        const std::atomic<bool>* cancel = nullptr, Film recycled = {});

}  // namespace hashire::render
