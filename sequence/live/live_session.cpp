#include "sequence/live/live_session.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "base/check.h"
#include "base/user_error.h"
#include "motion/commands/command_parser.h"
#include "motion/commands/text_input.h"

namespace hashire::sequence {

using motion::Script;
using motion::ScriptEvent;

namespace {

// A script line pasted whole ("3.5 走れ", or typed with an input method's full-width digits and
// space): the time is the session's to give, so say that rather than that the line is no command.
void refusePastedScriptLine(const std::string& typed) {
  std::string text;
  try {
    text = motion::toUtf8(motion::normaliseInput(typed));
  } catch (const UserError&) {
    return;
  }
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  std::size_t digits = 0;
  while (digits < text.size() && (std::isdigit(static_cast<unsigned char>(text[digits])) || text[digits] == '.')) ++digits;
  std::size_t rest = digits;
  while (rest < text.size() && text[rest] == ' ') ++rest;
  if (digits == 0 || rest == digits || rest == text.size()) return;
  try {
    motion::parseCommandText(text.substr(rest), SourceLocation{"command", 0, 0, {}});
  } catch (const UserError&) {
    return;  // not a command after a time either: the parser's own message says more
  }
  throw UserError(SourceLocation{"command", 0, 0, {}},
                  fmt::format("the session gives the time (a command takes effect when it is entered): type '{}' alone", text.substr(rest)));
}

}  // namespace

double LiveSession::steadySeconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

LiveSession::LiveSession(Script base, motion::RunningModel running, motion::JumpingModel jumping, Clock clock, double startAt)
    : clock_(std::move(clock)), script_(std::move(base)), baseEvents_(script_.events), running_(std::move(running)), jumping_(std::move(jumping)) {
  // The live timeline ends where this session says, not where the base script did.
  script_.settings.duration.reset();
  script_.settingLines.erase("duration");
  HASHIRE_CHECK(startAt >= 0.0 && startAt <= kMaxLiveSessionSeconds, "a session starts within its hour (got {} s)", startAt);
  sessionAt_ = startAt;
  wallAt_ = clock_();
  std::unique_lock lock(mutex_);
  rebuild(lock);
}

double LiveSession::nowLocked() const { return std::min(paused_ ? sessionAt_ : sessionAt_ + (clock_() - wallAt_) * factor_, kMaxLiveSessionSeconds); }

double LiveSession::now() const {
  std::lock_guard lock(mutex_);
  return nowLocked();
}

void LiveSession::rebuild(std::unique_lock<std::mutex>& lock) {
  Script script = script_;
  // Only as far as the view needs: a starting script's later commands wait beyond the horizon (a
  // command typed among them would otherwise cost the rest of the script).
  const double horizon = nowLocked() + kLiveHorizonSeconds;
  script.settings.duration = horizon;
  const std::uint64_t version = version_;
  const std::size_t commands = script.events.size();
  // The timeline so far agrees with the new one up to the command just entered (or to its end, when
  // only extended): resuming it costs the seconds after that, however long the session has run.
  const std::shared_ptr<const motion::Timeline> earlier = timeline_;
  lock.unlock();
  auto built = earlier ? std::make_shared<const motion::Timeline>(*earlier, std::move(script))
                       : std::make_shared<const motion::Timeline>(std::move(script), running_, jumping_);
  lock.lock();
  if (version != version_) return;  // the script changed meanwhile: that change rebuilds
  timeline_ = std::move(built);
  timelineCommands_ = commands;
  horizon_ = horizon;
}

LiveEntry LiveSession::submit(std::string_view text, std::vector<std::string>* warnings) {
  // What a pipe or a paste adds around a line: a byte order mark, the line's own ending.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  if (text.size() > kMaxLiveCommandBytes)
    throw UserError(SourceLocation{"command", 0, 0, {}}, fmt::format("longer than {} bytes (got {})", kMaxLiveCommandBytes, text.size()));
  // A script line holds one command: no line breaks, and # would start a comment in the recording.
  for (char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == '#' || c == '=')
      throw UserError(SourceLocation{"command", 0, 0, {}}, "a command is one line of text, without control characters, # or =");
  ScriptEvent event;
  event.input = std::string(text);
  try {
    event.commands = motion::parseCommandText(event.input, SourceLocation{"command", 0, 0, {}});
  } catch (const UserError&) {
    refusePastedScriptLine(event.input);
    throw;
  }
  std::unique_lock lock(mutex_);
  // At the time now, among a starting script's commands still to come (they still come); a
  // millisecond after any command at the same moment (typed while paused), as a script's times
  // must increase.
  double time = nowLocked();
  auto at = std::upper_bound(script_.events.begin(), script_.events.end(), time, [](double t, const ScriptEvent& e) { return t < e.time; });
  if (at != script_.events.begin() && time < std::prev(at)->time + 0.001) time = std::prev(at)->time + 0.001;
  while (at != script_.events.end() && at->time <= time) time = at->time + 0.001, ++at;
  if (time > kMaxLiveSessionSeconds)
    throw UserError(SourceLocation{"command", 0, 0, {}}, "the session is an hour long, the longest script: restart it, or render the recording");
  event.time = time;
  event.line = static_cast<int>(at - script_.events.begin()) + 1;
  const LiveEntry entered{time, event.input, motion::canonicalText(event.commands)};
  lastTyped_ = time;
  ++typed_;
  const auto index = at - script_.events.begin();
  script_.events.insert(at, std::move(event));
  for (std::size_t i = 0; i < script_.events.size(); ++i) script_.events[i].line = static_cast<int>(i) + 1;
  ++version_;
  rebuild(lock);
  // The command's line in the timeline's script (best effort: a command entered meanwhile by another
  // client may have moved it; then its warnings are another's, and none is better than those).
  const int line = static_cast<int>(index) + 1;
  if (warnings && timeline_ && timelineCommands_ == script_.events.size())
    for (const motion::TimelineWarning& w : timeline_->warnings())
      if (w.line == line) warnings->push_back(w.message);
  return entered;
}

void LiveSession::pause() {
  std::lock_guard lock(mutex_);
  if (paused_) return;
  sessionAt_ = nowLocked();
  paused_ = true;
}

void LiveSession::resume() {
  std::lock_guard lock(mutex_);
  if (!paused_) return;
  wallAt_ = clock_();
  paused_ = false;
}

void LiveSession::restart() {
  std::unique_lock lock(mutex_);
  // The starting script's commands as they were (typed ones stand among them, so not a prefix).
  script_.events = baseEvents_;
  lastTyped_ = 0.0, typed_ = 0;
  sessionAt_ = 0.0;
  wallAt_ = clock_();
  ++version_;
  rebuild(lock);
}

void LiveSession::setSpeedFactor(double factor) {
  if (!(factor >= 0.05 && factor <= 4.0))
    throw UserError(SourceLocation{"speed factor", 0, 0, {}}, fmt::format("must be from 0.05 to 4 (got {})", factor));
  std::lock_guard lock(mutex_);
  sessionAt_ = nowLocked();
  wallAt_ = clock_();
  factor_ = factor;
}

LiveStatus LiveSession::status() const {
  std::lock_guard lock(mutex_);
  const std::vector<LiveEntry> last = recentLocked(1);
  return {nowLocked(), paused_, factor_, script_.events.size(), typed_, last.empty() ? std::string() : last.back().input};
}

std::vector<LiveEntry> LiveSession::recentLocked(std::size_t count) const {
  // Come by now: every event up to the session time, or to the last typed command (typed while
  // paused, a millisecond apart, they may stand just after it). Events are in time order.
  const double by = std::max(nowLocked(), lastTyped_);
  const auto end = std::upper_bound(script_.events.begin(), script_.events.end(), by, [](double t, const ScriptEvent& e) { return t < e.time; });
  const auto begin = end - std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(count), end - script_.events.begin());
  std::vector<LiveEntry> out;
  for (auto e = begin; e != end; ++e) out.push_back({e->time, e->input, motion::canonicalText(e->commands)});
  return out;
}

