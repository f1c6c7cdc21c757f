// hashire plan SCRIPT [--json] | hashire plan --command TEXT [--json]: parses and simulates without
// rendering. --json prints exactly one JSON object (docs/commands.md); errors go to stderr only.

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "motion/commands/command_parser.h"
#include "motion/timeline/timeline.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

using namespace hashire::motion;
using nlohmann::ordered_json;

struct Args {
  std::string script;
  std::string command;
  bool json = false;
  std::string models = kDefaultModelDir;
};

ordered_json eventJson(int line, double time, const std::string& input, const Command& c) {
  ordered_json e = {{"line", line}, {"time_s", time}, {"input", input}, {"command", kindName(c.kind)}};
  switch (c.kind) {
    case CommandKind::kTurn: e["degrees"] = c.degrees; break;
    case CommandKind::kSpeed: e["delta_kmh"] = c.deltaKmh; break;
    case CommandKind::kSetSpeed: e["speed_kmh"] = c.speedKmh; break;
    case CommandKind::kJump:
      if (c.distanceM > 0) e["distance_m"] = c.distanceM;
      if (c.manner != Manner::kPlain) e["manner"] = mannerName(c.manner);
      break;
    case CommandKind::kStop:
      if (c.manner != Manner::kPlain) e["manner"] = mannerName(c.manner);
      break;
    default: break;
  }
  e["canonical"] = canonicalText(c);
  return e;
}

// To `digits` decimals, as the nearest double (so that JSON prints 10.181, not 10.181000000000001).
double rounded(double x, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(x * scale) / scale;
}

int planCommand(const Args& a) {
  const auto commands = parseCommandText(a.command, SourceLocation{"--command", 0, 0, {}});
  if (a.json) {
    ordered_json out = {{"input", a.command}, {"events", ordered_json::array()}};
    for (const auto& c : commands) out["events"].push_back(eventJson(0, 0.0, a.command, c));
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("{} → {}\n", a.command, canonicalText(commands));
  }
  return 0;
}

// One runner's events, warnings and frames as JSON members (without braces), the frames streamed
// as they are made (an hour at 240 fps is 864 000 of them), not gathered into one document first.
void printRunnerJson(const Timeline& timeline, ordered_json head) {
  const Script& script = timeline.script();
  const double fps = script.settings.fps;
  head["events"] = ordered_json::array();
  for (const auto& e : script.events)
    for (const auto& c : e.commands) head["events"].push_back(eventJson(e.line, e.time, e.input, c));
  head["warnings"] = ordered_json::array();
  for (const auto& w : timeline.warnings()) head["warnings"].push_back({{"line", w.line}, {"message", w.message}});
  std::string text = head.dump();
  text.pop_back();  // the closing brace: the frames come before it
  fmt::print("{},\"frames\":[", text);
  for (int f = 0; f < timeline.frameCount(); ++f) {
    const double t = f / fps;
    const MotionState s = timeline.stateAt(t);
    const BodyPose pose = timeline.poseAt(t);
    ordered_json angles = ordered_json::object();
    for (int i = 0; i < kAngleCount; ++i) angles[std::string(kAngleNames[i])] = rounded(pose.right[i], 3);
    const ordered_json frame = {{"frame", f},
                                {"time_s", t},
                                {"state", motion::englishName(s.state)},
                                {"speed_kmh", rounded(s.speedKmh, 3)},
                                {"heading_deg", rounded(s.heading * 180.0 / std::numbers::pi, 3)},
                                {"root", {rounded(pose.root.x, 4), rounded(pose.root.y, 4), rounded(pose.root.z, 4)}},
                                {"angles_deg", angles}};
    fmt::print("{}{}", f > 0 ? "," : "", frame.dump());
  }
  fmt::print("]}}");
}

