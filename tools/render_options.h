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

// `oneImage`: whether --frame (the frame number, for one image's noise) and --seed are offered. A
// sequence numbers its own frames and takes its seed from the script's `seed` setting (so that the
// resolved settings, and --resume, know it): offering them there would do nothing.
void addRenderOptions(CLI::App& command, RenderOptions& options, bool oneImage = false);

}  // namespace hashire::tools
