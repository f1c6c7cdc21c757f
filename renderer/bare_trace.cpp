#include "renderer/bare_trace.h"

#include <atomic>
#include <chrono>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/render_frame.h"

namespace hashire::render {

namespace {

// Random numbers from a hash of (pixel, frame, seed) and (sample, pair of dimensions): one mix per
// 2D sample, no stratification.
class HashSampler {
 public:
  HashSampler(std::uint32_t px, std::uint32_t py, std::uint32_t frame, std::uint64_t seed, int /*spp*/, int /*bounces*/)
      : key_(hashKey(hashKey(seed, frame), (std::uint64_t{py} << 32) | px)) {}
  glm::vec2 get2D(std::uint32_t sampleIndex, std::uint32_t pair) const {
    const std::uint64_t h = mix64(key_ + ((std::uint64_t{sampleIndex} << 8) | pair) * 0x9e3779b97f4a7c15ULL);
    return {toUnitFloat(static_cast<std::uint32_t>(h)), toUnitFloat(static_cast<std::uint32_t>(h >> 32))};
  }

 private:
  std::uint64_t key_;
};

template <typename Sampler>
FloorResult traceWith(const EmbreeDevice& device, const SceneDescription& desc, const RenderSettings& settings) {
  validate(settings);
  const TraceableScene scene(device, desc, TraceOptions{.analyticGround = false, .cullByBounds = false});
  const OrthographicCamera camera = makeCamera(desc.camera, settings.width, settings.height, scene.bodyBounds());
  const Sunlight sun(desc.sun);
  std::atomic<std::uint64_t> camera_rays{0}, shadow_rays{0}, bounce_rays{0};

  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range2d<int>(0, settings.height, 16, 0, settings.width, 16), [&](const tbb::blocked_range2d<int>& tile) {
      RayCounts local;
      for (int py = tile.rows().begin(); py < tile.rows().end(); ++py)
        for (int px = tile.cols().begin(); px < tile.cols().end(); ++px) {
          const Sampler sampler(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), settings.frame, settings.seed, settings.spp,
                                settings.bounces);
          for (int s = 0; s < settings.spp; ++s) {
            const auto index = static_cast<std::uint32_t>(s);
            const glm::vec2 film = pixelCentre(px, py) + sampleFilterOffset(sampler.get2D(index, dims::kPixel));
            SurfaceHit hit;
            ++local.camera;
            bool alive = scene.intersectEmbree(camera.generate(film), hit);
            for (std::uint32_t vertex = 0; alive; ++vertex) {
              const glm::vec3 origin = offsetFromSurface(hit.position, hit.normal);
              const glm::vec3 toSun = sun.sampleDirection(sampler.get2D(index, dims::sun(vertex)));
              if (glm::dot(toSun, hit.normal) > 0.0f) {
                ++local.shadow;
                (void)scene.occludedEmbree(Ray{origin, toSun});
              }
              if (vertex == static_cast<std::uint32_t>(settings.bounces)) break;
              const glm::vec3 wi = sampleCosineHemisphere(Frame(hit.normal), sampler.get2D(index, dims::bounce(vertex)));
              ++local.bounce;
              alive = scene.intersectEmbree(Ray{origin, wi}, hit);
            }
          }
        }
      camera_rays += local.camera;
      shadow_rays += local.shadow;
      bounce_rays += local.bounce;
    });
  });
  FloorResult result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.rays = RayCounts{camera_rays.load(), shadow_rays.load(), bounce_rays.load()};
  return result;
}

}  // namespace

FloorResult traceFloor(const EmbreeDevice& device, const SceneDescription& desc, const RenderSettings& settings, FloorRandom random) {
  return random == FloorRandom::kHash ? traceWith<HashSampler>(device, desc, settings) : traceWith<PixelSampler>(device, desc, settings);
}

}  // namespace hashire::render
