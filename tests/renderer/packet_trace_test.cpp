// The SIMD packet tracer is an optimisation, not a second renderer: every lane must carry the bits the
// scalar code gives, function by function (Simd.*, the SSE2 build of packet/lanes.inl) and path by
// path, frame by frame, in every build the CPU runs (PacketTrace.*).

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include <emmintrin.h>
#include <gtest/gtest.h>

#include "geometry/scene_json.h"
#include "renderer/packet/packet_scene.h"
#include "renderer/render_frame.h"
#include "test_scenes.h"

namespace hashire::render {

// The lane functions, built here as kernel_sse2.cpp builds them.
namespace lanes4 {
#define HASHIRE_LANES 4
#include "renderer/packet/lanes.inl"
#undef HASHIRE_LANES
}  // namespace lanes4

namespace {

using lanes4::F;
using lanes4::U;
using F4 = lanes4::F;

std::uint32_t bitsOf(float x) { return std::bit_cast<std::uint32_t>(x); }

// Floats in [0, 1) as the sampler makes them (multiples of 2^-24), every 97th of them and the ends.
std::vector<float> unitFloats() {
  std::vector<float> u;
  for (std::uint32_t i = 0; i < (1u << 24); i += 97) u.push_back(static_cast<float>(i) * 0x1p-24f);
  for (std::uint32_t i : {0u, 1u, (1u << 22) - 1, 1u << 22, (1u << 22) + 1, (1u << 23), (3u << 22), (1u << 24) - 1})
    u.push_back(static_cast<float>(i) * 0x1p-24f);
  return u;
}

// Runs `check(lanes, k)` over the inputs four at a time.
template <class Check>
void inLanes(const std::vector<float>& in, Check&& check) {
  for (std::size_t i = 0; i + 4 <= in.size(); i += 4) check(F4{in[i], in[i + 1], in[i + 2], in[i + 3]}, i);
}

TEST(Simd, SinCosTurnIsTheScalarOne) {
  const auto u = unitFloats();
  inLanes(u, [&](F4 lanes, std::size_t i) {
    F sine, cosine;
    lanes4::sinCosTurn(lanes, sine, cosine);
    for (int k = 0; k < 4; ++k) {
      const glm::vec2 s = sinCosTurn(u[i + k]);
      ASSERT_EQ(bitsOf(sine[k]), bitsOf(s.x)) << u[i + k];
      ASSERT_EQ(bitsOf(cosine[k]), bitsOf(s.y)) << u[i + k];
    }
  });
}

TEST(Simd, SamplerLanesAreGet2D) {
  for (int spp : {1, 3, 4, 16, 64, 1000, 70000})
    for (std::uint32_t px : {0u, 17u, 1279u}) {
      const PixelSampler sampler(px, 3, 7, 42, spp, 2);
      for (std::uint32_t pair = 0; pair < dims::count(2); ++pair)
        for (std::uint32_t first = 0; first < 64; first += 4) {
          F4 x, y;
          lanes4::get2D(sampler, lanes4::reverseBits(lanes4::laneIndices(first)), pair, x, y);
          for (std::uint32_t k = 0; k < 4; ++k) {
            const glm::vec2 s = sampler.get2D(first + k, pair);
            ASSERT_EQ(bitsOf(x[k]), bitsOf(s.x)) << "spp " << spp << " pair " << pair << " index " << first + k;
            ASSERT_EQ(bitsOf(y[k]), bitsOf(s.y)) << "spp " << spp << " pair " << pair << " index " << first + k;
          }
        }
    }
}

TEST(Simd, LightsAndFramesAreTheScalarOnes) {
  const auto u = unitFloats();
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  const Sunlight sun(scene.sun);
  const Frame frame(glm::normalize(glm::vec3(0.3f, -0.8f, 0.52f)));
  auto same = [](const lanes4::V3& v, int k, glm::vec3 s) {
    return bitsOf(v.x[k]) == bitsOf(s.x) && bitsOf(v.y[k]) == bitsOf(s.y) && bitsOf(v.z[k]) == bitsOf(s.z);
  };
  inLanes(u, [&](F a, std::size_t i) {
    // The second coordinate runs the other way, so that the pairs are not all on the diagonal.
    const F b{u[u.size() - 1 - i], u[u.size() - 2 - i], u[u.size() - 3 - i], u[u.size() - 4 - i]};
    F sine, cosine;
    lanes4::sinCosTurn(b, sine, cosine);
    const F cosSun = 1.0f - a * (1.0f - sun.cosMax());
    const F sinSun = lanes4::sqrt(lanes4::max(lanes4::splat(0.0f), 1.0f - cosSun * cosSun));
    const lanes4::V3 toSun = lanes4::toWorld(sun.frame().t, sun.frame().b, sun.frame().n, {sinSun * cosine, sinSun * sine, cosSun});
    const lanes4::V3 turned = lanes4::toWorld(frame.t, frame.b, frame.n, {a, b, a * b});
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(same(toSun, k, sun.sampleDirection({a[k], b[k]}))) << a[k] << ", " << b[k];
      ASSERT_TRUE(same(turned, k, frame.toWorld({a[k], b[k], a[k] * b[k]}))) << a[k] << ", " << b[k];
    }
  });
}

TEST(Simd, BoxTestIsTheScalarOne) {
  Bounds box;
  box.extend({-0.3f, 0.0f, -0.2f}, 0.1f);
  box.extend({0.4f, 1.8f, 0.3f}, 0.1f);
  std::uint64_t state = 1;
  auto next = [&] {
    state = mix64(state);
    return static_cast<float>(static_cast<std::int64_t>(state % 4001) - 2000) * 1e-3f;
  };
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  int hits = 0;
  for (int n = 0; n < 20000; ++n) {
    lanes4::V3 o, d;
    for (int k = 0; k < 4; ++k) {
      o.x[k] = next(), o.y[k] = next() + 1.0f, o.z[k] = next();
      d.x[k] = next(), d.y[k] = next(), d.z[k] = next();
      if (n % 7 == k) d.y[k] = 0.0f;  // an axis-parallel ray: the ±infinite slab
      if (n % 11 == k) d.x[k] = -0.0f;
      if (n == 5 && k == 2) d.z[k] = nan;  // kept, as mayHit keeps it
    }
    const lanes4::I lanes = lanes4::mayHit(box.lo, box.hi, o, d);
    const glm::vec3 shared(d.x[0], d.y[0], d.z[0]);  // and four parallel rays
    const lanes4::I parallel = lanes4::mayHitParallel(box.lo, box.hi, o, {slabInverse(shared.x), slabInverse(shared.y), slabInverse(shared.z)});
    for (int k = 0; k < 4; ++k) {
      const bool scalar = box.mayHit(Ray{{o.x[k], o.y[k], o.z[k]}, {d.x[k], d.y[k], d.z[k]}});
      ASSERT_EQ(lanes[k] != 0, scalar) << n << " lane " << k;
      ASSERT_EQ(parallel[k] != 0, box.mayHit(Ray{{o.x[k], o.y[k], o.z[k]}, shared})) << n << " lane " << k;
      hits += scalar;
    }
  }
  EXPECT_GT(hits, 1000);  // both answers were tested
  EXPECT_LT(hits, 79000);
}

void expectSameSample(const PathSample& a, const PathSample& b, const char* where) {
  ASSERT_EQ(std::memcmp(&a.radiance, &b.radiance, sizeof a.radiance), 0) << where;
  ASSERT_EQ(std::memcmp(&a.normal, &b.normal, sizeof a.normal), 0) << where;
  ASSERT_EQ(std::memcmp(&a.albedo, &b.albedo, sizeof a.albedo), 0) << where;
  ASSERT_EQ(bitsOf(a.depth), bitsOf(b.depth)) << where;
  ASSERT_EQ(a.object, b.object) << where;
  ASSERT_EQ(a.openGround, b.openGround) << where;
}

struct Variant {
  const char* name;
  int bounces = 1;
  bool sun = true;
  bool blur = false;
  glm::dvec3 target{0.2, 0.9, 0.0};
};

// Every lane of every packet of a small frame against cameraSample + trace, sample by sample, and
// the ray counts, for each build of the kernel the CPU runs.
void expectPacketsAreTrace(const Variant& v) {
  SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  if (!v.sun) scene.sun.irradiance = glm::dvec3(0.0);
  std::vector<SceneDescription> instants{scene};
  if (v.blur) {
    SceneDescription later = scene;
    for (auto& c : later.capsules) c.a.x += 0.2, c.b.x += 0.2;
    instants.push_back(later);
  }
  scene.camera.target = v.target;
  EmbreeDevice device;
  TraceableScene traceable(device, instants);
  const Integrator integrator(traceable, scene, v.bounces);
  const int width = 96, height = 54;
  const OrthographicCamera camera = makeCamera(scene.camera, width, height, traceable.bodyBounds());
  const CameraSilhouette silhouette(traceable.bodyParts(), camera, width, height);
  const std::optional<PacketScene> packetScene = makePacketScene(traceable, integrator, camera, v.blur, silhouette, width);
  ASSERT_TRUE(packetScene);
  for (const Packets packets : {Packets::kSse2, Packets::kAvx2}) {
    if (!packetsSupported(packets)) continue;  // no AVX2 here: the fastest is SSE2, tested
    // 12 samples: an eight-lane packet and a four-lane one in the AVX2 build, three in SSE2's.
    constexpr int spp = 12;
    RayCounts packetCounts, aloneCounts;
    int bodyLanes = 0, shadowedLanes = 0;
    for (int py = 0; py < height; ++py)
      for (int px = 0; px < width; ++px) {
        const PixelSampler sampler(px, py, 3, 9, spp, v.bounces);
        PathSample lanes[spp];
        glm::vec2 offsets[spp];
        ASSERT_EQ(tracePackets(packets, *packetScene, sampler, px, py, 0, spp, lanes, offsets, packetCounts), spp);
        for (std::uint32_t k = 0; k < spp; ++k) {
          const CameraSample alone = cameraSample(camera, sampler, k, px, py, v.blur);
          ASSERT_EQ(std::memcmp(&alone.offset, &offsets[k], sizeof(glm::vec2)), 0) << v.name;
          const PathSample s = integrator.trace(alone.ray, sampler, k, aloneCounts);
          expectSameSample(lanes[k], s, v.name);
          bodyLanes += s.object > 0;
          shadowedLanes += s.object == kGroundId && !s.openGround;
        }
      }
    EXPECT_EQ(packetCounts.camera, aloneCounts.camera) << v.name;
    EXPECT_EQ(packetCounts.shadow, aloneCounts.shadow) << v.name;
    EXPECT_EQ(packetCounts.bounce, aloneCounts.bounce) << v.name;
    // The frame tested both ways out of the packet's path, or the comparison proves little.
    if (v.target == Variant{}.target) {
      EXPECT_GT(bodyLanes, 100) << v.name;
      EXPECT_GT(shadowedLanes, 100) << v.name;
    }
  }
}

TEST(PacketTrace, EveryLaneIsTheSampleTracedAlone) {
  expectPacketsAreTrace({"bench"});
  expectPacketsAreTrace({"no bounce", 0});
  expectPacketsAreTrace({"three bounces", 3});
  expectPacketsAreTrace({"no sun", 1, false});
  expectPacketsAreTrace({"motion blur", 1, true, true});
  // Far from the origin: the lift off the ground grows with the coordinates, and past 2^22 checker
  // cells a lane goes to trace.
  expectPacketsAreTrace({"far away", 1, true, false, {3e4, 0.9, -2e4}});
  expectPacketsAreTrace({"beyond the checker", 1, true, false, {3e6, 0.9, 1e5}});
}

TEST(PacketTrace, FramesAreBitIdenticalWithAndWithoutPackets) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  // 6: a four-lane packet and two alone; 16 and 40: eight-lane packets (40 spans two of the
  // renderer's batches of samples).
  for (int spp : {4, 6, 16, 40}) {
    RenderSettings alone = testing::settings(160, 90, spp, 1, 2);
    alone.packets = Packets::kOff;
    const FrameResult reference = renderFrame(traceable, scene, alone);
    for (const Packets packets : {Packets::kSse2, Packets::kAvx2, Packets::kFastest}) {
      if (!packetsSupported(packets)) continue;
      RenderSettings with = alone;
      with.packets = packets;
      const FrameResult a = renderFrame(traceable, scene, with);
      ASSERT_EQ(a.film.data().size(), reference.film.data().size());
      EXPECT_EQ(0, std::memcmp(a.film.data().data(), reference.film.data().data(), a.film.data().size() * sizeof(float)))
          << spp << " spp, packets " << static_cast<int>(packets);
      EXPECT_EQ(a.rays.total(), reference.rays.total()) << spp << " spp";
    }
  }
}

// Adaptive sampling takes its passes' samples through the same packets.
TEST(PacketTrace, AdaptiveFramesAreBitIdenticalWithAndWithoutPackets) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  for (const bool controlVariate : {false, true}) {
    RenderSettings alone = testing::settings(160, 90, 128, 1, 2);
    alone.noiseThreshold = 0.02;
    alone.openGroundModel = controlVariate;
    alone.packets = Packets::kOff;
    RenderSettings with = alone;
    with.packets = Packets::kFastest;
    const FrameResult a = renderFrame(traceable, scene, with), b = renderFrame(traceable, scene, alone);
    EXPECT_EQ(0, std::memcmp(a.film.data().data(), b.film.data().data(), a.film.data().size() * sizeof(float))) << controlVariate;
    EXPECT_EQ(a.rays.total(), b.rays.total());
    // Some pixels stopped early and some went on: the passes were tested, not only the first.
    EXPECT_LT(a.rays.camera, 160u * 90u * 128u);
    EXPECT_GT(a.rays.camera, 160u * 90u * 16u);
  }
}

}  // namespace
}  // namespace hashire::render
