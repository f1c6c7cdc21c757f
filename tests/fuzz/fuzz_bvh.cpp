// Any bytes as a BVH file: a clip (whose forward kinematics runs) or a UserError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/user_error.h"
#include "motion/bvh/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto clip = hashire::motion::parseBvh(std::string(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
    if (clip.frameCount() > 0) (void)hashire::motion::jointPositions(clip, 0);
  } catch (const hashire::UserError&) {
  }
  return 0;
}
