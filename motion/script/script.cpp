#include "motion/script/script.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <map>

#include <fmt/format.h>

#include "base/text_file.h"
#include "base/user_error.h"
#include "motion/commands/command_parser.h"
#include "motion/commands/text_input.h"

namespace hashire::motion {

namespace {

constexpr double kMaxDuration = 3600.0;         // an hour of film; longer scripts are almost surely typos
constexpr double kMaxCameraTargetM = 100000.0;  // 100 km: beyond any hour's run

struct Line {
  const std::string& file;
  int number;
  std::string_view text;
  // Column (1-based, in code points) of a byte offset into the line.
  int column(std::size_t byte) const {
    int col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i)
      if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++col;
    return col;
  }
  [[noreturn]] void fail(std::size_t byte, const std::string& message) const {
    throw UserError(SourceLocation{file, number, column(byte), {}}, message);
  }
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The full-width forms of ASCII (U+FF01–U+FF5E: ０-９, ＃, ＝, ＋, ．) and the ideographic space, as
// people type them with a Japanese input method, mapped to ASCII; one code point for one, so columns
// stay those of the line as written. (Commands are NFKC-normalised as a whole, which maps these the
// same way.)
std::string halfWidth(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
    if (i + 2 < text.size() && b(0) == 0xEF && (b(1) == 0xBC || b(1) == 0xBD) && (b(2) & 0xC0) == 0x80) {
      const unsigned cp = 0xF000u | ((b(1) & 0x3Fu) << 6) | (b(2) & 0x3Fu);
      if (cp >= 0xFF01 && cp <= 0xFF5E) {
        out.push_back(static_cast<char>(cp - 0xFEE0));
        i += 3;
        continue;
      }
    }
    if (i + 2 < text.size() && b(0) == 0xE3 && b(1) == 0x80 && b(2) == 0x80) {  // U+3000
      out.push_back(' ');
      i += 3;
      continue;
    }
    out.push_back(text[i++]);
  }
  return out;
}

// The byte offset in `text` of its code point number `index`.
std::size_t byteOfCodePoint(std::string_view text, std::size_t index) {
  std::size_t i = 0;
  for (std::size_t seen = 0; i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80 && seen++ == index) return i;
  return text.size();
}
std::size_t codePointsBefore(std::string_view text, std::size_t byte) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) n += (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80;
  return n;
}