void printRunnerText(const Timeline& timeline, const char* indent) {
  const Script& script = timeline.script();
  for (const auto& e : script.events)
    fmt::print("{}  line {:>3}  {:7.2f} s  {}  →  {}\n", indent, e.line, e.time, e.input, canonicalText(e.commands));
  for (const auto& w : timeline.warnings()) fmt::print("{}  warning (line {}): {}\n", indent, w.line, w.message);
  fmt::print("{}  {:>7} {:>9} {:>8} {:>8} {:>8} {:>8}\n", indent, "time", "state", "km/h", "heading", "x", "z");
  for (double t = 0.0; t <= timeline.duration() + 1e-9; t += 0.5) {
    const MotionState s = timeline.stateAt(t);
    fmt::print("{}  {:7.2f} {:>9} {:8.2f} {:8.1f} {:8.2f} {:8.2f}\n", indent, t, motion::englishName(s.state), s.speedKmh,
               s.heading * 180.0 / std::numbers::pi, s.position.x, s.position.z);
  }
}

// A suit's linear albedo, or null for the scene's `body`.
ordered_json suitJson(const std::optional<std::array<double, 3>>& colour) {
  return colour ? ordered_json{(*colour)[0], (*colour)[1], (*colour)[2]} : ordered_json(nullptr);
}

int planScript(const Args& a) {
  const LoadedScript loaded = loadScript(a.script, a.models);
  const Script& script = loaded.script();
  const motion::Race& race = loaded.race;
  const double fps = script.settings.fps;
  const int frames = race.frameCount();

  if (a.json) {
    // One JSON object: a race's runners each as one runner's script is.
    ordered_json head;
    head["fps"] = fps;
    head["duration_s"] = race.duration();
    if (race.solo()) {
      printRunnerJson(race[0], head);
    } else {
      fmt::print("{},\"runners\":[", head.dump().substr(0, head.dump().size() - 1));
      for (std::size_t i = 0; i < race.size(); ++i) {
        if (i > 0) fmt::print(",");
        const Script& own = race[i].script();
        printRunnerJson(race[i], ordered_json{{"name", own.runner},
                                              {"line", own.runnerLine},
                                              {"speed_kmh", own.settings.speedKmh},
                                              {"body_height_m", own.settings.bodyHeight},
                                              {"start_xz", {own.settings.start[0], own.settings.start[1]}},
                                              {"start_heading_deg", own.settings.startHeadingDeg},
                                              {"colour", suitJson(motion::raceColour(race[i], i))}});
      }
      fmt::print("]}}");
    }
    fmt::print("\n");
    return 0;
  }
  if (race.solo()) {
    fmt::print("{}: {} events, {:.2f} s at {} fps ({} frames), model {}\n", a.script, script.events.size(), race.duration(), fps, frames,
               script.settings.model);
    printRunnerText(race[0], "");
    return 0;
  }
  fmt::print("{}: a race of {} runner{}, {:.2f} s at {} fps ({} frames), model {}\n", a.script, race.size(), race.size() == 1 ? "" : "s",
             race.duration(), fps, frames, script.settings.model);
  for (std::size_t i = 0; i < race.size(); ++i) {
    const Script& own = race[i].script();
    const auto colour = motion::raceColour(race[i], i);
    fmt::print("runner {} (line {}): {} events, {} km/h, {:.2f} m tall, starts at ({:.2f}, {:.2f}) facing {:.0f}°, suit {}\n", own.runner,
               own.runnerLine, own.events.size(), own.settings.speedKmh, own.settings.bodyHeight, own.settings.start[0], own.settings.start[1],
               own.settings.startHeadingDeg,
               colour ? fmt::format("{:.3f}, {:.3f}, {:.3f}", (*colour)[0], (*colour)[1], (*colour)[2]) : "the scene's body");
    printRunnerText(race[i], "  ");
  }
  return 0;
}

}  // namespace

Runner addPlan(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("plan", "parse and simulate a command script without rendering");
  auto* script = cmd->add_option("script", args->script, "command script");
  cmd->add_option("--command", args->command, "parse one input instead of a script")->excludes(script);
  cmd->add_flag("--json", args->json, "print exactly one JSON object");
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  return [cmd, args] {
    if (!cmd->parsed()) return -1;
    if (cmd->count("--command") > 0) return planCommand(*args);
    if (args->script.empty()) throw UserError("give a SCRIPT or --command TEXT");
    return planScript(*args);
  };
}

}  // namespace hashire::tools
