// hashire sweep SCRIPT --speeds 8:20:2 | --distances 0.5:2.5:0.5 -o DIR: one variant of the script per
// value (the script's running speed or jump distance replaced), rendered in one process on one
// Embree device, then a contact sheet, metrics (CSV, JSON) and a plot. A variant that cannot be made
// is reported with its reason while the others finish; the exit code is then 3. With --race the
// variants are lanes of one film instead (docs/sweep.md).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/text_file.h"
#include "base/user_error.h"
#include "base/writable_folder.h"
#include "motion/analysis/gait_metrics.h"
#include "motion/race/race.h"
#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "sequence/frame_pattern.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "sequence/render_sequence.h"
#include "sequence/report/contact_sheet.h"
#include "sequence/report/sweep_report.h"
#include "sequence/resolved_settings.h"
#include "sequence/sequence_limits.h"
#include "tools/interruption.h"
#include "tools/progress_printer.h"
#include "tools/render_options.h"
#include "tools/subcommands.h"
#include "tools/sweep_values.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

using namespace hashire::motion;
namespace fs = std::filesystem;

constexpr int kSomeVariantsFailed = 3;

struct Args {
  std::string script, dir, speeds, distances;
  bool png = false, exrOnly = false, quiet = false, resume = false;
  bool race = false;  // the variants as lanes of one race film
  std::string models = kDefaultModelDir;
  double shutterDeg = 180.0;
  std::string frames;
  int sheetFrame = -1;
  int sheetColumns = 4;
  RenderOptions render;
};

bool scriptHas(const Script& script, CommandKind kind) {
  for (const auto& e : script.events)
    for (const auto& c : e.commands)
      if (c.kind == kind) return true;
  return false;
}

// A command that fixes what the sweep varies (a jump with its own distance, a speed given outright)
// would make every variant the same there while the metrics say otherwise: refused, naming its line.
void refuseFixedValues(const Script& script, SweepKind kind) {
  for (const auto& e : script.events)
    for (const auto& c : e.commands) {
      const SourceLocation at{script.file, e.line, 0, {}};
      if (kind == SweepKind::kDistance && c.kind == CommandKind::kJump && (c.distanceM > 0.0 || c.manner != Manner::kPlain))
        throw UserError(at,
                        fmt::format("--distances: '{}' gives its own distance, which the sweep would not change (write 跳躍 without one)", e.input));
      if (kind == SweepKind::kSpeed && c.kind == CommandKind::kSetSpeed)
        throw UserError(at, fmt::format("--speeds: '{}' sets its own speed, which the sweep would not change (use the speed setting)", e.input));
    }
}

// Why `value` cannot be rendered with these models, or "".
std::string outOfRange(SweepKind kind, double value, const RunningModel& running, const JumpingModel& jumping, const std::string& form) {
  if (kind == SweepKind::kSpeed && (value < running.minSpeed() - 1e-9 || value > running.maxSpeed() + 1e-9))
    return fmt::format("{} km/h is outside the {} running model's valid range {}-{} km/h", value, form, running.minSpeed(), running.maxSpeed());
  if (kind == SweepKind::kDistance && (value < jumping.minDistance() - 1e-9 || value > jumping.maxDistance() + 1e-9))
    return fmt::format("{} m is outside the jumping model's valid range {}-{} m", value, jumping.minDistance(), jumping.maxDistance());
  return "";
}

SweepVariant variantOf(SweepKind kind, double value) {
  SweepVariant v;
  v.value = value;
  v.label = kind == SweepKind::kSpeed ? fmt::format("{:.1f} km/h", value) : fmt::format("{:.2f} m", value);
  return v;
}

// The models' gait at the variant's value (what the metrics report).
void measure(SweepVariant& v, SweepKind kind, const RunningModel& running, const JumpingModel& jumping, double bodyHeight) {
  if (kind == SweepKind::kSpeed)
    v.running = runningMetrics(running, jumping, bodyHeight, v.value);
  else
    v.jump = jumpMetrics(running, jumping, bodyHeight, v.value);
}

