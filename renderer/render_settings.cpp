#include "renderer/render_settings.h"

#include <cmath>

#include <fmt/format.h>

#include "base/user_error.h"
#include "renderer/adaptive_sampling.h"
#include "renderer/film.h"

namespace hashire::render {

std::uint64_t estimateImageBytes(int width, int height, bool adaptive) {
  const std::uint64_t perPixel = Film::bytesPerPixel() * 2 + (adaptive ? AdaptiveFrame::bytesPerPixel() : 0);
  return static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) * perPixel;
}

namespace {
void checkRange(const char* name, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) throw UserError(SourceLocation{{}, 0, 0, name}, fmt::format("must be in [{}, {}] (got {})", lo, hi, value));
}
}  // namespace

void validate(const RenderSettings& s) {
  checkRange("width", s.width, 1, RenderLimits::kMaxSide);
  checkRange("height", s.height, 1, RenderLimits::kMaxSide);
  checkRange("spp", s.spp, 1, RenderLimits::kMaxSpp);
  checkRange("bounces", s.bounces, 0, RenderLimits::kMaxBounces);
  checkRange("threads", s.threads, 0, RenderLimits::kMaxThreads);
  // A relative error of 1 or more would stop every pixel at its first round: surely a mistake.
  if (!(std::isfinite(s.noiseThreshold) && s.noiseThreshold >= 0.0 && s.noiseThreshold < 1.0))
    throw UserError(SourceLocation{{}, 0, 0, "noise-threshold"},
                    fmt::format("must be 0 (off) or a relative error in (0, 1) (got {})", s.noiseThreshold));
  if (const auto bytes = estimateImageBytes(s.width, s.height, s.adaptive()); bytes > RenderLimits::kMaxImageBytes)
    throw UserError(SourceLocation{{}, 0, 0, "resolution"},
                    fmt::format("{}x{} needs about {:.1f} GB of image memory; the limit is {:.1f} GB", s.width, s.height,
                                static_cast<double>(bytes) * 1e-9, static_cast<double>(RenderLimits::kMaxImageBytes) * 1e-9));
  if (const double samples = static_cast<double>(s.width) * s.height * s.spp; samples > RenderLimits::kMaxFrameSamples)
    throw UserError(SourceLocation{{}, 0, 0, "spp"},
                    fmt::format("{}x{} at {} spp is {:.2g} samples per frame, about {:.0f} hours on 2 cores; the limit is {:.0e}", s.width, s.height,
                                s.spp, samples, samples / RenderLimits::kNominalSamplesPerSecond / 3600.0, RenderLimits::kMaxFrameSamples));
}

}  // namespace hashire::render
