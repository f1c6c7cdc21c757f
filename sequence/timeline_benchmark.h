#pragma once
// `hashire bench --timeline SCRIPT`: what a command costs the live session late in a long one. The
// script's timeline is built from the start, and again resumed from it with one more command
// (motion::Timeline(earlier, script), what the live session does at every command), both ending
// kLiveHorizonSeconds after the command as the live session's timeline does; each is run
// `repeat` times, interleaved so that the shared machine's load hits both alike, and the best of each
// kept.

#include <string>

#include "sequence/model_loading.h"

namespace hashire::sequence {

struct TimelineBenchArgs {
  std::string script, modelsDir = kDefaultModelDir, command = "045右折";
  double at = -1.0;  // when the command is entered (s); < 0: a second after the script's last command
  int repeat = 3;
};

struct TimelineBenchResult {
  double at = 0.0;           // the command's time
  double duration = 0.0;     // of the timeline with it
  double resumedFrom = 0.0;  // the checkpoint the resumed build started at (s)
  double fromStart = 0.0;    // best build from the start (s)
  double resumed = 0.0;      // best resumed build (s)
};

// Throws UserError for a bad script or command, or a time outside the script.
TimelineBenchResult benchTimeline(const TimelineBenchArgs& args);

}  // namespace hashire::sequence
