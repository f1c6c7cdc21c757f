// hashire render SCRIPT -o PATTERN [--png] [frame selection] [overwrite policy] [image options]:
// a command script in, a frame sequence out (sequence/render_sequence.h does the frames).

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "sequence/frame_pattern.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "sequence/movie.h"
#include "sequence/render_sequence.h"
#include "sequence/resolved_settings.h"
#include "sequence/sequence_limits.h"
#include "tools/interruption.h"
#include "tools/progress_printer.h"
#include "tools/render_options.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

using namespace hashire::motion;

struct Args {
  std::string script;
  std::string pattern;
  bool png = false;
  bool quiet = false;
  std::string models = kDefaultModelDir;
  double shutterDeg = 180.0;
  std::string frames;  // "A-B", inclusive; empty = all
  std::string chunk;   // "I/N"; empty = all
  bool resume = false, noOverwrite = false, placeholders = false;
  bool burnIn = false;
  std::string burnInFont = render::kDefaultBurnInFont;
  std::string movie;
  RenderOptions render;
};

std::string withExtension(const std::string& pattern, const char* extension) {
  return std::filesystem::path(pattern).replace_extension(extension).string();
}

void checkShutter(double degrees) {
  if (!(degrees >= 0.0 && degrees <= 360.0))
    throw UserError(SourceLocation{{}, 0, 0, "--shutter"}, fmt::format("must be from 0 to 360 degrees (got {})", degrees));
}

int run(const Args& a) {
  // Everything the user gave is checked before the first frame: a typo costs nothing.
  checkFramePattern(a.pattern);
  if (const std::string ext = std::filesystem::path(a.pattern).extension().string(); ext.find_first_of("#%") != std::string::npos || ext.empty())
    throw UserError(SourceLocation{a.pattern, 0, 0, {}}, "the pattern needs an image extension after the frame number, like run.####.exr");
  checkShutter(a.shutterDeg);
  render::validate(a.render.settings);
  render::validate(a.render.output);
  std::vector<std::string> patterns = {a.pattern};
  if (a.png && render::isLinearFormat(a.pattern)) patterns.push_back(withExtension(a.pattern, ".png"));
  // The script before the output's folders: a mistake in it leaves no folder behind.
  const LoadedScript loaded = loadScript(a.script, a.models);
  for (const auto& p : patterns) render::checkOutputPath(expandFramePattern(p, 0));
  const Chunk chunk = parseChunk(a.chunk);
  std::string moviePattern, ffmpeg;
  if (!a.movie.empty()) {
    if (chunk.count > 1) throw UserError(SourceLocation{{}, 0, 0, "--movie"}, "needs the whole sequence in one process, not a --chunk");
    moviePattern = displayPattern(patterns);
    ffmpeg = findFfmpeg();
    checkMoviePath(a.movie);
  }
  std::unique_ptr<render::BurnIn> burnIn;
  if (a.burnIn) {
    render::BurnInStyle style;
    style.fontPath = a.burnInFont;
    style.textLevel = std::exp2(-a.render.output.exposureEv);  // white in the PNG whatever the exposure
    burnIn = std::make_unique<render::BurnIn>(style);
  }

  for (const auto& runner : loaded.race.runners())
    for (const auto& w : runner.warnings())
      fmt::print(stderr, "hashire: warning: {}:{}: {}{}\n", a.script, w.line, runner.script().runner.empty() ? "" : runner.script().runner + ": ",
                 w.message);

  const FrameRange frames = chunkOf(parseFrameRange(a.frames, loaded.race.frameCount() - 1), chunk);
  if (const std::string warning = checkSequenceLimits(a.render.settings, frames.count(), patterns); !warning.empty())
    fmt::print(stderr, "hashire: warning: {}\n", warning);
  FilmLook look{a.render.settings, a.render.output, a.shutterDeg, std::nullopt};
  if (a.burnIn) look.burnInFont = a.burnInFont;
  const ExistingFrames existing = a.resume ? ExistingFrames::kResume : a.noOverwrite ? ExistingFrames::kKeep : ExistingFrames::kOverwrite;
  SequenceJob job = filmJob(loaded, patterns, frames, look, existing, burnIn.get());
  job.placeholders = a.placeholders;
  writeSidecar(job);

  const render::EmbreeDevice device;
  const InterruptionGuard interruption;
  ProgressPrinter progress(ProgressPrinter::modeFor(a.quiet), "");
  const SequenceReport report = renderSequence(device, job, &interruption.flag(), &progress);
  const int count = job.frames.count();
  if (report.interrupted) {
    fmt::print(stderr,
               "hashire: interrupted by {}: {} of frames {}-{} done ({} rendered, {} skipped), nothing partial left; "
               "finish with --resume\n",
               interruption.signalName(), report.rendered + report.skipped, job.frames.first, job.frames.last, report.rendered, report.skipped);
    return interruption.exitCode();
  }
  if (!a.quiet) {
    const std::string skipped = report.skipped > 0 ? fmt::format(", {} already done", report.skipped) : "";
    const std::string stale = report.stale > 0 ? fmt::format(", {} redone (made with other settings)", report.stale) : "";
    const double perFrame = report.rendered > 0 ? report.seconds / report.rendered : 0.0;
    const double tracing = report.seconds > 0 ? 100.0 * report.tracingSeconds / report.seconds : 0.0;
    if (count == 0)
      fmt::print("chunk {}/{} has no frames\n", chunk.index, chunk.count);
    else
      fmt::print("rendered {} of frames {}-{} in {:.1f} s ({:.2f} s per frame, {:.0f} % tracing{}{}): {}\n", report.rendered, job.frames.first,
                 job.frames.last, report.seconds, perFrame, tracing, skipped, stale,
                 expandFramePattern(patterns.front(), job.frames.first));  // the pattern given, not the PNG beside it
  }
  if (!a.movie.empty()) {
    encodeMovie(ffmpeg, moviePattern, job.frames, loaded.script().settings.fps, a.movie);
    if (!a.quiet) fmt::print("movie: {}\n", a.movie);
  }
  return 0;
}

}  // namespace

