#include "renderer/render_frame.h"

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/adaptive_sampling.h"
#include "renderer/open_ground.h"
#include "renderer/packet/packet_scene.h"
#include "renderer/pixel_accumulator.h"

namespace hashire::render {

glm::vec2 sampleFilterOffset(glm::vec2 u) {
  // Radial inverse CDF of the 2D Gaussian restricted to r ≤ R (Box–Muller with the tail cut off).
  const float r = kFilterSigma * std::sqrt(-2.0f * std::log(1.0f - u.x * kFilterTail));
  const glm::vec2 sc = sinCosTurn(u.y);
  return {r * sc.y, r * sc.x};
}

OrthographicCamera makeCamera(const ObliqueOrthographicCamera& desc, int width, int height, const Bounds& bounds) {
  const OrthographicCamera probe(desc, width, height, 0.0f);
  float distance = 10.0f;  // at least this far, so that Z is comparable between frames of a walk
  if (!bounds.empty()) {
    const glm::vec3 back = -probe.forward();
    const glm::vec3 target(desc.target);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1) ? bounds.hi.x : bounds.lo.x, (corner & 2) ? bounds.hi.y : bounds.lo.y, (corner & 4) ? bounds.hi.z : bounds.lo.z);
      distance = std::max(distance, glm::dot(p - target, back) + 1.0f);
    }
  }
  // Every ray must start above the ground, or the ground is missed where the view is tall (a
  // fixed camera framing a long path): the lowest samples start half the view, plus the filter's
  // reach below the bottom row (3σ, under 4 pixels), below the plane's centre.
  if (const double el = glm::radians(desc.elevation_deg); el > 0.0) {
    const double below = desc.view_height * (0.5 + 4.0 / height);
    distance = std::max(distance, static_cast<float>((below * std::cos(el) - desc.target.y) / std::sin(el)) + 1.0f);
  }
  return OrthographicCamera(desc, width, height, distance);
}

namespace {

void renderPixel(const SampleTracer& tracer, const RenderSettings& settings, int px, int py, float* out, RayCounts& counts) {
  const PixelSampler sampler(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), settings.frame, settings.seed, settings.spp,
                             settings.bounces);
  PixelAccumulator acc;
  PathSample samples[kSampleBatch];
  glm::vec2 offsets[kSampleBatch];
  for (int base = 0; base < settings.spp; base += kSampleBatch) {
    const int count = std::min(kSampleBatch, settings.spp - base);
    tracer.trace(sampler, px, py, static_cast<std::uint32_t>(base), count, samples, offsets, counts);
    for (int i = 0; i < count; ++i) acc.add(samples[i], offsets[i]);
  }
  acc.write(out, settings.spp);
}

}  // namespace

FrameResult renderFrame(const TraceableScene& scene, const SceneDescription& desc, const RenderSettings& settings, const std::atomic<bool>* cancel,
                        Film recycled) {
  validate(settings);
  const auto start = std::chrono::steady_clock::now();
  const bool reusable = recycled.width() == settings.width && recycled.height() == settings.height;
  FrameResult result{reusable ? std::move(recycled) : Film::toBeOverwritten(settings.width, settings.height),
                     makeCamera(desc.camera, settings.width, settings.height, scene.bodyBounds()),
                     {},
                     0.0};
  const Integrator integrator(scene, desc, settings.bounces);
  const bool motionBlur = scene.timeSteps() > 1;
  std::mutex countsMutex;
  constexpr int kTile = 16;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  // Runs `pixel(x, y, counts)` over the frame, tiles in parallel.
  auto eachPixel = [&](auto&& pixel) {
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range2d<int>(0, settings.height, kTile, 0, settings.width, kTile), [&](const tbb::blocked_range2d<int>& tile) {
        if (cancel && cancel->load(std::memory_order_relaxed)) return;
        RayCounts local;
        for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
          for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) pixel(x, y, local);
        std::lock_guard lock(countsMutex);
        result.rays += local;
      });
    });
  };
  std::optional<CameraSilhouette> silhouette;
  std::optional<PacketScene> packets;
  if (settings.packets != Packets::kOff) {
    silhouette.emplace(scene.bodyParts(), result.camera, settings.width, settings.height);
    packets = makePacketScene(scene, integrator, result.camera, motionBlur, *silhouette, settings.width);
  }
  const SampleTracer tracer{integrator, result.camera, motionBlur, packets ? &*packets : nullptr, settings.packets};
  if (!settings.adaptive()) {
    eachPixel([&](int x, int y, RayCounts& counts) { renderPixel(tracer, settings, x, y, result.film.pixel(x, y), counts); });
  } else {
    std::optional<OpenGround> ground;
    if (settings.openGroundModel)
      ground = OpenGround::make(desc, result.camera, scene.bodyBounds(), settings.width, settings.height, settings.bounces);
    const AdaptiveJob job{tracer, settings, ground ? &*ground : nullptr};
    AdaptiveFrame frame(job, result.film);
    do {
      eachPixel([&](int x, int y, RayCounts& counts) { frame.samplePixel(x, y, counts); });
    } while (frame.nextPass() && !(cancel && cancel->load()));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cancelled = cancel && cancel->load();
  return result;
}

}  // namespace hashire::render
