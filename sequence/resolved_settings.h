#pragma once
// Everything that decides a sequence's pixels, as one JSON document: written beside the sequence
// (run.settings.json) and hashed onto every frame, so that a frame can be traced back to exactly how
// it was made, and `--resume` can tell a finished frame of these settings from one of others. The
// document reads back (resolvedSettingsFromJson), so a render can be repeated from it.
//
// Files decide pixels by their bytes, not their names: the script's text, the two model files and
// the burn-in font are hashed (FNV-1a 64), so a refit into the same folder is a new look. Frame
// selection (--frames, --chunk), the overwrite policy and the thread count are not in it: they choose
// which frames are made and how fast, not what they look like.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/script/script.h"
#include "renderer/image_output.h"
#include "renderer/render_settings.h"
#include "sequence/loaded_script.h"

namespace hashire::sequence {

// How a film of a script is to look, apart from the script itself.
struct FilmLook {
  render::RenderSettings render;
  render::OutputOptions output;
  double shutterDeg = 180.0;
  std::optional<std::string> burnInFont;  // set: the latest command is burnt in with this font
};

struct ResolvedSettings {
  std::string script, scriptHash;  // the path as given and the FNV-1a of its text
  motion::ScriptSettings settings;
  std::string models, runningForm, runningModelHash, jumpingModelHash;
  bool cameraViewHeightGiven = false;  // camera_view_height set in the script (a fixed camera frames the path otherwise)
  int width = 0, height = 0, spp = 0, bounces = 0;
  double noiseThreshold = 0.0;  // adaptive sampling; in the document only when on, so older documents read the same
  double shutterDeg = 180.0;
  float exposureEv = 0.0f;
  bool floatExr = false;
  std::string exrCompression;
  std::string exrChannels = "all";
  std::optional<std::string> burnInFont;
  std::string burnInFontHash;  // of the font's bytes, when burnt in
  std::string software = "hashire " HASHIRE_VERSION;
  // A race: each runner's name and own settings (a sweep's race sets them apart from the script's
  // text); empty for one runner, whose settings are `settings`.
  struct Runner {
    std::string name;
    motion::ScriptSettings settings;
    bool operator==(const Runner&) const = default;
  };
  std::vector<Runner> runners;
};

// The settings of a film of `script` with `look` (reads the burn-in font to hash it).
ResolvedSettings resolveSettings(const LoadedScript& script, const FilmLook& look);

std::string toJson(const ResolvedSettings& settings);
// Throws UserError naming `file` and the field for anything missing, of the wrong type or unknown.
ResolvedSettings resolvedSettingsFromJson(const std::string& text, const std::string& file);

// FNV-1a 64 of the text, as 16 hex digits: what each frame carries as hashire:settings_hash.
inline std::string settingsHash(const std::string& resolvedJson) { return fnv1a(resolvedJson); }

}  // namespace hashire::sequence
