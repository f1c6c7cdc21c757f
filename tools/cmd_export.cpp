// hashire export SCRIPT --geometry out.json --time T: the capsule scene of one instant in the
// geometry schema (docs/geometry.md), so that `hashire render-geometry` reproduces that frame.

#include <cmath>

#include <fmt/format.h>

#include "base/user_error.h"
#include "geometry/scene_json.h"
#include "tools/model_loading.h"
#include "tools/script_scene.h"
#include "tools/subcommands.h"
#include "tools/text_output.h"

namespace hashire::tools {

namespace {

struct Args {
  std::string script, geometry;
  double time = 0.0;
  std::string models = kDefaultModelDir;
};

int run(const Args& a) {
  if (a.geometry.empty()) throw UserError("give --geometry OUT.json (BVH export: issue 5, not yet)");
  if (!std::isfinite(a.time) || a.time < 0) throw UserError(SourceLocation{{}, 0, 0, "--time"}, "must be a time in seconds >= 0");
  const motion::Script script = motion::loadScript(a.script);
  const motion::RunningModel running = loadRunningModel(a.models, script.settings.model);
  const motion::JumpingModel jumping = loadJumpingModel(a.models);
  const motion::Timeline timeline(script, running, jumping);
  if (a.time > timeline.duration())
    throw UserError(SourceLocation{{}, 0, 0, "--time"}, fmt::format("the script ends at {:.3f} s (got {})", timeline.duration(), a.time));
  writeTextAtomically(a.geometry, sceneToJson(frameScene(timeline, a.time)));
  return 0;
}

}  // namespace

Runner addExport(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("export", "write one instant of a script as scene JSON (for render-geometry)");
  cmd->add_option("script", args->script, "command script")->required();
  cmd->add_option("--geometry", args->geometry, "output scene JSON");
  cmd->add_option("--time", args->time, "seconds into the script")->capture_default_str();
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
