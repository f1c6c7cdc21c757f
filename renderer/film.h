#pragma once
// The rendered image with its arbitrary output variables, one interleaved float record per pixel in
// the channel order written to EXR. Each pixel is written by exactly one task, once.

#include <array>
#include <cstdint>
#include <vector>

#include "base/check.h"

namespace hashire::render {

class Film {
 public:
  // Standard OpenEXR names: colour and coverage, depth, world normal, first-hit albedo, object id.
  static constexpr std::array<const char*, 12> kChannelNames = {"R",   "G",   "B",        "A",        "Z",        "N.X",
                                                                "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "id"};
  static constexpr int kChannels = static_cast<int>(kChannelNames.size());
  enum Channel { kR = 0, kG = 1, kB = 2, kA = 3, kZ = 4, kNormal = 5, kAlbedo = 8, kId = 11 };
  static constexpr float kBackgroundDepth = 1e10f;  // Z where nothing was hit (Blender's convention)

  Film() = default;  // empty, 0x0
  Film(int width, int height) : width_(width), height_(height), data_(static_cast<std::size_t>(width) * height * kChannels, 0.0f) {}

  int width() const { return width_; }
  int height() const { return height_; }
  // In the sanitized build (HASHIRE_DCHECKS) a pixel outside the film is a bug named, not a stray write.
  float* pixel(int x, int y) {
    HASHIRE_DCHECK(x >= 0 && x < width_ && y >= 0 && y < height_, "pixel ({}, {}) outside a {}x{} film", x, y, width_, height_);
    return &data_[(static_cast<std::size_t>(y) * width_ + x) * kChannels];
  }
  const float* pixel(int x, int y) const {
    HASHIRE_DCHECK(x >= 0 && x < width_ && y >= 0 && y < height_, "pixel ({}, {}) outside a {}x{} film", x, y, width_, height_);
    return &data_[(static_cast<std::size_t>(y) * width_ + x) * kChannels];
  }
  const std::vector<float>& data() const { return data_; }

  static constexpr std::uint64_t bytesPerPixel() { return kChannels * sizeof(float); }

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> data_;
};

}  // namespace hashire::render