// --race: every variant a runner in a lane of its own (named by its value, 10kmh or 1.5m), all in
// one film that the tracking camera frames; the metrics as without --race, and a contact sheet of
// the race at eight instants.
int runRace(const Args& a, const LoadedScript& loaded, SweepKind kind, const std::vector<double>& values, const render::EmbreeDevice& device,
            const InterruptionGuard& interruption) {
  const Script& base = loaded.script();
  const RunningModel& running = loaded.runningModel();
  const JumpingModel& jumping = loaded.jumpingModel();
  const BodyDimensions body = BodyDimensions::fromHeight(base.settings.bodyHeight);
  std::vector<SweepVariant> variants;
  std::vector<Timeline> runners;
  int failed = 0;
  for (const double value : values) {
    SweepVariant v = variantOf(kind, value);
    if (const std::string why = outOfRange(kind, value, running, jumping, loaded.runningForm); !why.empty()) {
      v.failure = why;
      ++failed;
      fmt::print(stderr, "hashire: error: {}: {}\n", v.label, v.failure);
      variants.push_back(std::move(v));
      continue;
    }
    Script script = base;
    script.runner = kind == SweepKind::kSpeed ? fmt::format("{:g}kmh", value) : fmt::format("{:g}m", value);
    (kind == SweepKind::kSpeed ? script.settings.speedKmh : script.settings.jumpDistance) = value;
    script.settings.start = laneStart(base.settings, runners.size());
    if (!runners.empty()) script.settings.colour.reset();  // the script's colour is the first lane's; the others wear the race's
    runners.emplace_back(std::move(script), running, jumping);
    for (const auto& w : runners.back().warnings()) v.warnings.push_back(fmt::format("{}:{}: {}", a.script, w.line, w.message));
    measure(v, kind, running, jumping, body.height);
    v.ok = true;
    variants.push_back(std::move(v));
  }
  if (runners.empty()) throw UserError(SourceLocation{a.script, 0, 0, {}}, "--race: no variant can be rendered with these models");
  const fs::path dir(a.dir);
  const LoadedScript race{loaded.path,
                          loaded.text,
                          loaded.modelsDir,
                          loaded.runningForm,
                          loaded.runningModelHash,
                          loaded.jumpingModelHash,
                          motion::Race(base, std::move(runners))};
  const std::string ext = a.exrOnly || a.png ? ".exr" : ".png";
  const std::string pattern = (dir / "race" / (fs::path(a.script).stem().string() + ".####" + ext)).string();
  std::vector<std::string> patterns = {pattern};
  if (a.png && !a.exrOnly) patterns.push_back(fs::path(pattern).replace_extension(".png").string());
  const FrameRange frames = parseFrameRange(a.frames, race.race.frameCount() - 1);
  std::error_code ec;
  fs::create_directories(dir / "race", ec);
  if (const std::string warning = checkSequenceLimits(a.render.settings, frames.count(), patterns); !warning.empty())
    fmt::print(stderr, "hashire: warning: {}\n", warning);
  const FilmLook look{a.render.settings, a.render.output, a.shutterDeg, std::nullopt};
  const SequenceJob job = filmJob(race, patterns, frames, look, a.resume ? ExistingFrames::kResume : ExistingFrames::kOverwrite);
  writeSidecar(job);
  ProgressPrinter progress(ProgressPrinter::modeFor(a.quiet), "race");
  const SequenceReport report = renderSequence(device, job, &interruption.flag(), &progress);
  if (report.interrupted) {
    fmt::print(stderr, "hashire: interrupted by {} during the race: finish with --resume\n", interruption.signalName());
    return interruption.exitCode();
  }
  std::vector<SheetTile> tiles;
  constexpr int kSheetInstants = 8;
  for (int k = 0; k < kSheetInstants; ++k) {
    const int f = job.frames.first + (job.frames.count() - 1) * k / (kSheetInstants - 1);
    tiles.push_back({fmt::format("{:.2f} s", f / base.settings.fps), expandFramePattern(job.patterns.back(), f), ""});
  }
  for (auto& v : variants)
    if (v.ok)
      v.folder = (dir / "race").string(), v.pattern = pattern, v.framesRendered = report.rendered, v.framesSkipped = report.skipped,
      v.renderSeconds = report.seconds;  // the one film's
  writeContactSheet((dir / "contact_sheet.png").string(), tiles, a.sheetColumns);
  writeSweepReports(dir.string(), kind, variants);
  if (!a.quiet)
    fmt::print("raced {} variants ({} failed) in one film {}: contact_sheet.png, metrics.csv, metrics.json, plot.png and plot.svg in {}\n",
               variants.size(), failed, pattern, dir.string());
  return failed > 0 ? kSomeVariantsFailed : 0;
}