Runner addRender(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("render", "render a command script to a frame sequence (docs/commands.md)");
  cmd->add_option("script", args->script, "command script")->required();
  cmd->add_option("-o,--output", args->pattern, "frame pattern, e.g. out/run.####.exr or out/run.%04d.png")->required();
  cmd->add_flag("--png", args->png, "also write PNG frames beside EXR ones");
  cmd->add_option("--frames", args->frames, "render only frames A-B (inclusive), e.g. 10-19");
  cmd->add_option("--chunk", args->chunk, "render the I-th of N contiguous parts of the frames (0 <= I < N), e.g. 3/16");
  auto* resume = cmd->add_flag("--resume", args->resume, "skip frames whose files are complete images made with the same settings");
  cmd->add_flag("--no-overwrite", args->noOverwrite, "skip frames whose file exists (Blender's Overwrite off)")->excludes(resume);
  cmd->add_flag("--placeholders", args->placeholders, "create each frame's empty file before tracing it, so other --no-overwrite processes skip it");
  cmd->add_option("--shutter", args->shutterDeg, "shutter angle in degrees (motion blur); 0 for none")->capture_default_str();
  auto* burnIn = cmd->add_flag("--burn-in", args->burnIn, "draw the latest command (in Japanese) and the state in a box at the top of each frame");
  cmd->add_option("--burn-in-font", args->burnInFont, "font for --burn-in")->capture_default_str()->needs(burnIn);
  cmd->add_option("--movie", args->movie, "also encode the PNG frames into this H.264 movie with ffmpeg, e.g. out/run.mp4");
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but warnings and errors");
  addRenderOptions(*cmd, args->render);
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
