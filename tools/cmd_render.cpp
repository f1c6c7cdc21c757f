// hashire render SCRIPT -o PATTERN [--png] [image options]: a command script in, a frame sequence out.
// One Embree device and scene for the whole sequence: each frame updates the capsule buffers.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <unistd.h>

#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "renderer/traceable_scene.h"
#include "tools/frame_pattern.h"
#include "tools/model_loading.h"
#include "tools/render_options.h"
#include "tools/script_scene.h"
#include "tools/subcommands.h"
#include "tools/text_output.h"

namespace hashire::tools {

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
  RenderOptions render;
};



std::string sequencePath(const std::string& pattern, const char* extension) {
  return std::filesystem::path(pattern).replace_extension(extension).string();
}

// "A-B" (inclusive) within [0, last]; UserError otherwise.
std::pair<int, int> frameRange(const std::string& text, int last) {
  int a = 0, b = last;
  char dash = 0;
  std::istringstream in(text);
  if (!text.empty() && (!(in >> a >> dash >> b) || dash != '-' || !in.eof() || a < 0 || b < a))
    throw UserError(SourceLocation{{}, 0, 0, "--frames"}, fmt::format("expected A-B with 0 <= A <= B (got '{}')", text));
  if (b > last)
    throw UserError(SourceLocation{{}, 0, 0, "--frames"}, fmt::format("the script has frames 0-{} (got '{}')", last, text));
  return {a, b};
}

// Everything that decides the pixels, in one JSON object: written beside the sequence, and its hash
// stamped on every frame, so that a frame can be traced back to exactly how it was made.
std::string resolvedSettings(const Args& a, const Script& script, const render::RenderSettings& r) {
  const auto& s = script.settings;
  nlohmann::ordered_json j = {
      {"script", a.script},
      {"fps", s.fps},
      {"speed_kmh", s.speedKmh},
      {"body_height_m", s.bodyHeight},
      {"jump_distance_m", s.jumpDistance},
      {"model", s.model},
      {"models", a.models},
      {"camera", {{"mode", s.camera}, {"azimuth_deg", s.cameraAzimuth}, {"elevation_deg", s.cameraElevation},
                  {"view_height_m", s.cameraViewHeight}}},
      {"seed", s.seed},
      {"width", r.width},
      {"height", r.height},
      {"spp", r.spp},
      {"bounces", r.bounces},
      {"shutter_deg", a.shutterDeg},
      {"exposure_ev", a.render.output.exposureEv},
      {"float_exr", a.render.output.floatExr},
      {"software", "hashire " HASHIRE_VERSION},
  };
  return j.dump(1) + "\n";
}

std::string fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

int run(const Args& a) {
  checkFramePattern(a.pattern);
  if (!(a.shutterDeg >= 0.0 && a.shutterDeg <= 360.0))
    throw UserError(SourceLocation{{}, 0, 0, "--shutter"}, fmt::format("must be from 0 to 360 degrees (got {})", a.shutterDeg));
  render::validate(a.render.settings);
  render::validate(a.render.output);
  std::vector<std::string> patterns = {a.pattern};
  if (a.png && render::isLinearFormat(a.pattern)) patterns.push_back(sequencePath(a.pattern, ".png"));
  for (const auto& p : patterns) render::checkOutputPath(expandFramePattern(p, 0));

  const Script script = loadScript(a.script);
  const RunningModel running = loadRunningModel(a.models, script.settings.model);
  const JumpingModel jumping = loadJumpingModel(a.models);
  const Timeline timeline(script, running, jumping);
  for (const auto& w : timeline.warnings()) fmt::print(stderr, "hashire: warning: {}:{}: {}\n", a.script, w.line, w.message);

  const double fps = script.settings.fps;
  const int frames = static_cast<int>(std::floor(timeline.duration() * fps + 1e-9)) + 1;
  const auto [first, last] = frameRange(a.frames, frames - 1);
  render::RenderSettings settings = a.render.settings;
  settings.seed = script.settings.seed;
  const std::string resolved = resolvedSettings(a, script, settings);
  const std::string settingsHash = fnv1a(resolved);
  writeTextAtomically(sequenceSidecar(patterns.front(), ".settings.json"), resolved);

  const double shutterSeconds = a.shutterDeg / 360.0 / fps;
  const render::EmbreeDevice device;
  std::vector<SceneDescription> instants = shutterScenes(timeline, 0.0, shutterSeconds);
  render::TraceableScene traceable(device, instants);
  const bool terminal = !a.quiet && ::isatty(STDOUT_FILENO);
  const auto start = std::chrono::steady_clock::now();
  double tracing = 0.0;
  std::future<void> writing;
  for (int f = first; f <= last; ++f) {
    const double t = f / fps;
    instants = shutterScenes(timeline, t, shutterSeconds);
    traceable.update(instants);
    settings.frame = static_cast<std::uint32_t>(f);
    const SceneDescription& scene = instants[instants.size() / 2];
    render::FrameResult result = render::renderFrame(traceable, scene, settings);
    tracing += result.seconds;
    render::ImageMetadata meta = describeRender(settings, scene, result.camera, a.script);
    meta.floats.push_back({"hashire:shutter_deg", static_cast<float>(a.shutterDeg)});
    meta.strings.push_back({"hashire:settings_hash", settingsHash});
    const MotionState s = timeline.stateAt(t);
    meta.ints.push_back({"hashire:frame_number", f});
    meta.floats.push_back({"hashire:time_s", static_cast<float>(t)});
    meta.floats.push_back({"hashire:speed_kmh", static_cast<float>(s.speedKmh * s.runWeight)});
    meta.floats.push_back({"hashire:heading_deg", static_cast<float>(s.heading * 180.0 / M_PI)});
    meta.strings.push_back({"hashire:state", s.state});
    meta.strings.push_back({"hashire:command", s.event >= 0 ? script.events[static_cast<std::size_t>(s.event)].input : ""});
    // Frame f is written while frame f+1 traces: writing is single-threaded and would leave a core
    // idle. At most one write is in flight; its errors surface here, or after the loop.
    if (writing.valid()) writing.get();
    writing = std::async(std::launch::async, [&patterns, &a, f, film = std::move(result.film), meta = std::move(meta)] {
      for (const auto& p : patterns) render::writeImage(film, expandFramePattern(p, f), a.render.output, meta);
    });
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int done = f - first + 1, count = last - first + 1;
    const double eta = elapsed / done * (count - done);
    const std::string line = fmt::format("frame {} ({}/{})  {:.1f} s elapsed, ETA {:.0f} s, {:.1f} Mrays/s", f, done, count, elapsed, eta,
                                         render::millions(result.rays.total()) / result.seconds);
    if (terminal) fmt::print("\r{}   ", line), std::fflush(stdout);
    else if (!a.quiet) fmt::print("{}\n", line);
  }
  if (writing.valid()) writing.get();
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (terminal) fmt::print("\n");
  if (!a.quiet)
    fmt::print("rendered frames {}-{} in {:.1f} s ({:.2f} s per frame, {:.0f} % tracing): {}\n", first, last, total,
               total / (last - first + 1), 100.0 * tracing / total, expandFramePattern(patterns.back(), first));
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
  cmd->add_option("--shutter", args->shutterDeg, "shutter angle in degrees (motion blur); 0 for none")->capture_default_str();
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but warnings and errors");
  addRenderOptions(*cmd, args->render);
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
