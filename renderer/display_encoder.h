#pragma once
// The PNG/JPEG transfer, linear radiance → 8-bit sRGB code value:
//   display = sRGB_OETF(clamp(radiance · 2^exposure, 0, 1)), rounded to nearest.
// Used by the image writers (renderer/oiio/, inside libhashire_images.so) and by the reports' plots,
// so that one encoder decides every display pixel.

#include <array>

namespace hashire::render {

unsigned char encodeDisplay(float linear, float exposureScale);

// encodeDisplay at one exposure, by table: the 255 linear values at which the code steps up, found
// by bisection on encodeDisplay itself, so that a lookup (8 comparisons) gives exactly its result
// without a powf and an lroundf per value, which were a fifth of a PNG write (perf, BENCHMARKS.md).
class DisplayEncoder {
 public:
  explicit DisplayEncoder(float exposureScale);
  // How many steps are at or below `linear`, by binary lifting: eight steps without a branch (a
  // branching search mispredicts on noisy pixels and cost as much as the powf).
  unsigned char operator()(float linear) const {
    unsigned i = 0;
    for (unsigned step = 128; step > 0; step >>= 1) i += steps_[i + step - 1] <= linear ? step : 0;
    return static_cast<unsigned char>(i);
  }

 private:
  std::array<float, 255> steps_;  // steps_[k]: the least value whose code is above k
};

}  // namespace hashire::render
