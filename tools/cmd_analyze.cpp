// hashire analyze MOTION.bvh | SCRIPT [--json] [--plot DIR]: measures a motion the same way whether a
// capture or hashire made it (docs/analysis.md): stances and how far each foot slides, the GMD
// skating ratio, penetration, cadence, stride, contact and flight, the waist's bounce, speed and
// acceleration, trunk lean and the largest per-frame joint change. A script is exported to BVH at
// --fps (120 by default, as the captures) and measured against the exact floor; a BVH file takes its
// units, reference frames and frame-time fix from a clips.json beside it when that lists the file.

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/analysis/motion_analysis.h"
#include "motion/fit/clip_manifest.h"
#include "motion/timeline/timeline_frames.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "sequence/report/analysis_report.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

using namespace hashire::motion;

struct Args {
  std::string input, plot, models = kDefaultModelDir;
  std::string runner;  // a race script's
  bool json = false;
  double fps = 120.0, metresPerUnit = 1.0, frameTime = 0.0;
  int skipFrames = 0;
  bool unitsGiven = false, skipGiven = false, frameTimeGiven = false;
};

bool isBvh(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".bvh";
}

MotionFrames captureFrames(const Args& a) {
  FramesFromBvh options;
  const std::filesystem::path path(a.input);
  const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (std::filesystem::exists(folder / "clips.json")) {
    const ClipManifest manifest = loadManifest(folder.string());
    if (const ClipEntry* entry = findClip(manifest, path.filename().string())) {
      options.metresPerUnit = manifest.metresPerUnit;
      options.skipFrames = manifest.skipFrames;
      options.frameTime = entry->frameTime;
    }
  }
  if (a.unitsGiven) options.metresPerUnit = a.metresPerUnit;
  if (a.skipGiven) options.skipFrames = a.skipFrames;
  if (a.frameTimeGiven) options.frameTime = a.frameTime;
  return framesFromBvh(loadBvh(a.input), options);
}

MotionFrames scriptFrames(const Args& a) {
  const sequence::LoadedScript loaded = sequence::loadScript(a.input, a.models);
  return framesFromTimeline(loaded.runner(a.runner, "--runner"), a.fps);  // a race's runner by name
}

int run(const Args& a) {
  if (!(a.fps > 0 && a.fps <= 1000)) throw UserError(SourceLocation{{}, 0, 0, "--fps"}, fmt::format("must be in (0, 1000] (got {})", a.fps));
  if (a.unitsGiven && !(a.metresPerUnit > 0 && std::isfinite(a.metresPerUnit)))
    throw UserError(SourceLocation{{}, 0, 0, "--metres-per-unit"}, fmt::format("must be a number > 0 (got {})", a.metresPerUnit));
  if (a.skipGiven && a.skipFrames < 0) throw UserError(SourceLocation{{}, 0, 0, "--skip-frames"}, fmt::format("must be >= 0 (got {})", a.skipFrames));
  if (a.frameTimeGiven && !(a.frameTime > 0 && std::isfinite(a.frameTime)))
    throw UserError(SourceLocation{{}, 0, 0, "--frame-time"}, fmt::format("must be a number of seconds > 0 (got {})", a.frameTime));
  if (!a.plot.empty() && std::filesystem::exists(a.plot) && !std::filesystem::is_directory(a.plot))
    throw UserError(SourceLocation{a.plot, 0, 0, "--plot"}, "is a file, not a folder");
  const bool bvh = isBvh(a.input);
  if (bvh && !a.runner.empty()) throw UserError(SourceLocation{{}, 0, 0, "--runner"}, "applies only to a script (a BVH file holds one skeleton)");
  if (!bvh && (a.unitsGiven || a.skipGiven || a.frameTimeGiven))
    throw UserError(SourceLocation{{},
                                   0,
                                   0,
                                   a.unitsGiven  ? "--metres-per-unit"
                                   : a.skipGiven ? "--skip-frames"
                                                 : "--frame-time"},
                    "applies only to a BVH file");
  const MotionFrames frames = bvh ? captureFrames(a) : scriptFrames(a);
  const MotionReport report = analyseMotion(frames);
  if (!a.plot.empty()) writeAnalysisPlots(a.plot, report);
  fmt::print("{}", a.json ? analysisJson(report) : analysisText(report));
  return 0;
}

}  // namespace

Runner addAnalyze(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("analyze", "measure a motion (a BVH capture or a command script): foot sliding, cadence, flight, waist, lean");
  cmd->add_option("input", args->input, "a .bvh file, or a command script")->required();
  cmd->add_flag("--json", args->json, "print exactly one JSON object");
  cmd->add_option("--plot", args->plot, "folder to write analysis.png into");
  cmd->add_option("--runner", args->runner, "the runner of a race script to analyze (by name)");
  cmd->add_option("--fps", args->fps, "rate a script is sampled at")->capture_default_str();
  cmd->add_option("--models", args->models, "folder of fitted model files (scripts)")->capture_default_str();
  auto* units = cmd->add_option("--metres-per-unit", args->metresPerUnit, "BVH length unit in metres (default: clips.json beside the file, else 1)");
  auto* skip = cmd->add_option("--skip-frames", args->skipFrames, "BVH frames to skip at the start (default: clips.json, else 0)");
  auto* frameTime = cmd->add_option("--frame-time", args->frameTime, "seconds per BVH frame, overriding the file's");
  return [cmd, args, units, skip, frameTime] {
    if (!cmd->parsed()) return -1;
    args->unitsGiven = units->count() > 0, args->skipGiven = skip->count() > 0, args->frameTimeGiven = frameTime->count() > 0;
    return run(*args);
  };
}

}  // namespace hashire::tools
