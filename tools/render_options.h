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

void addRenderOptions(CLI::App& command, RenderOptions& options);

}  // namespace hashire::tools