std::optional<double> parseNumber(std::string_view s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

// name → how to read its value into the settings (throws a message on a bad value).
using SettingReader = std::function<void(ScriptSettings&, std::string_view)>;

SettingReader number(double ScriptSettings::*field, double lo, double hi, const char* unit) {
  return [=](ScriptSettings& s, std::string_view v) {
    const auto x = parseNumber(v);
    if (!x || *x < lo || *x > hi) throw std::runtime_error(fmt::format("expected a number from {} to {}{}", lo, hi, unit));
    s.*field = *x;
  };
}

SettingReader choice(std::string ScriptSettings::*field, std::vector<std::string> options) {
  return [=](ScriptSettings& s, std::string_view v) {
    for (const auto& o : options)
      if (v == o) {
        s.*field = o;
        return;
      }
    std::string list;
    for (const auto& o : options) list += (list.empty() ? "" : " or ") + o;
    throw std::runtime_error("expected " + list);
  };
}

const std::map<std::string, SettingReader, std::less<>>& settingReaders() {
  static const std::map<std::string, SettingReader, std::less<>> readers = {
      {"fps", number(&ScriptSettings::fps, 1, 240, " frames per second")},
      {"duration",
       [](ScriptSettings& s, std::string_view v) {
         const auto x = parseNumber(v);
         if (!x || *x <= 0 || *x > kMaxDuration) throw std::runtime_error(fmt::format("expected seconds, more than 0 and at most {}", kMaxDuration));
         s.duration = *x;
       }},
      {"speed", number(&ScriptSettings::speedKmh, 1, 40, " km/h")},
      {"body_height", number(&ScriptSettings::bodyHeight, 0.5, 2.5, " m")},
      {"jump_distance", number(&ScriptSettings::jumpDistance, 0.05, 10, " m")},
      {"model", choice(&ScriptSettings::model, {"default", "sine", "fourier"})},
      {"camera", choice(&ScriptSettings::camera, {"tracking", "fixed"})},
      {"camera_azimuth", number(&ScriptSettings::cameraAzimuth, -360, 360, " degrees")},
      {"camera_elevation", number(&ScriptSettings::cameraElevation, -89, 89, " degrees")},
      {"camera_view_height", number(&ScriptSettings::cameraViewHeight, 0.1, 1000, " m")},
      {"camera_target",
       [](ScriptSettings& s, std::string_view v) {
         const auto comma = v.find(',');
         const auto trimmed = [](std::string_view x) {
           while (!x.empty() && x.front() == ' ') x.remove_prefix(1);
           while (!x.empty() && x.back() == ' ') x.remove_suffix(1);
           return x;
         };
         const auto x = comma == std::string_view::npos ? std::nullopt : parseNumber(trimmed(v.substr(0, comma)));
         const auto z = comma == std::string_view::npos ? std::nullopt : parseNumber(trimmed(v.substr(comma + 1)));
         if (!x || !z || std::abs(*x) > kMaxCameraTargetM || std::abs(*z) > kMaxCameraTargetM)
           throw std::runtime_error(
               fmt::format("expected x, z: two numbers of metres from {0} to {1}, e.g. 5, -2", -kMaxCameraTargetM, kMaxCameraTargetM));
         s.cameraTarget = std::array<double, 2>{*x, *z};
       }},
      {"camera_follow", choice(&ScriptSettings::cameraFollow, {"world", "heading"})},
      {"seed",
       [](ScriptSettings& s, std::string_view v) {
         std::uint64_t x = 0;
         auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
         if (ec != std::errc() || ptr != v.data() + v.size()) throw std::runtime_error("expected a whole number >= 0");
         s.seed = x;
       }},
  };
  return readers;
}

std::string knownSettings() {
  std::string list;
  for (const auto& [name, reader] : settingReaders()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

void readSetting(const Line& line, std::size_t eq, std::map<std::string, int>& seen, ScriptSettings& settings) {
  std::size_t nameStart = 0;
  while (nameStart < eq && isBlank(line.text[nameStart])) ++nameStart;
  std::size_t nameEnd = eq;
  while (nameEnd > nameStart && isBlank(line.text[nameEnd - 1])) --nameEnd;
  const std::string name(line.text.substr(nameStart, nameEnd - nameStart));
  std::size_t valueStart = eq + 1;
  while (valueStart < line.text.size() && isBlank(line.text[valueStart])) ++valueStart;
  std::size_t valueEnd = line.text.size();
  while (valueEnd > valueStart && isBlank(line.text[valueEnd - 1])) --valueEnd;
  const auto reader = settingReaders().find(name);
  if (reader == settingReaders().end()) line.fail(nameStart, fmt::format("unknown setting '{}' (known: {})", name, knownSettings()));
  if (auto it = seen.find(name); it != seen.end()) line.fail(nameStart, fmt::format("'{}' is already set on line {}", name, it->second));
  seen[name] = line.number;
  if (valueStart >= valueEnd) line.fail(eq, fmt::format("'{}' needs a value", name));
  try {
    reader->second(settings, line.text.substr(valueStart, valueEnd - valueStart));
  } catch (const std::runtime_error& e) {
    line.fail(valueStart, fmt::format("{}: {} (got '{}')", name, e.what(), line.text.substr(valueStart, valueEnd - valueStart)));
  }
}

}  // namespace

Script parseScript(const std::string& rawText, const std::string& file) {
  Script script;
  script.file = file;
  std::string_view text = rawText;
  // An image or a binary given by mistake would otherwise be blamed on its first odd byte.
  if (text.find('\0') != std::string_view::npos)
    throw UserError(SourceLocation{file, 0, 0, {}}, "not a text file (it has NUL bytes): a script is UTF-8 text");
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  // Line endings: LF, CRLF, or CR alone (old Mac editors); each ends one line.
  std::string unified;
  if (text.find('\r') != std::string_view::npos) {
    unified.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] != '\r')
        unified.push_back(text[i]);
      else if (i + 1 >= text.size() || text[i + 1] != '\n')
        unified.push_back('\n');
    }
    text = unified;
  }
  std::map<std::string, int>& seen = script.settingLines;
  double previous = -1.0;
  int number = 0;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    ++number;
    const std::string_view written = text.substr(start, end - start);
    const std::string mapped = halfWidth(written);
    const Line line{file, number, mapped};
    start = end + 1;
    std::string_view body = line.text;
    if (const auto hash = body.find('#'); hash != std::string_view::npos) body = body.substr(0, hash);
    std::size_t first = 0;
    while (first < body.size() && isBlank(body[first])) ++first;
    if (first == body.size()) {
      if (end == text.size()) break;
      continue;
    }
    normaliseInput(written, file, number);  // rejects invalid UTF-8 anywhere on the line, with its byte
    if (const auto eq = body.find('='); eq != std::string_view::npos) {
      readSetting(Line{file, number, body}, eq, seen, script.settings);
      if (end == text.size()) break;
      continue;
    }
    // A timed command: TIME COMMAND...
    std::size_t timeEnd = first;
    while (timeEnd < body.size() && !isBlank(body[timeEnd])) ++timeEnd;
    const std::string_view timeText = body.substr(first, timeEnd - first);
    const bool relative = timeText.front() == '+';
    const auto t = parseNumber(relative ? timeText.substr(1) : timeText);
    if (!t)
      line.fail(first, fmt::format("expected a time in seconds (2.5) or after the previous command (+1.5), or a setting 'name = value'; found '{}'",
                                   timeText));
    if (relative && previous < 0) line.fail(first, "a relative time (+…) needs a command before it");
    const double time = relative ? previous + *t : *t;
    if (time < 0) line.fail(first, fmt::format("time {} is negative", time));
    if (relative && *t <= 0) line.fail(first, fmt::format("a relative time must be more than 0 (got {})", timeText));
    if (time <= previous) line.fail(first, fmt::format("time {} is not after the previous command's {}", time, previous));
    if (time > kMaxDuration) line.fail(first, fmt::format("time {} is beyond the longest script ({} s)", time, kMaxDuration));
    std::size_t commandStart = timeEnd;
    while (commandStart < body.size() && isBlank(body[commandStart])) ++commandStart;
    std::size_t commandEnd = body.size();
    while (commandEnd > commandStart && isBlank(body[commandEnd - 1])) --commandEnd;
    if (commandStart == commandEnd) line.fail(timeEnd, "a time needs a command after it");
    ScriptEvent event;
    event.line = number;
    event.time = time;
    // The command as written (full-width digits and all), for the burn-in and the plan.
    const std::size_t from = byteOfCodePoint(written, codePointsBefore(mapped, commandStart));
    const std::size_t to = byteOfCodePoint(written, codePointsBefore(mapped, commandEnd));
    event.input = std::string(written.substr(from, to - from));
    event.commands = parseCommandText(event.input, SourceLocation{file, number, line.column(commandStart), {}});
    script.events.push_back(std::move(event));
    previous = time;
    if (end == text.size()) break;
  }
  // An empty script would render a figure standing still for the default duration, which is never
  // what an empty or all-comment file meant; a still figure is one command away (0 停止).
  if (script.events.empty())
    throw UserError(SourceLocation{file, number, 1, {}},
                    "the script has no commands: give at least one, as a time and a command (0 走れ, or 0 停止 to stand)");
  // Settings that the chosen camera would ignore are a contradiction, not a preference.
  const auto settingAt = [&](const char* name) { return SourceLocation{file, script.settingLines.at(name), 1, {}}; };
  if (script.settings.camera != "fixed" && script.settingLines.count("camera_target"))
    throw UserError(settingAt("camera_target"), "camera_target is for camera = fixed (the tracking camera looks at the runner)");
  if (script.settings.camera == "fixed" && script.settingLines.count("camera_follow"))
    throw UserError(settingAt("camera_follow"), "camera_follow is for camera = tracking (a fixed camera does not move)");
  if (script.settings.duration && script.events.back().time > *script.settings.duration)
    throw UserError(
        SourceLocation{file, script.events.back().line, 1, {}},
        fmt::format("command at {} s is after the end of the script (duration = {})", script.events.back().time, *script.settings.duration));
  return script;
}

Script loadScript(const std::string& path) { return parseScript(readTextFile(path), path); }

}  // namespace hashire::motion
