#include "sequence/timeline_benchmark.h"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/commands/command_parser.h"
#include "sequence/live/live_session.h"
#include "sequence/loaded_script.h"

namespace hashire::sequence {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TimelineBenchResult benchTimeline(const TimelineBenchArgs& args) {
  const LoadedScript loaded = loadScript(args.script, args.modelsDir);
  const motion::Timeline& timeline = loaded.runner({}, "--timeline");  // the live session's: one runner
  const motion::Script& base = timeline.script();
  const double last = base.events.empty() ? 0.0 : base.events.back().time;
  TimelineBenchResult result;
  result.at = args.at < 0.0 ? last + 1.0 : args.at;
  if (!(result.at > last && result.at <= 3600.0))
    throw UserError(SourceLocation{{}, 0, 0, "--at"},
                    fmt::format("must be after the script's last command ({} s) and within the hour (got {})", last, result.at));
  // The script with the command, as the live box enters it: at that time, the film ending later.
  motion::Script later = base;
  motion::ScriptEvent event;
  event.line = static_cast<int>(later.events.size()) + 1;
  event.time = result.at;
  event.input = args.command;
  event.commands = motion::parseCommandText(args.command, SourceLocation{{}, 0, 0, "--command"});
  later.events.push_back(std::move(event));
  later.settings.duration = result.at + kLiveHorizonSeconds;
  result.fromStart = result.resumed = 1e30;
  for (int r = 0; r < args.repeat; ++r) {
    auto start = std::chrono::steady_clock::now();
    const motion::Timeline fresh(later, loaded.runningModel(), loaded.jumpingModel());
    result.fromStart = std::min(result.fromStart, secondsSince(start));
    start = std::chrono::steady_clock::now();
    const motion::Timeline resumed(timeline, later);
    result.resumed = std::min(result.resumed, secondsSince(start));
    result.duration = resumed.duration();
    result.resumedFrom = resumed.resumedFrom();
  }
  return result;
}

}  // namespace hashire::sequence
