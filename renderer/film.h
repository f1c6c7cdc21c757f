#pragma once
// The rendered image with its arbitrary output variables, one interleaved float record per pixel in
// the channel order written to EXR. Each pixel is written by exactly one task, once.

#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "base/check.h"

namespace hashire::render {

// std::allocator, except that a value made without an initialiser is left as the memory was: a
// film about to be rendered over is not zeroed first (Film::toBeOverwritten).
template <class T>
struct LeftUninitialised : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = LeftUninitialised<U>;
  };
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

class Film {
 public:
  using Samples = std::vector<float, LeftUninitialised<float>>;
  // Standard OpenEXR names: colour and coverage, depth, world normal, first-hit albedo, object id.
  static constexpr std::array<const char*, 12> kChannelNames = {"R",   "G",   "B",        "A",        "Z",        "N.X",
                                                                "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "id"};
  static constexpr int kChannels = static_cast<int>(kChannelNames.size());
  enum Channel { kR = 0, kG = 1, kB = 2, kA = 3, kZ = 4, kNormal = 5, kAlbedo = 8, kId = 11 };
  static constexpr float kBackgroundDepth = 1e10f;  // Z where nothing was hit (Blender's convention)

  Film() = default;  // empty, 0x0
  Film(int width, int height) : width_(width), height_(height), data_(static_cast<std::size_t>(width) * height * kChannels, 0.0f) {}
  // A film whose every value the caller writes before reading any (renderFrame): it is not zeroed,
  // so that its pages are first touched by the tiles that render them, on every core, instead of
  // by one thread before the tiles start (0.12 s at 1280x720 on the development VM).
  static Film toBeOverwritten(int width, int height) {
    Film film;
    film.width_ = width, film.height_ = height;
    film.data_.resize(static_cast<std::size_t>(width) * height * kChannels);
    return film;
  }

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
  const Samples& data() const { return data_; }

  static constexpr std::uint64_t bytesPerPixel() { return kChannels * sizeof(float); }

 private:
  int width_ = 0, height_ = 0;
  Samples data_;
};

}  // namespace hashire::render
