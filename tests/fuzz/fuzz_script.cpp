// Any bytes as a command script: a script or a UserError, never a crash, a hang or UB.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/user_error.h"
#include "motion/script/script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)hashire::motion::parseScript(std::string(reinterpret_cast<const char*>(data), size), "fuzz.txt");
  } catch (const hashire::UserError&) {
  }
  return 0;
}
