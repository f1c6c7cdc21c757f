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
  bool operator==(const ScriptSettings&) const = default;
};

struct ScriptEvent {
  int line = 0;
  double time = 0.0;
  std::string input;              // the command text as written (after the time)
  std::vector<Command> commands;  // one input may hold several (natural language)
  bool operator==(const ScriptEvent&) const = default;
};

struct Script {
  std::string file;
  ScriptSettings settings;
  std::map<std::string, int> settingLines;  // the line each setting was given on
  std::vector<ScriptEvent> events;
};

Script parseScript(const std::string& text, const std::string& file);
Script loadScript(const std::string& path);

}  // namespace hashire::motion
