#include "sequence/resolved_settings.h"

#include <cstdint>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace hashire::sequence {

std::string resolvedSettingsJson(const SequenceLook& look) {
  const auto& s = look.script->settings;
  const auto& r = look.render;
  nlohmann::ordered_json j = {
      {"script", look.scriptPath},
      {"script_fnv1a", settingsHash(look.scriptText)},
      {"fps", s.fps},
      {"speed_kmh", s.speedKmh},
      {"body_height_m", s.bodyHeight},
      {"jump_distance_m", s.jumpDistance},
      {"model", s.model},
      {"models", look.modelsDir},
      {"camera", {{"mode", s.camera}, {"azimuth_deg", s.cameraAzimuth}, {"elevation_deg", s.cameraElevation},
                  {"view_height_m", s.cameraViewHeight}}},
      {"seed", s.seed},
      {"width", r.width},
      {"height", r.height},
      {"spp", r.spp},
      {"bounces", r.bounces},
      {"shutter_deg", look.shutterDeg},
      {"exposure_ev", look.output.exposureEv},
      {"float_exr", look.output.floatExr},
      {"exr_compression", look.output.exrCompression},
      {"burn_in", look.burnIn ? nlohmann::ordered_json(look.burnInFont) : nlohmann::ordered_json(false)},
      {"software", "hashire " HASHIRE_VERSION},
  };
  return j.dump(1) + "\n";
}

std::string settingsHash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}", h);
}

}  // namespace hashire::sequence
