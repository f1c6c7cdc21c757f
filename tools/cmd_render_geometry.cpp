// hashire render-geometry GEOMETRY.json -o OUT [-o OUT2 ...]: renders one static scene.

#include <fmt/format.h>

#include "base/user_error.h"
#include "geometry/scene_json.h"
#include "renderer/embree_device.h"
#include "renderer/image_library.h"
#include "renderer/render_frame.h"
#include "renderer/traceable_scene.h"
#include "sequence/frame_metadata.h"
#include "tools/render_options.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

struct Args {
  std::string geometry;
  std::vector<std::string> outputs;
  RenderOptions render;
  bool quiet = false;
};

int run(const Args& args) {
  // Every check that can fail on user input happens before the first ray.
  render::validate(args.render.settings);
  render::validate(args.render.output);
  for (const auto& out : args.outputs) render::checkOutputPath(out);
  const SceneDescription scene = loadScene(args.geometry);

  const render::EmbreeDevice device;
  const render::TraceableScene traceable(device, scene);
  // Beside the render, now that Embree and oneTBB have started (image_library.h), if an output needs it.
  if (std::any_of(args.outputs.begin(), args.outputs.end(), render::needsImageLibrary)) render::preloadImageLibrary();
  const render::FrameResult frame = render::renderFrame(traceable, scene, args.render.settings);
  const auto metadata = sequence::describeRender(args.render.settings, scene, frame.camera, args.geometry);
  for (const auto& out : args.outputs) {
    render::writeImage(frame.film, out, args.render.output, metadata);
    if (!args.quiet) fmt::print("wrote {}\n", out);
  }
  if (!args.quiet) {
    const auto& s = args.render.settings;
    // Adaptive: the samples a pixel took on average (every sample is one camera ray).
    const std::string spp = s.adaptive()
                                ? fmt::format("at most {} spp ({:.1f} a pixel at noise threshold {})", s.spp,
                                              static_cast<double>(frame.rays.camera) / (static_cast<double>(s.width) * s.height), s.noiseThreshold)
                                : fmt::format("{} spp", s.spp);
    fmt::print("{}x{}, {}: {:.2f} s, {:.1f} M rays ({:.1f} Mrays/s)\n", s.width, s.height, spp, frame.seconds, render::millions(frame.rays.total()),
               render::millions(frame.rays.total()) / frame.seconds);
  }
  return 0;
}

}  // namespace

Runner addRenderGeometry(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("render-geometry", "render a static capsule/sphere scene (docs/geometry.md)");
  cmd->add_option("geometry", args->geometry, "scene JSON file")->required();
  cmd->add_option("-o,--output", args->outputs, "output image (.exr linear with AOVs, .png/.jpg/.tif display); repeatable")->required();
  addRenderOptions(*cmd, args->render, /*oneImage=*/true);
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing on success");
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
