#include "motion/script/script.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "base/text_file.h"
#include "base/user_error.h"
#include "motion/commands/command_parser.h"
#include "motion/commands/text_input.h"

namespace hashire::motion {

namespace {

constexpr double kMaxDuration = 3600.0;         // an hour of film; longer scripts are almost surely typos
constexpr double kMaxCameraTargetM = 100000.0;  // 100 km: beyond any hour's run
// Where a runner may start: the renderer traces in single precision, whose shadows fray tens of
// kilometres out (a floating origin would lift this).
constexpr double kMaxStartM = 10000.0;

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

// `count` numbers separated by commas, blanks around each allowed.
std::optional<std::vector<double>> numberList(std::string_view v, std::size_t count) {
  std::vector<double> values;
  for (std::size_t from = 0;;) {
    const std::size_t comma = std::min(v.find(',', from), v.size());
    std::string_view item = v.substr(from, comma - from);
    while (!item.empty() && isBlank(item.front())) item.remove_prefix(1);
    while (!item.empty() && isBlank(item.back())) item.remove_suffix(1);
    const auto x = parseNumber(item);
    if (!x) return std::nullopt;
    values.push_back(*x);
    if (comma == v.size()) break;
    from = comma + 1;
  }
  if (values.size() != count) return std::nullopt;
  return values;
}

// #RRGGBB as a designer picks it (sRGB), as the linear albedo the renderer takes.
std::optional<std::array<double, 3>> hexColour(std::string_view v) {
  if (v.size() != 7 || v[0] != '#') return std::nullopt;
  std::array<double, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c) {
    unsigned byte = 0;
    const auto [ptr, ec] = std::from_chars(v.data() + 1 + 2 * c, v.data() + 3 + 2 * c, byte, 16);
    if (ec != std::errc() || ptr != v.data() + 3 + 2 * c) return std::nullopt;
    const double e = byte / 255.0;
    rgb[c] = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
  }
  return rgb;
}

// A runner's name stands in file names, EXR metadata and object names (`NAME/r_thigh`).
constexpr std::size_t kMaxRunnerNameBytes = 32;
constexpr const char* kRunnerNameRule = "a runner's name is a letter or digit, then letters, digits, '_', '-' or '.' (no blanks)";
bool isRunnerName(std::string_view v) {
  if (v.empty() || v.size() > kMaxRunnerNameBytes) return false;
  if (const auto first = static_cast<unsigned char>(v.front()); !(std::isalnum(first) || first >= 0x80)) return false;
  for (char c : v) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '-' || c == '.' || u >= 0x80)) return false;  // any non-ASCII letter (太郎)
  }
  return true;
}
// Why `v` cannot be a runner's name.
std::string runnerNameProblem(std::string_view v) {
  if (v.size() > kMaxRunnerNameBytes)
    return fmt::format("a runner's name is at most {} bytes (got '{}', {} bytes)", kMaxRunnerNameBytes, v, v.size());
  return fmt::format("{} (got '{}')", kRunnerNameRule, v);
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
         const auto xz = numberList(v, 2);
         if (!xz || std::abs((*xz)[0]) > kMaxCameraTargetM || std::abs((*xz)[1]) > kMaxCameraTargetM)
           throw std::runtime_error(
               fmt::format("expected x, z: two numbers of metres from {0} to {1}, e.g. 5, -2", -kMaxCameraTargetM, kMaxCameraTargetM));
         s.cameraTarget = std::array<double, 2>{(*xz)[0], (*xz)[1]};
       }},
      {"camera_follow", choice(&ScriptSettings::cameraFollow, {"world", "heading"})},
      {"camera_runner",
       [](ScriptSettings& s, std::string_view v) {
         if (!isRunnerName(v)) throw std::runtime_error(runnerNameProblem(v));
         s.cameraRunner = std::string(v);
       }},
      {"lane_width", number(&ScriptSettings::laneWidth, 0.3, 100, " m")},
      {"start",
       [](ScriptSettings& s, std::string_view v) {
         const auto xz = numberList(v, 2);
         if (!xz || std::abs((*xz)[0]) > kMaxStartM || std::abs((*xz)[1]) > kMaxStartM)
           throw std::runtime_error(fmt::format("expected x, z: two numbers of metres from {0} to {1}, e.g. 0, 2.44", -kMaxStartM, kMaxStartM));
         s.start = {(*xz)[0], (*xz)[1]};
       }},
      {"start_heading", number(&ScriptSettings::startHeadingDeg, -360, 360, " degrees")},
      {"colour",
       [](ScriptSettings& s, std::string_view v) {
         if (const auto hex = hexColour(v)) {
           s.colour = *hex;
           return;
         }
         const auto rgb = numberList(v, 3);
         if (!rgb || std::any_of(rgb->begin(), rgb->end(), [](double c) { return c < 0.0 || c > 1.0; }))
           throw std::runtime_error("expected a linear albedo r, g, b of three numbers from 0 to 1 (0.2, 0.4, 0.8) or an sRGB #RRGGBB");
         s.colour = std::array<double, 3>{(*rgb)[0], (*rgb)[1], (*rgb)[2]};
       }},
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

