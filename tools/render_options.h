#pragma once
// The image options every rendering subcommand shares (--width, --spp, ...).

#include <string>

#include <CLI/CLI.hpp>

#include "renderer/image_output.h"
#include "renderer/render_settings.h"

namespace hashire::tools {

struct RenderOptions {
  render::RenderSettings settings;
  render::OutputOptions output;
};

// `frameOption`: whether --frame (the frame number, for one image's noise) is offered; a sequence
// numbers its own frames.
void addRenderOptions(CLI::App& command, RenderOptions& options, bool frameOption = false);

}  // namespace hashire::tools
