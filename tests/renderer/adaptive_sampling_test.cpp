// Adaptive sampling (RenderSettings::noiseThreshold) and the open ground's known answer: the image is
// as deterministic as a fixed one, it is the fixed estimator when no pixel may stop, it spends fewer
// samples where the image is flat without losing the error it promises, and the filtered checker's
// closed form is the integral the samples estimate.

#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "geometry/scene_json.h"
#include "renderer/adaptive_sampling.h"
#include "renderer/filtered_checker.h"
#include "renderer/open_ground.h"
#include "renderer/quality_benchmark.h"
#include "renderer/render_frame.h"
#include "renderer/sampler.h"
#include "test_scenes.h"

namespace hashire::render {
namespace {

bool sameBits(const Film& a, const Film& b) {
  return a.data().size() == b.data().size() && std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)) == 0;
}

RenderSettings adaptiveSettings(int threads, double threshold = 0.03) {
  RenderSettings s = testing::settings(200, 120, 64, 1, threads);
  s.noiseThreshold = threshold;
  return s;
}

TEST(AdaptiveSampling, BitIdenticalWithOneOrTwoThreadsAndIntoARecycledFilm) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const FrameResult one = renderFrame(traceable, scene, adaptiveSettings(1));
  const FrameResult two = renderFrame(traceable, scene, adaptiveSettings(2));
  EXPECT_TRUE(sameBits(one.film, two.film));
  EXPECT_EQ(one.rays.camera, two.rays.camera);
  // Every channel is written (a sequence's recycled film is not cleared).
  Film stale(200, 120);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 200; ++x)
      for (int c = 0; c < Film::kChannels; ++c) stale.pixel(x, y)[c] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(sameBits(one.film, renderFrame(traceable, scene, adaptiveSettings(2), nullptr, std::move(stale)).film));
  // And it did adapt: fewer samples than 64 a pixel, more than the first round.
  const double meanSpp = static_cast<double>(one.rays.camera) / (200.0 * 120.0);
  EXPECT_LT(meanSpp, 48.0);
  EXPECT_GT(meanSpp, kAdaptiveFirstRound);
}

// Off, the image is the fixed render; on with a threshold no pixel can meet (and no model), every
// pixel takes all its samples and the adaptive loop must be the fixed estimator, bit for bit.
TEST(AdaptiveSampling, ThresholdZeroAndAnUnreachableThresholdGiveTheFixedImage) {
  // A gradient sky, so that no pixel is exactly flat (under the bench's constant sky, a shadowed
  // ground pixel is: every sample returns albedo · sky).
  SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  scene.sky.horizon = {0.8, 0.8, 0.7};
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  const RenderSettings fixedSettings = testing::settings(96, 64, 32, 1, 0);
  const FrameResult fixed = renderFrame(traceable, scene, fixedSettings);
  RenderSettings off = fixedSettings;
  off.noiseThreshold = 0.0;
  EXPECT_TRUE(sameBits(fixed.film, renderFrame(traceable, scene, off).film));
  RenderSettings unreachable = fixedSettings;
  unreachable.noiseThreshold = 1e-12;
  unreachable.openGroundModel = false;
  const FrameResult adaptive = renderFrame(traceable, scene, unreachable);
  EXPECT_EQ(adaptive.rays.camera, fixed.rays.camera);
  EXPECT_TRUE(sameBits(fixed.film, adaptive.film));
}

// Open ground under a gradient sky (the bounce's radiance varies) and a sun with a disc: flat, but
// noisy. At 1 % the pixels must stop well before 256 samples, and the error against a reference of
// another seed must be what a 1 % relative error per pixel allows (relMSE ≤ 1e-4) or better.
SceneDescription openGround() {
  SceneDescription s;
  s.sky.zenith = {0.1, 0.2, 0.6};
  s.sky.horizon = {0.9, 0.9, 0.8};
  s.camera.target = {0.3, 0.0, 0.2};
  s.camera.view_height = 3.0;
  return s;
}

