#include "renderer/display_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace hashire::render {

unsigned char encodeDisplay(float linear, float exposureScale) {
  const float v = std::clamp(linear * exposureScale, 0.0f, 1.0f);  // NaN-free inputs by construction
  const float encoded = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return static_cast<unsigned char>(std::lround(encoded * 255.0f));
}

DisplayEncoder::DisplayEncoder(float exposureScale) {
  // encodeDisplay never decreases with its input, so each step is where it first exceeds k. Floats
  // >= 0 are ordered as their bit patterns, which the bisection runs on; the largest finite float
  // already codes 255 (clamped to 1).
  for (unsigned k = 0; k < steps_.size(); ++k) {
    std::uint32_t lo = 0, hi = 0x7f7fffffu;  // encodeDisplay(lo) <= k < encodeDisplay(hi)
    auto at = [](std::uint32_t bits) {
      float v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    };
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (encodeDisplay(at(mid), exposureScale) > k ? hi : lo) = mid;
    }
    steps_[k] = at(hi);
  }
}

}  // namespace hashire::render
