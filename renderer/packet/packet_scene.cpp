#include "renderer/packet/packet_scene.h"

#include "renderer/render_frame.h"

namespace hashire::render {

std::optional<PacketScene> makePacketScene(const TraceableScene& scene, const Integrator& integrator, const OrthographicCamera& camera,
                                           bool motionBlur, const CameraSilhouette& silhouette, int width) {
  const TraceOptions& options = scene.options();
  if (!options.analyticGround || !options.cullByBounds || !scene.groundEnabled() || !(camera.forward().y < 0.0f)) return std::nullopt;
  PacketScene p;
  p.scene = &scene;
  p.integrator = &integrator;
  p.planeOrigin = camera.planeOrigin();
  p.right = camera.right();
  p.up = camera.up();
  p.forward = camera.forward();
  p.inverseForward = {slabInverse(p.forward.x), slabInverse(p.forward.y), slabInverse(p.forward.z)};
  p.viewWidth = camera.viewWidth();
  p.viewHeight = camera.viewHeight();
  p.invWidth = camera.invWidth();
  p.invHeight = camera.invHeight();
  p.motionBlur = motionBlur;
  p.boxLo = scene.bodyBounds().lo;
  p.boxHi = scene.bodyBounds().hi;
  p.silhouette = silhouette.pixels();
  p.width = width;
  p.groundAlbedo = integrator.albedo().ground();
  p.checkerAlbedo = integrator.albedo().checker();
  p.cellsPerMetre = integrator.albedo().cellsPerMetre();
  const Sunlight& sun = integrator.sun();
  p.sun = sun.enabled();
  p.sunT = sun.frame().t, p.sunB = sun.frame().b, p.sunN = sun.frame().n;
  p.sunCosMax = sun.cosMax();
  p.irradiance = sun.irradiance();
  p.zenith = integrator.sky().zenith();
  p.horizon = integrator.sky().horizon();
  const Frame ground(glm::vec3(0.0f, 1.0f, 0.0f));  // the Frame trace makes about the ground's normal
  p.groundT = ground.t, p.groundB = ground.b, p.groundN = ground.n;
  p.bounces = integrator.bounces();
  return p;
}

namespace {
bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
}  // namespace

bool packetsSupported(Packets packets) { return packets != Packets::kAvx2 || cpuHasAvx2(); }

int tracePackets(Packets packets, const PacketScene& scene, const PixelSampler& sampler, int px, int py, std::uint32_t first, int count,
                 PathSample* samples, glm::vec2* offsets, RayCounts& counts) {
  int done = 0;
  if (packets == Packets::kOff) return 0;
  if ((packets == Packets::kAvx2 || packets == Packets::kFastest) && cpuHasAvx2())  // never AVX2 on a CPU without it
    done = avx2::tracePackets(scene, sampler, px, py, first, count, samples, offsets, counts);
  // What is left over from eight-lane packets, in four.
  return done +
         sse2::tracePackets(scene, sampler, px, py, first + static_cast<std::uint32_t>(done), count - done, samples + done, offsets + done, counts);
}

void SampleTracer::trace(const PixelSampler& sampler, int px, int py, std::uint32_t first, int count, PathSample* samples, glm::vec2* offsets,
                         RayCounts& counts) const {
  const int packed = packets ? tracePackets(build, *packets, sampler, px, py, first, count, samples, offsets, counts) : 0;
  for (int i = packed; i < count; ++i) {
    const std::uint32_t index = first + static_cast<std::uint32_t>(i);
    const CameraSample c = cameraSample(camera, sampler, index, px, py, motionBlur);
    samples[i] = integrator.trace(c.ray, sampler, index, counts);
    offsets[i] = c.offset;
  }
}

}  // namespace hashire::render