TEST(AdaptiveSampling, AFlatRegionStopsEarlyWithinTheErrorItPromises) {
  const SceneDescription scene = openGround();
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  RenderSettings reference = testing::settings(64, 36, 1024, 1, 0);
  reference.seed = 1;
  const Film ref = renderFrame(traceable, scene, reference).film;

  for (bool model : {false, true}) {
    RenderSettings s = testing::settings(64, 36, 256, 1, 0);
    s.noiseThreshold = 0.01;
    s.openGroundModel = model;
    const FrameResult adaptive = renderFrame(traceable, scene, s);
    const double meanSpp = static_cast<double>(adaptive.rays.camera) / (64.0 * 36.0);
    const double error = relativeMse(adaptive.film, ref);
    EXPECT_LT(meanSpp, 128.0) << "model " << model;
    EXPECT_LT(error, 1e-4) << "model " << model;
    if (model) {
      // Every sample is the open ground, so the first round's variance is exactly 0.
      EXPECT_EQ(meanSpp, kAdaptiveFirstRound);
      EXPECT_LT(error, 1e-6);
    }
  }
}

// Near the body (shadow, limbs) the model changes the estimator but not what it estimates.
TEST(AdaptiveSampling, TheOpenGroundModelIsUnbiasedBesideTheBody) {
  const SceneDescription scene = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  EmbreeDevice device;
  TraceableScene traceable(device, scene);
  RenderSettings reference = testing::settings(120, 80, 1024, 1, 0);
  reference.seed = 1;
  const Film ref = renderFrame(traceable, scene, reference).film;
  RenderSettings s = testing::settings(120, 80, 1024, 1, 0);
  s.noiseThreshold = 0.02;
  const FrameResult withModel = renderFrame(traceable, scene, s);
  s.openGroundModel = false;
  const FrameResult without = renderFrame(traceable, scene, s);
  EXPECT_LT(relativeMse(withModel.film, ref), 4e-4);
  EXPECT_LT(relativeMse(without.film, ref), 4e-4);
  // Means over the frame agree to 0.2 %, albedo AOV included.
  for (int channel : {static_cast<int>(Film::kR), static_cast<int>(Film::kAlbedo)}) {
    double a = 0, b = 0;
    for (std::size_t i = 0; i < ref.data().size(); i += Film::kChannels) a += withModel.film.data()[i + channel], b += ref.data()[i + channel];
    EXPECT_NEAR(a / b, 1.0, 2e-3) << "channel " << channel;
  }
  EXPECT_LT(withModel.rays.camera, without.rays.camera);
}

// The closed form against a brute-force Monte Carlo integral of the same footprint: the filter's
// own sampling (sampleFilterOffset), the camera's rays, the ground's albedo as the integrator looks
// it up. N independent samples of a ±1 parity have a standard error of sqrt((1 − m²)/N); the
// tolerance is 5 of those (plus float rounding of the positions), so a wrong integral fails.
TEST(FilteredChecker, MatchesAMonteCarloIntegralOfTheFootprint) {
  SceneDescription scene = openGround();
  const double size = 0.5;  // lines every 10 to 20 pixels: a third of the footprints are crossed, a tenth at a corner
  scene.ground.checker_size_m = size;
  const int width = 160, height = 90;
  const OrthographicCamera camera = makeCamera(scene.camera, width, height, Bounds{});
  const auto model = OpenGround::make(scene, camera, Bounds{}, width, height, 1);
  ASSERT_TRUE(model.has_value());
  const SurfaceAlbedo albedo(scene);
  const double g = scene.ground.albedo.x, c = scene.ground.checker_albedo.x;

  int crossedByOne = 0, corners = 0;
  std::uint64_t key = 12345;
  for (int py = 0; py < height; py += 3)
    for (int px = 0; px < width; px += 3) {
      const double exact = filteredCheckerParity(model->footprint(px, py), size);
      if (std::abs(exact) > 0.999) continue;  // no line near: nothing to integrate
      const FilmToGround f = model->footprint(px, py);
      const double reachX = kFilterRadius * std::hypot(f.perFilmX.x, f.perFilmY.x), reachZ = kFilterRadius * std::hypot(f.perFilmX.y, f.perFilmY.y);
      const auto nearLine = [&](double v, double reach) { return std::abs(v / size - std::round(v / size)) * size < reach; };
      const bool corner = nearLine(f.centre.x, reachX) && nearLine(f.centre.y, reachZ);
      if (corner ? corners >= 12 : crossedByOne >= 12) continue;
      (corner ? corners : crossedByOne) += 1;

      constexpr int kSamples = 200000;
      double sum = 0.0;
      for (int s = 0; s < kSamples; ++s) {
        key = mix64(key + 0x9e3779b97f4a7c15ULL);
        const glm::vec2 u(toUnitFloat(static_cast<std::uint32_t>(key)), toUnitFloat(static_cast<std::uint32_t>(key >> 32)));
        const Ray ray = camera.generate(pixelCentre(px, py) + sampleFilterOffset(u));
        glm::vec3 p = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
        sum += albedo.at(kGroundId, p).x;
      }
      const double mc = sum / kSamples;
      const double expectedAlbedo = (g + c) / 2 + (g - c) / 2 * exact;
      const double tolerance = 5.0 * std::abs(g - c) / 2 * std::sqrt((1.0 - exact * exact) / kSamples) + 1e-5;
      EXPECT_NEAR(mc, expectedAlbedo, tolerance) << "pixel (" << px << ", " << py << ")" << (corner ? ", a corner" : "");
      EXPECT_NEAR(model->expected(px, py)->albedo.x, expectedAlbedo, 1e-6);
    }
  EXPECT_GE(crossedByOne, 12);
  EXPECT_GE(corners, 4);
}