int run(const Args& a) {
  if (a.speeds.empty() == a.distances.empty()) throw UserError("sweep needs one of --speeds FIRST:LAST:STEP or --distances FIRST:LAST:STEP");
  const SweepKind kind = a.speeds.empty() ? SweepKind::kDistance : SweepKind::kSpeed;
  const std::vector<double> values =
      kind == SweepKind::kSpeed ? parseSweepValues(a.speeds, "--speeds") : parseSweepValues(a.distances, "--distances");
  if (!(a.shutterDeg >= 0.0 && a.shutterDeg <= 360.0))
    throw UserError(SourceLocation{{}, 0, 0, "--shutter"}, fmt::format("must be from 0 to 360 degrees (got {})", a.shutterDeg));
  if (a.sheetColumns < 1 || a.sheetColumns > 64)
    throw UserError(SourceLocation{{}, 0, 0, "--sheet-columns"}, fmt::format("must be from 1 to 64 (got {})", a.sheetColumns));
  render::validate(a.render.settings);
  render::validate(a.render.output);
  parseFrameRange(a.frames, std::numeric_limits<int>::max());  // its form now; the range per variant
  const fs::path dir(a.dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw UserError(SourceLocation{a.dir, 0, 0, {}}, "is a file, not a folder");

  const LoadedScript loaded = oneRunner(loadScript(a.script, a.models));
  if (!loaded.race.solo())
    throw UserError(SourceLocation{a.script, loaded.race[0].script().runnerLine, 1, {}},
                    "sweep varies one runner's script, and this is a race: sweep one runner's commands (--race puts the variants side by side)");
  const Script& base = loaded.script();
  if (kind == SweepKind::kSpeed && !scriptHas(base, CommandKind::kRun))
    throw UserError(SourceLocation{a.script, 0, 0, {}}, "--speeds: the script never runs (no 走れ), so its speed changes nothing");
  refuseFixedValues(base, kind);
  if (kind == SweepKind::kDistance && !scriptHas(base, CommandKind::kJump))
    throw UserError(SourceLocation{a.script, 0, 0, {}}, "--distances: the script never jumps (no 跳躍), so its distance changes nothing");
  const RunningModel& running = loaded.runningModel();
  const JumpingModel& jumping = loaded.jumpingModel();
  const BodyDimensions body = BodyDimensions::fromHeight(base.settings.bodyHeight);

  ensureFolder(dir, a.dir);  // made when missing, with the folders above it
  const std::string stem = fs::path(a.script).stem().string();
  const render::EmbreeDevice device;
  const InterruptionGuard interruption;
  if (a.race) return runRace(a, loaded, kind, values, device, interruption);
  std::vector<SweepVariant> variants;
  std::vector<SheetTile> tiles;
  int failed = 0;
  for (const double value : values) {
    SweepVariant v = variantOf(kind, value);
    v.folder = (dir / (kind == SweepKind::kSpeed ? fmt::format("speed_{:05.2f}kmh", value) : fmt::format("distance_{:04.2f}m", value))).string();
    const std::string ext = a.exrOnly || a.png ? ".exr" : ".png";
    v.pattern = (fs::path(v.folder) / (stem + ".####" + ext)).string();
    SheetTile tile{v.label, std::nullopt, ""};
    try {
      if (const std::string why = outOfRange(kind, value, running, jumping, loaded.runningForm); !why.empty()) throw UserError(why);
      ScriptSettings settings = base.settings;
      (kind == SweepKind::kSpeed ? settings.speedKmh : settings.jumpDistance) = value;
      const LoadedScript variant = withSettings(loaded, settings);
      for (const auto& w : variant.race[0].warnings()) v.warnings.push_back(fmt::format("{}:{}: {}", a.script, w.line, w.message));
      fs::create_directories(v.folder, ec);
      std::vector<std::string> patterns = {v.pattern};
      if (a.png && !a.exrOnly) patterns.push_back(fs::path(v.pattern).replace_extension(".png").string());
      const FrameRange frames = parseFrameRange(a.frames, variant.race.frameCount() - 1);
      if (const std::string warning = checkSequenceLimits(a.render.settings, frames.count() * static_cast<int>(values.size()), patterns);
          !warning.empty() && variants.empty())
        fmt::print(stderr, "hashire: warning: {}\n", warning);
      const FilmLook look{a.render.settings, a.render.output, a.shutterDeg, std::nullopt};
      const SequenceJob job = filmJob(variant, patterns, frames, look, a.resume ? ExistingFrames::kResume : ExistingFrames::kOverwrite);
      writeSidecar(job);
      ProgressPrinter progress(ProgressPrinter::modeFor(a.quiet), v.label);
      const SequenceReport report = renderSequence(device, job, &interruption.flag(), &progress);
      if (report.interrupted) {
        fmt::print(stderr, "hashire: interrupted by {} during {}: {} variants done; finish with --resume\n", interruption.signalName(), v.label,
                   variants.size());
        return interruption.exitCode();
      }
      v.ok = true;
      v.framesRendered = report.rendered, v.framesSkipped = report.skipped, v.renderSeconds = report.seconds;
      measure(v, kind, running, jumping, body.height);
      const int frame = a.sheetFrame >= 0 ? std::clamp(a.sheetFrame, job.frames.first, job.frames.last) : (job.frames.first + job.frames.last) / 2;
      tile.image = expandFramePattern(job.patterns.back(), frame);
    } catch (const UserError& e) {
      v.ok = false;
      v.failure = e.what();
      tile.note = "failed";
      ++failed;
      fmt::print(stderr, "hashire: error: {}: {}\n", v.label, v.failure);
    }
    variants.push_back(std::move(v));
    tiles.push_back(std::move(tile));
  }
  writeContactSheet((dir / "contact_sheet.png").string(), tiles, a.sheetColumns);
  writeSweepReports(dir.string(), kind, variants);
  if (!a.quiet)
    fmt::print("swept {} variants ({} failed) into {}: contact_sheet.png, metrics.csv, metrics.json, plot.png and plot.svg\n", variants.size(),
               failed, dir.string());
  return failed > 0 ? kSomeVariantsFailed : 0;
}

}  // namespace

