#pragma once
// A command script ready to become a film: its text as read, the models it asks for, and the timeline
// they make. It owns everything (the timeline keeps its own script and models), so it can be moved
// and kept. What decides the motion is here too, as bytes: the script's text and the model files'
// FNV-1a hashes, for the resolved settings (`--resume` redoes a frame whose models were refitted).

#include <string>

#include "motion/race/race.h"

namespace hashire::sequence {

struct LoadedScript {
  std::string path;  // as given: stamped on frames, named in messages
  std::string text;  // the script as read
  std::string modelsDir;
  std::string runningForm;                         // what the script's `model` resolved to: "sine" or "fourier"
  std::string runningModelHash, jumpingModelHash;  // FNV-1a 64 of each model file's bytes
  motion::Race race;                               // one runner, or a race script's several

  // The script as read, with the film's settings (and a one-runner script's commands).
  const motion::Script& script() const { return race.film(); }
  const motion::RunningModel& runningModel() const { return race[0].runningModel(); }
  const motion::JumpingModel& jumpingModel() const { return race[0].jumpingModel(); }
  // The one runner a command that takes one (live, analyze, export --bvh) works on: the only one, or
  // in a race the one `name` names. Throws UserError naming the script (and `option`) otherwise.
  const motion::Timeline& runner(const std::string& name, const std::string& option) const;
};

// Reads and parses the script at `path` and loads the models it asks for from `modelsDir`. Throws
// UserError naming the file, line and column.
LoadedScript loadScript(const std::string& path, const std::string& modelsDir);
// The same script and models with other settings (a sweep's variant).
LoadedScript withSettings(const LoadedScript& base, const motion::ScriptSettings& settings);

// A script of one runner as a one-runner script: a race of one block becomes its runner's script
// (unnamed); anything else is returned as it is. For the commands that drive one runner (live, sweep).
LoadedScript oneRunner(LoadedScript loaded);

// FNV-1a 64 of the bytes, as 16 hex digits.
std::string fnv1a(const std::string& bytes);

}  // namespace hashire::sequence