// A line through the centre splits any symmetric filter in half; a footprint no line reaches is
// one cell's parity exactly.
TEST(FilteredChecker, KnownCases) {
  const FilmToGround centred{{0.0, 0.5}, {0.01, 0.0}, {0.0, 0.02}};
  EXPECT_NEAR(filteredCheckerParity(centred, 1.0), 0.0, 1e-12);
  const FilmToGround inside{{0.5, 0.5}, {0.01, 0.003}, {-0.004, 0.02}};
  EXPECT_EQ(filteredCheckerParity(inside, 1.0), 1.0);
  EXPECT_EQ(filteredCheckerParity({{1.5, 0.5}, {0.01, 0.003}, {-0.004, 0.02}}, 1.0), -1.0);
  // A corner at the centre of an isotropic footprint: four equal quadrants, two of each parity.
  EXPECT_NEAR(filteredCheckerParity({{0.0, 0.0}, {0.01, 0.0}, {0.0, 0.01}}, 1.0), 0.0, 1e-12);
  // A line at distance d (in σ) from the centre: 1 − 2·P(beyond). Untruncated, P = Φ(−d); the cut
  // (1.1 % of the mass, beyond 3σ) lies more beyond the line than Φ(−d) of it does, so the truncated
  // P is a little smaller, by less than the cut mass.
  const double d = 0.5;  // σ units: the line at 0.25 px
  const double untruncated = 1.0 - 2.0 * 0.5 * std::erfc(d / std::sqrt(2.0));
  const double closed = filteredCheckerParity({{-0.25 * 0.01, 0.5}, {0.01, 0.0}, {0.0, 0.01}}, 1.0);
  EXPECT_NEAR(-closed, untruncated, 0.012);
  EXPECT_GT(-closed, untruncated);  // the cut tails are the far ones: less mass beyond the line
}

TEST(AdaptiveSampling, RelativeErrorIsTheStandardErrorOfTheBlockMeansOverTheMean) {
  // Block means 0, 2, 0, 2, …: mean 1, variance 8/7, standard error of the mean sqrt(8/7/8).
  const float alternating[kErrorBlocks] = {0, 2, 0, 2, 0, 2, 0, 2};
  EXPECT_NEAR(relativeError(alternating, 1.0), std::sqrt(1.0 / 7.0) / std::sqrt(1.01), 1e-12);
  const float flat[kErrorBlocks] = {3, 3, 3, 3, 3, 3, 3, 3};
  EXPECT_EQ(relativeError(flat, 3.0), 0.0);
  // A dark pixel's error is measured against 0.1, not against its own tiny mean.
  EXPECT_NEAR(relativeError(alternating, 0.0), std::sqrt(1.0 / 7.0) / 0.1, 1e-12);
}

}  // namespace
}  // namespace hashire::render
