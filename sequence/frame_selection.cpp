#include "sequence/frame_selection.h"

#include <charconv>
#include <cstdint>

#include <fmt/format.h>

#include "base/user_error.h"

namespace hashire::sequence {

namespace {

// Parses "<int><separator><int>" exactly (no spaces, signs or trailing text).
bool parsePair(const std::string& text, char separator, int& a, int& b) {
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, a);
  if (ec != std::errc() || p == end || *p != separator || p == text.data()) return false;
  auto [q, ec2] = std::from_chars(p + 1, end, b);
  return ec2 == std::errc() && q == end && q != p + 1;
}

}  // namespace

FrameRange parseFrameRange(const std::string& text, int lastFrame) {
  if (text.empty()) return {0, lastFrame};
  int a = 0, b = 0;
  if (!parsePair(text, '-', a, b) || a < 0 || b < a)
    throw UserError(SourceLocation{{}, 0, 0, "--frames"}, fmt::format("expected A-B with 0 <= A <= B (got '{}')", text));
  if (b > lastFrame) throw UserError(SourceLocation{{}, 0, 0, "--frames"}, fmt::format("the script has frames 0-{} (got '{}')", lastFrame, text));
  return {a, b};
}

Chunk parseChunk(const std::string& text) {
  if (text.empty()) return {};
  int i = 0, n = 0;
  if (!parsePair(text, '/', i, n) || n < 1 || n > kMaxChunks || i < 0 || i >= n)
    throw UserError(SourceLocation{{}, 0, 0, "--chunk"}, fmt::format("expected I/N with 0 <= I < N <= {} (got '{}')", kMaxChunks, text));
  return {i, n};
}

FrameRange chunkOf(const FrameRange& range, const Chunk& chunk) {
  const std::int64_t n = range.count();
  const auto at = [&](std::int64_t i) { return range.first + static_cast<int>(i * n / chunk.count); };
  return {at(chunk.index), at(chunk.index + 1) - 1};
}

}  // namespace hashire::sequence
