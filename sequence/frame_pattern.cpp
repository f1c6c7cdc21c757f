#include "sequence/frame_pattern.h"

#include <regex>

#include <fmt/format.h>

#include "base/user_error.h"

namespace hashire::sequence {

namespace {
const std::regex kHashes("#+");
const std::regex kPrintf("%0?([0-9]*)d");

int fields(const std::string& p) {
  const auto count = [&](const std::regex& r) {
    return static_cast<int>(std::distance(std::sregex_iterator(p.begin(), p.end(), r), std::sregex_iterator()));
  };
  return count(kHashes) + count(kPrintf);
}
}  // namespace

void checkFramePattern(const std::string& pattern) {
  if (fields(pattern) != 1)
    throw UserError(SourceLocation{pattern, 0, 0, {}}, "the output pattern needs exactly one frame number field, like run.####.exr or run.%04d.exr");
}

std::string expandFramePattern(const std::string& pattern, int frame) {
  std::smatch m;
  if (std::regex_search(pattern, m, kHashes)) return m.prefix().str() + fmt::format("{:0{}d}", frame, m.length(0)) + m.suffix().str();
  if (std::regex_search(pattern, m, kPrintf)) {
    const int width = m[1].length() > 0 ? std::stoi(m[1].str()) : 0;
    return m.prefix().str() + fmt::format("{:0{}d}", frame, width) + m.suffix().str();
  }
  return pattern;
}

std::string sequenceSidecar(const std::string& pattern, const std::string& suffix) {
  static const std::regex field("[._-]?(#+|%0?[0-9]*d)");
  std::string stripped = std::regex_replace(pattern, field, "", std::regex_constants::format_first_only);
  const auto slash = stripped.find_last_of('/');
  const auto dot = stripped.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stripped.erase(dot);
  return stripped + suffix;
}

}  // namespace hashire::sequence