// Reads `name = value` into `settings`; `seen` holds the settings already given where this one
// stands (the film's lines, or a runner's block), `block` names that block's runner if any.
std::string readSetting(const Line& line, std::size_t eq, std::map<std::string, int>& seen, ScriptSettings& settings, const std::string* block) {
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
  if (block && isFilmSetting(name))
    line.fail(nameStart, fmt::format("'{}' is the film's, not runner {}'s: set it above the first 'runner NAME:' line", name, *block));
  if (auto it = seen.find(name); it != seen.end()) line.fail(nameStart, fmt::format("'{}' is already set on line {}", name, it->second));
  seen[name] = line.number;
  if (valueStart >= valueEnd) line.fail(eq, fmt::format("'{}' needs a value", name));
  try {
    reader->second(settings, line.text.substr(valueStart, valueEnd - valueStart));
  } catch (const std::runtime_error& e) {
    line.fail(valueStart, fmt::format("{}: {} (got '{}')", name, e.what(), line.text.substr(valueStart, valueEnd - valueStart)));
  }
  return name;
}

// `runner NAME:` (the body of a line, comment removed): the name and its byte offset, or nullopt when
// the line is something else. A line that begins with the word but is not a block's head fails.
std::optional<std::pair<std::string, std::size_t>> runnerHead(const Line& line, std::string_view body, std::size_t first) {
  constexpr std::string_view kWord = "runner";
  if (body.substr(first, kWord.size()) != kWord || (first + kWord.size() < body.size() && !isBlank(body[first + kWord.size()]))) return std::nullopt;
  std::size_t nameStart = first + kWord.size();
  while (nameStart < body.size() && isBlank(body[nameStart])) ++nameStart;
  std::size_t end = body.size();
  while (end > nameStart && isBlank(body[end - 1])) --end;
  if (end == nameStart || body[end - 1] != ':')
    line.fail(first, "a runner's block begins with a line of its own, 'runner NAME:' (a name, then a colon, then nothing but a comment)");
  std::size_t nameEnd = end - 1;
  while (nameEnd > nameStart && isBlank(body[nameEnd - 1])) --nameEnd;
  const std::string_view name = body.substr(nameStart, nameEnd - nameStart);
  if (!isRunnerName(name)) line.fail(nameStart, runnerNameProblem(name));
  return std::pair{std::string(name), nameStart};
}

// Where a line's comment begins ('#'), or npos. A colour's #RRGGBB is its value, not a comment.
std::size_t commentStart(std::string_view body) {
  const std::size_t hash = body.find('#');
  if (hash == std::string_view::npos) return hash;
  std::string_view before = body.substr(0, hash);
  while (!before.empty() && isBlank(before.back())) before.remove_suffix(1);
  if (before.empty() || before.back() != '=') return hash;
  before.remove_suffix(1);
  while (!before.empty() && isBlank(before.back())) before.remove_suffix(1);
  const bool colour =
      before.size() >= 6 && before.substr(before.size() - 6) == "colour" && (before.size() == 6 || isBlank(before[before.size() - 7]));
  // `colour = #…` up to the next blank is the value, even mistyped (#12345), so that its error is
  // about the colour and not a missing value.
  if (!colour || hash + 1 >= body.size() || isBlank(body[hash + 1])) return hash;
  std::size_t end = hash + 1;
  while (end < body.size() && !isBlank(body[end])) ++end;
  return body.find('#', end);
}

// A race's runner without `start` stands in lane k: k lanes to the right of the film's start,
// facing the film's start heading.
void placeInLane(Script& runner, const ScriptSettings& film, std::size_t lane) {
  if (runner.settingLines.count("start") && runner.settingLines.at("start") >= runner.runnerLine) return;  // their own
  runner.settings.start = laneStart(film, lane);
}

