#include "renderer/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "renderer/render_frame.h"

namespace hashire::render {

namespace {
float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
}  // namespace

double relativeError(const float (&blockMeans)[kErrorBlocks], double mean) {
  double sum = 0.0, sumSquares = 0.0;
  for (float m : blockMeans) sum += m, sumSquares += static_cast<double>(m) * m;
  const double variance = std::max(0.0, (sumSquares - sum * sum / kErrorBlocks) / (kErrorBlocks - 1));
  return std::sqrt(variance / kErrorBlocks / (mean * mean + 0.01));
}

AdaptiveFrame::AdaptiveFrame(const AdaptiveJob& job, Film& film)
    : job_(job),
      film_(film),
      width_(film.width()),
      height_(film.height()),
      states_(std::make_unique_for_overwrite<StateStorage[]>(static_cast<std::size_t>(film.width()) * film.height())) {
  for (auto& flags : needsMore_) flags.assign(static_cast<std::size_t>(width_) * height_, 0);
}

void AdaptiveFrame::startPixel(PixelState& s, int px, int py) const {
  std::optional<OpenGround::Value> expected;
  if (job_.ground && job_.ground->covers(px, py)) expected = job_.ground->expected(px, py);
  s.controlVariate = expected.has_value();
  s.baseRadiance = expected ? expected->radiance : glm::vec3(0.0f);
  s.baseAlbedo = expected ? expected->albedo : glm::vec3(0.0f);
  std::fill(std::begin(s.blocks), std::end(s.blocks), 0.0f);
  s.taken = 0;
}

void AdaptiveFrame::sampleUpTo(PixelState& s, int px, int py, int target, RayCounts& counts) const {
  const RenderSettings& settings = job_.settings;
  const PixelSampler sampler(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), settings.frame, settings.seed, settings.spp,
                             settings.bounces);
  // Doubling the count pairs the blocks up into the first half; the new samples fill the second.
  if (s.taken > 0) {
    for (int b = 0; b < kErrorBlocks / 2; ++b) s.blocks[b] = s.blocks[2 * b] + s.blocks[2 * b + 1];
    for (int b = kErrorBlocks / 2; b < kErrorBlocks; ++b) s.blocks[b] = 0.0f;
  }
  const int blockSize = std::max(1, target / kErrorBlocks);
  PathSample samples[kSampleBatch];
  glm::vec2 offsets[kSampleBatch];
  while (s.taken < target) {
    const int count = std::min(kSampleBatch, target - s.taken);
    const auto first = static_cast<std::uint32_t>(s.taken);
    job_.tracer.trace(sampler, px, py, first, count, samples, offsets, counts);
    for (int i = 0; i < count; ++i, ++s.taken) {
      PathSample& sample = samples[i];
      // With the control variate a sample counts as its difference from the open ground's
      // prediction, and the pixel is the prediction's expectation plus their mean.
      if (s.controlVariate) {
        if (sample.openGround) {
          sample.radiance = glm::vec3(0.0f), sample.albedo = glm::vec3(0.0f);  // exactly the prediction
        } else {
          const auto index = first + static_cast<std::uint32_t>(i);
          const CameraSample c = cameraSample(job_.tracer.camera, sampler, index, px, py, job_.tracer.motionBlur);
          const OpenGround::Value predicted = job_.ground->sample(c.ray, sampler, index);
          sample.radiance -= predicted.radiance;
          sample.albedo -= predicted.albedo;
        }
      }
      s.acc.add(sample, offsets[i]);
      s.blocks[std::min(kErrorBlocks - 1, s.taken / blockSize)] += luminance(sample.radiance);
    }
  }
}

bool AdaptiveFrame::needsMore(const PixelState& s) const {
  // Checks come at kAdaptiveFirstRound · 2^k samples, so the blocks are whole.
  if (s.taken >= job_.settings.spp) return false;
  const float blockSize = static_cast<float>(s.taken / kErrorBlocks);
  float means[kErrorBlocks];
  float sum = 0.0f;
  for (int b = 0; b < kErrorBlocks; ++b) sum += s.blocks[b], means[b] = s.blocks[b] / blockSize;
  const double mean = luminance(s.baseRadiance) + static_cast<double>(sum) / s.taken;
  return !(relativeError(means, mean) < job_.settings.noiseThreshold);
}

bool AdaptiveFrame::neighbourhoodNeedsMore(int px, int py) const {
  const std::vector<std::uint8_t>& before = needsMore_[(pass_ + 1) & 1];
  for (int y = std::max(0, py - 1); y <= std::min(height_ - 1, py + 1); ++y)
    for (int x = std::max(0, px - 1); x <= std::min(width_ - 1, px + 1); ++x)
      if (before[static_cast<std::size_t>(y) * width_ + x]) return true;
  return false;
}

void AdaptiveFrame::write(const PixelState& s, float* out) const {
  s.acc.write(out, s.taken);
  if (s.controlVariate)
    for (int c = 0; c < 3; ++c) {
      out[Film::kR + c] += s.baseRadiance[c];
      out[Film::kAlbedo + c] += s.baseAlbedo[c];
    }
}

void AdaptiveFrame::samplePixel(int px, int py, RayCounts& counts) {
  const std::size_t i = static_cast<std::size_t>(py) * width_ + px;
  auto* storage = states_[i].bytes;
  PixelState* s;
  int target;
  if (pass_ == 0) {
    s = std::construct_at(reinterpret_cast<PixelState*>(storage));
    startPixel(*s, px, py);
    target = std::min(job_.settings.spp, kAdaptiveFirstRound);
  } else {
    s = std::launder(reinterpret_cast<PixelState*>(storage));
    if (s->taken >= job_.settings.spp || !neighbourhoodNeedsMore(px, py)) {
      needsMore_[pass_ & 1][i] = 0;
      return;
    }
    target = std::min(job_.settings.spp, 2 * s->taken);
  }
  sampleUpTo(*s, px, py, target, counts);
  const bool more = needsMore(*s);
  needsMore_[pass_ & 1][i] = more;
  if (more) anyNeedsMore_.store(true, std::memory_order_relaxed);
  write(*s, film_.pixel(px, py));
}

bool AdaptiveFrame::nextPass() {
  ++pass_;
  return anyNeedsMore_.exchange(false);
}

}  // namespace hashire::render
