#include "motion/bvh/bvh.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "base/text_file.h"
#include "base/user_error.h"

namespace hashire::motion {

namespace {

// Whitespace-separated tokens with their line and column, so that every error can point at one.
class Tokens {
 public:
  Tokens(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {}

  struct Token {
    std::string_view text;
    int line = 0, column = 0;
  };

  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }

  Token next(const char* expected) {
    skipSpace();
    if (pos_ >= text_.size()) fail(line_, column(), fmt::format("unexpected end of file, expected {}", expected));
    const std::size_t start = pos_;
    const int col = column();
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return {std::string_view(text_).substr(start, pos_ - start), line_, col};
  }

  void expect(const char* word) {
    const Token t = next(fmt::format("'{}'", word).c_str());
    if (t.text != word) fail(t, fmt::format("expected '{}', found '{}'", word, t.text));
  }

  double number(const char* what) {
    const Token t = next(what);
    double v = 0.0;
    const char* end = t.text.data() + t.text.size();
    const char* first = t.text.data() + (t.text.size() > 1 && t.text[0] == '+' ? 1 : 0);
    auto [ptr, ec] = std::from_chars(first, end, v);
    if (ec != std::errc() || ptr != end || !std::isfinite(v)) fail(t, fmt::format("expected {}, found '{}'", what, t.text));
    return v;
  }

  // A number and the line it is on.
  std::pair<double, int> numberWithLine(const char* what) {
    skipSpace();
    const int line = line_;
    return {number(what), line};
  }

  int integer(const char* what) {
    const Token t = next(what);
    int v = 0;
    auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || ptr != t.text.data() + t.text.size() || v < 0) fail(t, fmt::format("expected {}, found '{}'", what, t.text));
    return v;
  }

  // The rest of the current line (for names, which may contain no spaces in practice but we allow them).
  Token restOfLine(const char* what) {
    skipSpace(false);
    const std::size_t start = pos_;
    const int col = column();
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    std::string_view v = std::string_view(text_).substr(start, pos_ - start);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
    if (v.empty()) fail(line_, col, fmt::format("expected {}", what));
    return {v, line_, col};
  }

  [[noreturn]] void fail(const Token& t, const std::string& message) const { fail(t.line, t.column, message); }
  [[noreturn]] void fail(int line, int col, const std::string& message) const { throw UserError(SourceLocation{file_, line, col, {}}, message); }
  int line() const { return line_; }
  int column() const { return static_cast<int>(pos_ - lineStart_) + 1; }

 private:
  void skipSpace(bool newlines = true) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (!newlines && (c == '\n' || c == '\r')) return;  // so that LF and CRLF give the same columns
      if (c == '\n') {
        ++line_;
        lineStart_ = pos_ + 1;
      } else if (!std::isspace(static_cast<unsigned char>(c))) {
        return;
      }
      ++pos_;
    }
  }

  const std::string& text_;
  std::string file_;
  std::size_t pos_ = 0, lineStart_ = 0;
  int line_ = 1;
};

BvhChannel channelFromName(Tokens& tokens) {
  const auto t = tokens.next("a channel name");
  static const std::pair<const char*, BvhChannel> names[] = {{"Xposition", BvhChannel::Xposition}, {"Yposition", BvhChannel::Yposition},
                                                             {"Zposition", BvhChannel::Zposition}, {"Xrotation", BvhChannel::Xrotation},
                                                             {"Yrotation", BvhChannel::Yrotation}, {"Zrotation", BvhChannel::Zrotation}};
  for (const auto& [name, channel] : names)
    if (t.text == name) return channel;
  tokens.fail(t, fmt::format("unknown channel '{}' (expected X/Y/Z position or rotation)", t.text));
}

// JOINT/ROOT body after the name: { OFFSET x y z CHANNELS n ... children }. `depth` counts the joints
// above; nesting is capped (kMaxBvhDepth) so that a hostile file cannot exhaust the stack.
void parseJointBody(Tokens& tokens, BvhClip& clip, int index, int depth) {
  tokens.expect("{");
  tokens.expect("OFFSET");
  glm::dvec3 offset;
  for (int i = 0; i < 3; ++i) offset[i] = tokens.number("an OFFSET coordinate");
  clip.joints[index].offset = offset;
  if (!clip.joints[index].endSite) {
    tokens.expect("CHANNELS");
    const auto countToken = tokens.next("a channel count");
    int count = 0;
    auto [ptr, ec] = std::from_chars(countToken.text.data(), countToken.text.data() + countToken.text.size(), count);
    if (ec != std::errc() || ptr != countToken.text.data() + countToken.text.size() || count < 0 || count > 6)
      tokens.fail(countToken, fmt::format("expected a channel count from 0 to 6, found '{}'", countToken.text));
    clip.joints[index].firstChannel = clip.channelCount;
    for (int i = 0; i < count; ++i) clip.joints[index].channels.push_back(channelFromName(tokens));
    clip.channelCount += count;
  }
  for (;;) {
    const auto t = tokens.next("JOINT, End Site or '}'");
    if (t.text == "}") return;
    if (clip.joints[index].endSite) tokens.fail(t, fmt::format("expected '}}' closing the End Site, found '{}'", t.text));
    BvhJoint child;
    child.parent = index;
    if (t.text == "JOINT") {
      child.name = std::string(tokens.restOfLine("a joint name").text);
      if (depth + 1 >= kMaxBvhDepth) tokens.fail(t, fmt::format("joints nest deeper than {} levels (a skeleton is a few dozen deep)", kMaxBvhDepth));
    } else if (t.text == "End") {
      tokens.expect("Site");
      child.name = clip.joints[index].name + "_End";
      child.endSite = true;
    } else {
      tokens.fail(t, fmt::format("expected JOINT, End Site or '}}', found '{}'", t.text));
    }
    clip.joints.push_back(child);
    parseJointBody(tokens, clip, static_cast<int>(clip.joints.size()) - 1, depth + 1);
  }
}

}  // namespace

