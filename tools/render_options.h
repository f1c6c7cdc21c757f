#pragma once
// The image options every rendering subcommand shares (--width, --spp, ...), and the metadata
// every written image carries.

#include <string>

#include <CLI/CLI.hpp>

#include "geometry/scene_description.h"
#include "renderer/image_output.h"
#include "renderer/render_frame.h"
#include "renderer/render_settings.h"

namespace hashire::tools {

struct RenderOptions {
  render::RenderSettings settings;
  render::OutputOptions output;
};

void addRenderOptions(CLI::App& command, RenderOptions& options);

render::ImageMetadata describeRender(const render::RenderSettings& settings, const SceneDescription& scene,
                                     const render::OrthographicCamera& camera, const std::string& source);

}  // namespace hashire::tools
