#pragma once
// The live session behind `hashire live` (docs/live.md): commands typed while the runner runs, each
// taking effect at the session time it was entered, on the same timeline a film renders. The
// session is a script being written: its settings, the commands so far with their times, and a
// Timeline built from exactly that script (ending a little ahead of the clock). What was seen is
// therefore what `hashire render` makes of the recording, pose for pose.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "motion/timeline/timeline.h"

namespace hashire::sequence {

// The longest command the live box takes (a line of a script is rarely a tenth of it).
constexpr std::size_t kMaxLiveCommandBytes = 500;
// A recording is a script, and a script is at most an hour long.
constexpr double kMaxLiveSessionSeconds = 3600.0;

struct LiveStatus {
  double time = 0.0;  // session seconds
  bool paused = false;
  double speedFactor = 1.0;
  std::size_t commands = 0;  // commands entered so far (the base script's included)
  std::size_t typed = 0;     // of those, typed in this session (since the last restart)
  std::string lastInput;     // the latest command that has come (played or typed), as written; empty before the first
};

struct LiveEntry {
  double time = 0.0;
  std::string input;      // as typed
  std::string canonical;  // what it was read as (motion::canonicalText)
};

class LiveSession {
 public:
  using Clock = std::function<double()>;  // seconds, steadily increasing (tests drive their own)

  // Starts from `base`: its settings, and its commands, which play from session time 0; the clock
  // starts at `startAt` (as if that much had played: a director picks up a long take at its end).
  // The models are the ones every rebuilt timeline uses.
  LiveSession(motion::Script base, motion::RunningModel running, motion::JumpingModel jumping, Clock clock = steadySeconds, double startAt = 0.0);

  // Parses `text` as a script line's command would be (throws UserError with the parser's message,
  // naming "command" as its place) and enters it at the session time now, or 1 ms after the
  // previous command if that is later (commands typed while paused), so that the recording's times
  // increase strictly as a script's must. Returns it as entered: its time, and what it was read as.
  // `warnings`, when given, gets what the timeline says of the command (a jump clamped to the model's
  // range, a turn kept for the next 走れ, …), as a script's line warnings.
  LiveEntry submit(std::string_view text, std::vector<std::string>* warnings = nullptr);

  void pause();
  void resume();
  // Back to time 0 with only the base script's commands; the typed ones are forgotten.
  void restart();
  // Slow motion: the session clock runs at `factor` (0.05 to 4) times the wall clock. It stops at the
  // hour (kMaxLiveSessionSeconds), the longest script.
  void setSpeedFactor(double factor);

  double now() const;
  LiveStatus status() const;
  // The last `count` commands that have come, oldest first: a starting script's up to now, and every
  // typed one (a starting script's later commands are still to come).
  std::vector<LiveEntry> recent(std::size_t count) const;
  // The timeline as of now: valid (equal to the recording's) up to at least now + kLiveLookahead.
  // `commands`, when given, is how many commands that timeline holds: a command is seen once the
  // timeline that has it is built, which is what a frame reports (the count entered runs ahead while
  // it builds).
  std::shared_ptr<const motion::Timeline> timeline(std::size_t* commands = nullptr);
  // The session as a command script: the settings in force, duration = now (or the last typed
  // command, typed while paused), and every command that has come by then, with its time (a starting
  // script's later ones were not seen). `hashire render` of it renders the motion that was seen.
  std::string recording() const;

  static double steadySeconds();

 private:
  void rebuild(std::unique_lock<std::mutex>& lock);  // with the lock held; releases it while building
  double nowLocked() const;
  std::vector<LiveEntry> recentLocked(std::size_t count) const;

  mutable std::mutex mutex_;
  Clock clock_;
  motion::Script script_;                        // the base script's settings and events, then the typed ones
  std::vector<motion::ScriptEvent> baseEvents_;  // the starting script's, as given
  double lastTyped_ = 0.0;                       // the latest time a typed command was entered at (0 before the first)
  std::size_t typed_ = 0;                        // commands typed since the start or the last restart
  motion::RunningModel running_;
  motion::JumpingModel jumping_;
  std::shared_ptr<const motion::Timeline> timeline_;
  std::size_t timelineCommands_ = 0;
  std::uint64_t version_ = 0;  // bumped by every change of script_; a rebuild of an older one is dropped
  double horizon_ = 0.0;       // the duration timeline_ was built for
  // The session clock: sessionAt_ at wall time wallAt_, advancing at factor_ unless paused.
  double sessionAt_ = 0.0, wallAt_ = 0.0, factor_ = 1.0;
  bool paused_ = false;
};

// How far ahead of the clock the timeline reaches, and how much of that is left when it is extended:
// a timeline ends with a cut (its last flight has no landing), so it is rebuilt before the clock gets
// near its end.
constexpr double kLiveHorizonSeconds = 30.0;
constexpr double kLiveLookahead = 10.0;

}  // namespace hashire::sequence