int BvhClip::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

int BvhClip::require(const std::string& name) const {
  const int i = find(name);
  if (i < 0) throw UserError(SourceLocation{source, 0, 0, {}}, fmt::format("missing joint '{}'", name));
  return i;
}

BvhClip parseBvh(const std::string& text, const std::string& file) {
  // A UTF-8 byte order mark (some Windows tools write one) is not part of the text.
  const bool bom = text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  const std::string body = bom ? text.substr(3) : std::string();
  Tokens tokens(bom ? body : text, file);
  BvhClip clip;
  clip.source = file;
  tokens.expect("HIERARCHY");
  tokens.expect("ROOT");
  clip.joints.push_back(BvhJoint{std::string(tokens.restOfLine("the root's name").text), -1, {}, {}, 0, false});
  parseJointBody(tokens, clip, 0, 0);
  tokens.expect("MOTION");
  tokens.expect("Frames:");
  const int frames = tokens.integer("a frame count");
  tokens.expect("Frame");
  tokens.expect("Time:");
  const auto timeToken = tokens.next("a frame time");
  double frameTime = 0.0;
  {
    const char* end = timeToken.text.data() + timeToken.text.size();
    auto [ptr, ec] = std::from_chars(timeToken.text.data(), end, frameTime);
    if (ec != std::errc() || ptr != end || !(frameTime > 0.0) || !std::isfinite(frameTime))
      tokens.fail(timeToken, fmt::format("expected a frame time > 0 seconds, found '{}'", timeToken.text));
  }
  clip.frameTime = frameTime;
  // Trust the declared count only as far as the text could hold it (a value and a separator each).
  clip.values.reserve(std::min(static_cast<std::size_t>(frames) * clip.channelCount, text.size() / 2 + 1));
  // One frame per line: a row with too few values must not borrow from the next.
  for (int f = 0; f < frames; ++f) {
    int frameLine = 0;
    for (int c = 0; c < clip.channelCount; ++c) {
      if (tokens.atEnd())
        tokens.fail(tokens.line(), tokens.column(),
                    fmt::format("the file declares {} frames of {} channels but ends in frame {}", frames, clip.channelCount, f + 1));
      const auto [value, line] = tokens.numberWithLine("a channel value");
      if (c == 0) frameLine = line;
      if (line != frameLine)
        tokens.fail(frameLine, 1,
                    fmt::format("frame {} has {} value{}; every frame needs {} on one line", f + 1, c, c == 1 ? "" : "s", clip.channelCount));
      clip.values.push_back(value);
    }
    // ...nor lend an extra value to the next: atEnd() moves to the next token, whose line we compare.
    if (!tokens.atEnd() && tokens.line() == frameLine)
      tokens.fail(frameLine, tokens.column(),
                  fmt::format("frame {} has more than {} values; every frame needs {} on one line", f + 1, clip.channelCount, clip.channelCount));
  }
  if (!tokens.atEnd()) {
    const auto extra = tokens.next("");
    tokens.fail(extra, fmt::format("more values than the {} frame{} declared", frames, frames == 1 ? "" : "s"));
  }
  return clip;
}

BvhClip loadBvh(const std::string& path) { return parseBvh(readTextFile(path), path); }

std::vector<glm::dmat4> worldFromJoints(const BvhClip& clip, int frame) {
  const double* v = clip.frame(frame);
  std::vector<glm::dmat4> world(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    // Local transform: translate by the offset (plus any position channels), then rotate by the
    // rotation channels in the order they are listed (intrinsic: the first listed is outermost).
    glm::dvec3 translation = joint.offset;
    glm::dmat4 rotation(1.0);
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const double x = v[joint.firstChannel + static_cast<int>(c)];
      switch (joint.channels[c]) {
        case BvhChannel::Xposition: translation.x += x; break;
        case BvhChannel::Yposition: translation.y += x; break;
        case BvhChannel::Zposition: translation.z += x; break;
        case BvhChannel::Xrotation: rotation = glm::rotate(rotation, glm::radians(x), glm::dvec3(1, 0, 0)); break;
        case BvhChannel::Yrotation: rotation = glm::rotate(rotation, glm::radians(x), glm::dvec3(0, 1, 0)); break;
        case BvhChannel::Zrotation: rotation = glm::rotate(rotation, glm::radians(x), glm::dvec3(0, 0, 1)); break;
      }
    }
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), translation) * rotation;
    world[j] = joint.parent < 0 ? local : world[static_cast<std::size_t>(joint.parent)] * local;
  }
  return world;
}

std::vector<glm::dvec3> jointPositions(const BvhClip& clip, int frame) {
  const auto world = worldFromJoints(clip, frame);
  std::vector<glm::dvec3> positions(world.size());
  for (std::size_t j = 0; j < world.size(); ++j) positions[j] = glm::dvec3(world[j][3]);
  return positions;
}

}  // namespace hashire::motion
