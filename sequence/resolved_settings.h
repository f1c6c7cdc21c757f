#pragma once
// Everything that decides a sequence's pixels, as one JSON document: written beside the sequence
// (run.settings.json) and hashed onto every frame, so that a frame can be traced back to exactly how
// it was made, and `--resume` can tell a finished frame of these settings from one of others.
// Frame selection (--frames, --chunk) and the overwrite policy are not in it: they choose which
// frames are made, not what they look like.

#include <string>

#include "motion/script/script.h"
#include "renderer/image_output.h"
#include "renderer/render_settings.h"

namespace hashire::sequence {

struct SequenceLook {
  std::string scriptPath, modelsDir;
  std::string scriptText;  // hashed into the document: an edited script is another look
  const motion::Script* script = nullptr;
  render::RenderSettings render;
  render::OutputOptions output;
  double shutterDeg = 180.0;
  bool burnIn = false;
  std::string burnInFont;
};

std::string resolvedSettingsJson(const SequenceLook& look);
// FNV-1a 64 of the text, as 16 hex digits.
std::string settingsHash(const std::string& resolvedJson);

}  // namespace hashire::sequence
