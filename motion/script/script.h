#pragma once
// A command script: one timed command per line, settings lines, comments (docs/commands.md).
//
//   # a comment                      fps = 24            duration = 12
//   0     走れ                        speed = 10          body_height = 1.70
//   +2.5  大きく加速                  jump_distance = 1.0 seed = 0
//   6     右に45度曲がって             camera = tracking   camera_azimuth = -45 ...
//
// Times are absolute seconds (2.5) or relative to the previous command (+1.5); they must increase.
// Every mistake is a UserError at file:line:column.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion/commands/command.h"

namespace hashire::motion {

struct ScriptSettings {
  double fps = 24.0;
  std::optional<double> duration;  // seconds; default: the last command + 3 s (or the end of its jump)
  double speedKmh = 10.0;          // the speed 走れ starts at
  double bodyHeight = 1.70;
  double jumpDistance = 1.0;        // metres, for 跳躍 without a distance
  std::string model = "default";    // running model form: default (the lower held-out error), sine (the paper's) or fourier
  std::string camera = "tracking";  // tracking or fixed
  double cameraAzimuth = -45.0, cameraElevation = 30.0, cameraViewHeight = 3.0;
  // camera = fixed: the ground point it looks at (x, z metres); by default the middle of the path,
  // framed so that the whole path is in view unless camera_view_height is given.
  std::optional<std::array<double, 2>> cameraTarget;
  // camera = tracking: "world" keeps camera_azimuth in the world; "heading" turns it with the runner,
  // so that the camera stays at the same side of them through every turn.
  std::string cameraFollow = "world";
  std::uint64_t seed = 0;
  // Where the runner stands at 0 s (x, z metres) and the way they face (degrees, counter-clockwise
  // from +X seen from above). In a race, a runner without `start` stands in their lane.
  std::array<double, 2> start{0.0, 0.0};
  double startHeadingDeg = 0.0;
  // The running suit's linear albedo; by default the scene's `body` material (a race gives each
  // runner after the first a colour of its own, kRaceColours).
  std::optional<std::array<double, 3>> colour;
  // A race: the distance between neighbouring lanes (an athletics track's), and the runner a
  // tracking camera follows (empty: it frames them all).
  double laneWidth = 1.22;
  std::string cameraRunner;
  bool operator==(const ScriptSettings&) const = default;
};

struct ScriptEvent {
  int line = 0;
  double time = 0.0;
  std::string input;              // the command text as written (after the time)
  std::vector<Command> commands;  // one input may hold several (natural language)
  bool operator==(const ScriptEvent&) const = default;
};

// A script holds one runner, or a race: blocks that each begin with a line `runner NAME:` and hold
// that runner's settings and commands (docs/races.md). Settings above the first block are the film's
// (fps, duration, camera…) and every runner's defaults (speed, body_height…).
struct Script {
  std::string file;
  ScriptSettings settings;
  std::map<std::string, int> settingLines;  // the line each setting was given on
  std::vector<ScriptEvent> events;
  // A race's runner: their name, and the line of their `runner NAME:`; empty and 0 otherwise.
  std::string runner;
  int runnerLine = 0;
  // A race: each runner's own script (the film's settings with theirs over them, and their
  // commands); this script's events are then empty. Empty for a one-runner script.
  std::vector<Script> runners;

  bool isRace() const { return !runners.empty(); }
};

// The suit colours of a race's runners after the first (who wears the scene's `body`), in order,
// repeating: linear albedos far apart in hue and all lighter than the ground's shadow.
extern const std::array<std::array<double, 3>, 8> kRaceColours;

// Where a race's runner number `lane` (from 0) starts without a `start` of their own: that many
// lane widths to the right of the film's start, across its start heading.
std::array<double, 2> laneStart(const ScriptSettings& film, std::size_t lane);

// The settings only the film as a whole has: a race's runner block cannot set them.
bool isFilmSetting(std::string_view name);

Script parseScript(const std::string& text, const std::string& file);
Script loadScript(const std::string& path);

}  // namespace hashire::motion