// What every script, and every runner's, must satisfy once read.
void checkCommands(const Script& script, const std::string& file, int lastLine) {
  if (script.events.empty() && !script.runner.empty())
    throw UserError(
        SourceLocation{file, script.runnerLine, 1, {}},
        fmt::format("runner {} has no commands: give at least one below 'runner {}:' (0 走れ, or 0 停止 to stand)", script.runner, script.runner));
  // An empty script would render a figure standing still for the default duration, which is never
  // what an empty or all-comment file meant; a still figure is one command away (0 停止).
  if (script.events.empty())
    throw UserError(SourceLocation{file, lastLine, 1, {}},
                    "the script has no commands: give at least one, as a time and a command (0 走れ, or 0 停止 to stand)");
  if (script.settings.duration && script.events.back().time > *script.settings.duration)
    throw UserError(
        SourceLocation{file, script.events.back().line, 1, {}},
        fmt::format("command at {} s is after the end of the script (duration = {})", script.events.back().time, *script.settings.duration));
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
  // Where lines go: the script itself, or the runner block being read (and that block's own lines).
  Script* target = &script;
  std::map<std::string, int> blockLines;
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
    if (const auto hash = commentStart(body); hash != std::string_view::npos) body = body.substr(0, hash);
    std::size_t first = 0;
    while (first < body.size() && isBlank(body[first])) ++first;
    if (first == body.size()) {
      if (end == text.size()) break;
      continue;
    }
    normaliseInput(written, file, number);  // rejects invalid UTF-8 anywhere on the line, with its byte
    if (const auto head = runnerHead(Line{file, number, body}, body, first)) {
      if (!script.events.empty())
        throw UserError(SourceLocation{file, script.events.front().line, 1, {}},
                        fmt::format("this command belongs to no runner: in a race (a 'runner NAME:' block begins on line {}) every command stands in "
                                    "a runner's block",
                                    number));
      for (const auto& r : script.runners)
        if (r.runner == head->first) line.fail(head->second, fmt::format("runner {} already has a block, on line {}", r.runner, r.runnerLine));
      Script runner;
      runner.file = file;
      runner.settings = script.settings;  // the film's, and its defaults for every runner
      runner.settingLines = script.settingLines;
      runner.runner = head->first;
      runner.runnerLine = number;
      script.runners.push_back(std::move(runner));
      target = &script.runners.back();
      blockLines.clear();
      previous = -1.0;
      if (end == text.size()) break;
      continue;
    }
    if (const auto eq = body.find('='); eq != std::string_view::npos) {
      const bool inBlock = target != &script;
      const std::string name = readSetting(Line{file, number, body}, eq, inBlock ? blockLines : script.settingLines, target->settings,
                                           inBlock ? &target->runner : nullptr);
      target->settingLines[name] = number;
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
    target->events.push_back(std::move(event));
    previous = time;
    if (end == text.size()) break;
  }
  if (script.runners.empty()) checkCommands(script, file, number);
  for (auto& runner : script.runners) checkCommands(runner, file, number);
  // Settings that the chosen camera would ignore are a contradiction, not a preference.
  const auto settingAt = [&](const char* name) { return SourceLocation{file, script.settingLines.at(name), 1, {}}; };
  const ScriptSettings& film = script.settings;
  if (film.camera != "fixed" && script.settingLines.count("camera_target"))
    throw UserError(settingAt("camera_target"), "camera_target is for camera = fixed (the tracking camera looks at the runner)");
  if (film.camera == "fixed" && script.settingLines.count("camera_follow"))
    throw UserError(settingAt("camera_follow"), "camera_follow is for camera = tracking (a fixed camera does not move)");
  for (const char* raceOnly : {"lane_width", "camera_runner"})
    if (!script.isRace() && script.settingLines.count(raceOnly))
      throw UserError(settingAt(raceOnly), fmt::format("{} is for a race, a script of 'runner NAME:' blocks", raceOnly));
  if (!film.cameraRunner.empty()) {
    if (film.camera == "fixed") throw UserError(settingAt("camera_runner"), "camera_runner is for camera = tracking (a fixed camera follows no one)");
    if (std::none_of(script.runners.begin(), script.runners.end(), [&](const Script& r) { return r.runner == film.cameraRunner; }))
      throw UserError(settingAt("camera_runner"), fmt::format("camera_runner = {} names no runner of the race", film.cameraRunner));
  }
  if (script.isRace() && film.cameraFollow == "heading" && film.cameraRunner.empty())
    throw UserError(settingAt("camera_follow"), "camera_follow = heading turns with one runner: name them with camera_runner");
  for (std::size_t k = 0; k < script.runners.size(); ++k) placeInLane(script.runners[k], film, k);
  return script;
}

const std::array<std::array<double, 3>, 8> kRaceColours = {{
    {0.14, 0.30, 0.62},  // blue
    {0.58, 0.52, 0.10},  // ochre
    {0.16, 0.48, 0.22},  // green
    {0.52, 0.16, 0.42},  // plum
    {0.10, 0.46, 0.50},  // teal
    {0.66, 0.20, 0.16},  // red
    {0.60, 0.60, 0.58},  // pale grey
    {0.36, 0.22, 0.60},  // violet
}};

std::array<double, 2> laneStart(const ScriptSettings& film, std::size_t lane) {
  const double h = film.startHeadingDeg * std::numbers::pi / 180.0;
  const double offset = film.laneWidth * static_cast<double>(lane);
  return {film.start[0] + offset * std::sin(h), film.start[1] + offset * std::cos(h)};  // the body's right: +Z at heading 0
}

bool isFilmSetting(std::string_view name) {
  static constexpr std::array<std::string_view, 12> kFilm = {
      "fps",           "duration",      "model",      "camera", "camera_azimuth", "camera_elevation", "camera_view_height", "camera_target",
      "camera_follow", "camera_runner", "lane_width", "seed"};
  return std::find(kFilm.begin(), kFilm.end(), name) != kFilm.end();
}

Script loadScript(const std::string& path) { return parseScript(readTextFile(path), path); }

}  // namespace hashire::motion
