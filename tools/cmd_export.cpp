// hashire export SCRIPT [--geometry out.json --time T] [--bvh out.bvh]:
// --geometry: the capsule scene of one instant in the geometry schema (docs/geometry.md), so that
//   `hashire render-geometry` reproduces that frame;
// --bvh: the whole motion (a race's runner's, --runner NAME) as a BVH file (docs/motion.md, "BVH export"), one frame per rendered frame,
//   for Blender and other animation tools.

#include <cmath>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "geometry/scene_json.h"
#include "motion/bvh/bvh_writer.h"
#include "motion/timeline/timeline_bvh.h"
#include "sequence/frame_scene.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

struct Args {
  std::string script, geometry, bvh;
  std::string runner;  // a race's, for --bvh
  double time = 0.0;
  bool timeGiven = false;
  std::string models = kDefaultModelDir;
};

int run(const Args& a) {
  if (a.geometry.empty() && a.bvh.empty()) throw UserError("give --geometry OUT.json, --bvh OUT.bvh or both");
  // A BVH holds every frame: a --time for it alone would silently do nothing.
  if (a.timeGiven && a.geometry.empty()) throw UserError(SourceLocation{{}, 0, 0, "--time"}, "applies only to --geometry (a BVH holds every frame)");
  if (!std::isfinite(a.time) || a.time < 0)
    throw UserError(SourceLocation{{}, 0, 0, "--time"}, fmt::format("must be a time in seconds >= 0 (got {})", a.time));
  if (!a.runner.empty() && a.bvh.empty()) throw UserError(SourceLocation{{}, 0, 0, "--runner"}, "applies only to --bvh (a scene holds every runner)");
  const LoadedScript loaded = loadScript(a.script, a.models);
  const auto& runners = loaded.race.runners();
  if (!a.geometry.empty() && a.time > loaded.race.duration())
    throw UserError(SourceLocation{{}, 0, 0, "--time"}, fmt::format("the script ends at {:.3f} s (got {})", loaded.race.duration(), a.time));
  const std::string geometry = a.geometry.empty() ? std::string() : sceneToJson(frameScene(runners, FrameCamera(runners, kDefaultAspect), a.time));
  // A BVH is one skeleton: a race's runner is chosen by name.
  const std::string bvh = a.bvh.empty() ? std::string() : motion::writeBvh(motion::timelineToBvh(loaded.runner(a.runner, "--runner")));
  // Both outputs' folders are checked (and made) before either is written: an error writes nothing.
  for (const std::string* path : {&a.geometry, &a.bvh})
    if (!path->empty()) ensureOutputFolder(*path);
  if (!a.geometry.empty()) writeFileAtomically(a.geometry, geometry);
  if (!a.bvh.empty()) writeFileAtomically(a.bvh, bvh);
  return 0;
}

}  // namespace

Runner addExport(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("export", "write a script's motion as BVH (--bvh), or one instant as scene JSON for render-geometry (--geometry)");
  cmd->add_option("script", args->script, "command script")->required();
  cmd->add_option("--geometry", args->geometry, "output scene JSON of the instant --time");
  cmd->add_option("--bvh", args->bvh, "output BVH of the whole motion (metres, Y up, one frame per rendered frame)");
  cmd->add_option("--runner", args->runner, "a race's runner whose motion --bvh writes (by name)");
  auto* time = cmd->add_option("--time", args->time, "seconds into the script (for --geometry)")->capture_default_str();
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  return [cmd, time, args] {
    if (!cmd->parsed()) return -1;
    args->timeGiven = time->count() > 0;
    return run(*args);
  };
}

}  // namespace hashire::tools
