#include "sequence/sequence_limits.h"

#include <filesystem>

#include <fmt/format.h>

#include "base/user_error.h"
#include "renderer/image_output.h"

namespace hashire::sequence {

namespace {

// Bytes per pixel measured on our frames: half EXR with all AOVs, zip level 1, about 6.8; PNG, 0.4
// (the flat sky and ground compress well). Rounded up.
constexpr double kExrBytesPerPixel = 8.0;
constexpr double kPngBytesPerPixel = 1.0;

std::string humanBytes(double bytes) {
  if (bytes >= 1e12) return fmt::format("{:.1f} TB", bytes * 1e-12);
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes * 1e-9);
  if (bytes >= 1e6) return fmt::format("{:.0f} MB", bytes * 1e-6);
  return fmt::format("{:.0f} kB", bytes * 1e-3);
}

}  // namespace

SequenceEstimate estimateSequence(const render::RenderSettings& s, int frames, const std::vector<std::string>& patterns) {
  SequenceEstimate e;
  const double pixels = static_cast<double>(s.width) * s.height;
  e.samples = pixels * s.spp * frames;
  e.hours = e.samples / kNominalSamplesPerSecond / 3600.0;
  for (const auto& p : patterns) e.diskBytes += pixels * frames * (render::isLinearFormat(p) ? kExrBytesPerPixel : kPngBytesPerPixel);
  return e;
}

std::string checkSequenceLimits(const render::RenderSettings& s, int frames, const std::vector<std::string>& patterns) {
  const SequenceEstimate e = estimateSequence(s, frames, patterns);
  if (e.samples > kMaxSequenceSamples)
    throw UserError(SourceLocation{{}, 0, 0, "sequence"},
                    fmt::format("{} frames at {}x{} and {} spp is {:.2g} samples, about {:.0f} days on 2 cores and {} of files; "
                                "the limit is {:.0e} samples: lower --spp or the size, or render a --frames range",
                                frames, s.width, s.height, s.spp, e.samples, e.hours / 24.0, humanBytes(e.diskBytes), kMaxSequenceSamples));
  const std::filesystem::path folder = std::filesystem::path(patterns.front()).parent_path();
  const std::string where = folder.empty() ? "." : folder.string();
  std::error_code ec;
  const auto space = std::filesystem::space(where, ec);
  return ec ? "" : freeSpaceWarning(frames, e.diskBytes, where, space);
}

std::string freeSpaceWarning(int frames, double bytes, const std::string& folder, const std::filesystem::space_info& space) {
  if (space.capacity == 0 || static_cast<double>(space.available) >= bytes) return "";
  return fmt::format("the {} frames need about {} and '{}' has {} free", frames, humanBytes(bytes), folder,
                     humanBytes(static_cast<double>(space.available)));
}

}  // namespace hashire::sequence