std::vector<LiveEntry> LiveSession::recent(std::size_t count) const {
  std::lock_guard lock(mutex_);
  return recentLocked(count);
}

std::shared_ptr<const motion::Timeline> LiveSession::timeline(std::size_t* commands) {
  std::unique_lock lock(mutex_);
  if (nowLocked() > horizon_ - kLiveLookahead) {
    ++version_;  // the same script, further: nothing else may replace it meanwhile
    rebuild(lock);
  }
  if (commands) *commands = timelineCommands_;
  return timeline_;
}

std::string LiveSession::recording() const {
  std::lock_guard lock(mutex_);
  const auto& s = script_.settings;
  std::string out = "# A hashire live session: `hashire render` of this file renders the motion that was seen.\n";
  out += fmt::format("fps = {}\nspeed = {}\nbody_height = {}\njump_distance = {}\nmodel = {}\n", s.fps, s.speedKmh, s.bodyHeight, s.jumpDistance,
                     s.model);
  out += fmt::format("camera = {}\ncamera_azimuth = {}\ncamera_elevation = {}\n", s.camera, s.cameraAzimuth, s.cameraElevation);
  // Only if it was set: a fixed camera without it frames the whole path.
  if (script_.settingLines.count("camera_view_height")) out += fmt::format("camera_view_height = {}\n", s.cameraViewHeight);
  if (s.camera == "fixed" && s.cameraTarget) out += fmt::format("camera_target = {}, {}\n", (*s.cameraTarget)[0], (*s.cameraTarget)[1]);
  if (s.camera != "fixed") out += fmt::format("camera_follow = {}\n", s.cameraFollow);
  out += fmt::format("seed = {}\n", s.seed);
  // The film lasts as long as the session so far (and at least to its last typed command), an hour at
  // most, and holds the commands that came by then.
  const double end = std::max({nowLocked(), lastTyped_, 0.001});
  out += fmt::format("duration = {}\n", std::min(end, kMaxLiveSessionSeconds));
  std::size_t written = 0;
  for (const ScriptEvent& e : script_.events)
    if (e.time <= end) out += fmt::format("{} {}\n", e.time, e.input), ++written;
  // A script needs a command: a session in which nothing came is a figure standing.
  if (written == 0) out += "0 停止  # nothing was typed\n";
  return out;
}

}  // namespace hashire::sequence