Runner addSweep(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("sweep", "render one variant of a script per running speed or jump distance, with metrics (docs/sweep.md)");
  cmd->add_option("script", args->script, "command script")->required();
  cmd->add_option("-o,--output", args->dir, "folder for the variants, contact sheet, metrics and plot")->required();
  auto* speeds = cmd->add_option("--speeds", args->speeds, "running speeds in km/h, FIRST:LAST:STEP (8:20:2) or a list (9,12.5)");
  cmd->add_option("--distances", args->distances, "jump distances in metres, FIRST:LAST:STEP or a list")->excludes(speeds);
  cmd->add_flag("--png", args->png, "write EXR frames with PNG beside them (default: PNG only)");
  cmd->add_flag("--exr", args->exrOnly, "write EXR frames only");
  cmd->add_option("--frames", args->frames, "render only frames A-B of each variant");
  cmd->add_flag("--race", args->race, "put the variants side by side as lanes of one race film (DIR/race/), instead of one film each");
  cmd->add_flag("--resume", args->resume, "skip frames whose files are complete images made with the same settings");
  cmd->add_option("--shutter", args->shutterDeg, "shutter angle in degrees; 0 for none")->capture_default_str();
  cmd->add_option("--sheet-frame", args->sheetFrame, "frame shown on the contact sheet (default: the middle one)");
  cmd->add_option("--sheet-columns", args->sheetColumns, "tiles per row of the contact sheet")->capture_default_str();
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but warnings and errors");
  addRenderOptions(*cmd, args->render);
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
