// Any bytes as one command input: either commands or a UserError, never a crash, a hang or UB.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "motion/commands/command_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto commands = hashire::motion::parseCommandText(std::string_view(reinterpret_cast<const char*>(data), size));
    (void)hashire::motion::canonicalText(commands);
  } catch (const hashire::UserError&) {
  }
  return 0;
}
