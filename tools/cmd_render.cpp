// hashire render SCRIPT -o PATTERN [--png] [image options]: a command script in, a frame sequence out.
// One Embree device and scene for the whole sequence: each frame updates the capsule buffers.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <fmt/format.h>

#include "base/user_error.h"
#include "geometry/scene_json.h"
#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "renderer/traceable_scene.h"
#include "tools/frame_pattern.h"
#include "tools/model_loading.h"
#include "tools/render_options.h"
#include "tools/subcommands.h"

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
  RenderOptions render;
};

// Motion blur samples the body at this many instants spread over the shutter (Embree's
// multi-segment motion blur): enough for a limb's arc to stay round at 24 fps.
constexpr int kShutterInstants = 3;

// The geometry of one instant: the body's capsules and the camera. A tracking camera follows the
// waist's ground point (which has no stride bounce or foot-lock wobble) at a fixed height.
SceneDescription frameScene(const Timeline& timeline, double t) {
  const auto& settings = timeline.script().settings;
  SceneDescription scene;
  appendBodyGeometry(markers(timeline.poseAt(t), timeline.body()), timeline.body(), scene.capsules, scene.spheres);
  const MotionState s = timeline.stateAt(settings.camera == "tracking" ? t : 0.0);
  scene.camera.target = {s.position.x, 0.55 * timeline.body().height, s.position.z};
  scene.camera.azimuth_deg = settings.cameraAzimuth;
  scene.camera.elevation_deg = settings.cameraElevation;
  scene.camera.view_height = settings.cameraViewHeight;
  return scene;
}

std::string sequencePath(const std::string& pattern, const char* extension) {
  return std::filesystem::path(pattern).replace_extension(extension).string();
}

// The instants of frame time t's shutter, centred on t (one when the shutter is closed).
std::vector<SceneDescription> shutterScenes(const Timeline& timeline, double t, double shutterSeconds) {
  std::vector<SceneDescription> instants;
  const int n = shutterSeconds > 0.0 ? kShutterInstants : 1;
  for (int k = 0; k < n; ++k) {
    const double at = n == 1 ? t : t + shutterSeconds * (static_cast<double>(k) / (n - 1) - 0.5);
    instants.push_back(frameScene(timeline, at));
  }
  // One camera per frame, at the frame's own time.
  const auto camera = frameScene(timeline, t).camera;
  for (auto& s : instants) s.camera = camera;
  return instants;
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
  render::RenderSettings settings = a.render.settings;
  settings.seed = script.settings.seed;

  const double shutterSeconds = a.shutterDeg / 360.0 / fps;
  const render::EmbreeDevice device;
  std::vector<SceneDescription> instants = shutterScenes(timeline, 0.0, shutterSeconds);
  render::TraceableScene traceable(device, instants);
  const bool terminal = !a.quiet && ::isatty(STDOUT_FILENO);
  const auto start = std::chrono::steady_clock::now();
  double tracing = 0.0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    instants = shutterScenes(timeline, t, shutterSeconds);
    traceable.update(instants);
    settings.frame = static_cast<std::uint32_t>(f);
    const SceneDescription& scene = instants[instants.size() / 2];
    const render::FrameResult result = render::renderFrame(traceable, scene, settings);
    tracing += result.seconds;
    render::ImageMetadata meta = describeRender(settings, scene, result.camera, a.script);
    meta.floats.push_back({"hashire:shutter_deg", static_cast<float>(a.shutterDeg)});
    const MotionState s = timeline.stateAt(t);
    meta.ints.push_back({"hashire:frame_number", f});
    meta.floats.push_back({"hashire:time_s", static_cast<float>(t)});
    meta.floats.push_back({"hashire:speed_kmh", static_cast<float>(s.speedKmh * s.runWeight)});
    meta.floats.push_back({"hashire:heading_deg", static_cast<float>(s.heading * 180.0 / M_PI)});
    meta.strings.push_back({"hashire:state", s.state});
    meta.strings.push_back({"hashire:command", s.event >= 0 ? script.events[static_cast<std::size_t>(s.event)].input : ""});
    for (const auto& p : patterns) render::writeImage(result.film, expandFramePattern(p, f), a.render.output, meta);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / (f + 1) * (frames - f - 1);
    const std::string line = fmt::format("frame {}/{}  {:.1f} s elapsed, ETA {:.0f} s, {:.1f} Mrays/s", f + 1, frames, elapsed, eta,
                                         render::millions(result.rays.total()) / result.seconds);
    if (terminal) fmt::print("\r{}   ", line), std::fflush(stdout);
    else if (!a.quiet) fmt::print("{}\n", line);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (terminal) fmt::print("\n");
  if (!a.quiet)
    fmt::print("rendered {} frames in {:.1f} s ({:.2f} s per frame, {:.0f} % tracing): {}\n", frames, total, total / frames,
               100.0 * tracing / total, expandFramePattern(patterns.back(), 0));
  return 0;
}

}  // namespace

Runner addRender(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("render", "render a command script to a frame sequence (docs/commands.md)");
  cmd->add_option("script", args->script, "command script")->required();
  cmd->add_option("-o,--output", args->pattern, "frame pattern, e.g. out/run.####.exr or out/run.%04d.png")->required();
  cmd->add_flag("--png", args->png, "also write PNG frames beside EXR ones");
  cmd->add_option("--shutter", args->shutterDeg, "shutter angle in degrees (motion blur); 0 for none")->capture_default_str();
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but warnings and errors");
  addRenderOptions(*cmd, args->render);
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
