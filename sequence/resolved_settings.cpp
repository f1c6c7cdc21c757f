#include "sequence/resolved_settings.h"

#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "base/user_error.h"

namespace hashire::sequence {

ResolvedSettings resolveSettings(const LoadedScript& script, const FilmLook& look) {
  ResolvedSettings r;
  r.script = script.path;
  r.scriptHash = fnv1a(script.text);
  r.settings = script.script().settings;
  r.models = script.modelsDir;
  r.runningForm = script.runningForm;
  r.runningModelHash = script.runningModelHash;
  r.jumpingModelHash = script.jumpingModelHash;
  r.width = look.render.width, r.height = look.render.height, r.spp = look.render.spp, r.bounces = look.render.bounces;
  r.shutterDeg = look.shutterDeg;
  r.exposureEv = look.output.exposureEv;
  r.floatExr = look.output.floatExr;
  r.exrCompression = look.output.exrCompression;
  r.burnInFont = look.burnInFont;
  if (look.burnInFont) r.burnInFontHash = fnv1a(readTextFile(*look.burnInFont));
  return r;
}

std::string toJson(const ResolvedSettings& r) {
  const auto& s = r.settings;
  nlohmann::ordered_json j = {
      {"script", r.script},
      {"script_fnv1a", r.scriptHash},
      {"fps", s.fps},
      {"duration_s", s.duration ? nlohmann::ordered_json(*s.duration) : nlohmann::ordered_json(nullptr)},
      {"speed_kmh", s.speedKmh},
      {"body_height_m", s.bodyHeight},
      {"jump_distance_m", s.jumpDistance},
      {"model", s.model},
      {"models", r.models},
      {"running_model", {{"form", r.runningForm}, {"fnv1a", r.runningModelHash}}},
      {"jumping_model_fnv1a", r.jumpingModelHash},
      {"camera", {{"mode", s.camera}, {"azimuth_deg", s.cameraAzimuth}, {"elevation_deg", s.cameraElevation}, {"view_height_m", s.cameraViewHeight}}},
      {"seed", s.seed},
      {"width", r.width},
      {"height", r.height},
      {"spp", r.spp},
      {"bounces", r.bounces},
      {"shutter_deg", r.shutterDeg},
      {"exposure_ev", r.exposureEv},
      {"float_exr", r.floatExr},
      {"exr_compression", r.exrCompression},
      {"burn_in", r.burnInFont ? nlohmann::ordered_json{{"font", *r.burnInFont}, {"fnv1a", r.burnInFontHash}} : nlohmann::ordered_json(false)},
      {"software", r.software},
  };
  return j.dump(1) + "\n";
}

namespace {

// Reads one object's fields by name, each at most once, and names what is wrong.
class Fields {
 public:
  Fields(const nlohmann::json& object, std::string file, std::string prefix) : j_(object), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!j_.is_object()) fail("", "expected a JSON object");
  }
  const nlohmann::json& at(const std::string& name) {
    used_.insert(name);
    if (!j_.contains(name)) fail(name, "missing");
    return j_[name];
  }
  template <typename T>
  T get(const std::string& name) {
    const nlohmann::json& v = at(name);
    try {
      return v.get<T>();
    } catch (const nlohmann::json::exception&) {
      fail(name, fmt::format("has the wrong type ({})", v.type_name()));
    }
  }
  // After every field was read: anything else is unknown (a typo, or another version's file).
  void finish() {
    for (const auto& [name, value] : j_.items())
      if (!used_.count(name)) fail(name, "unknown field");
  }
  [[noreturn]] void fail(const std::string& name, const std::string& why) const { throw UserError(SourceLocation{file_, 0, 0, prefix_ + name}, why); }

 private:
  const nlohmann::json& j_;
  std::string file_, prefix_;
  std::set<std::string> used_;
};

}  // namespace

ResolvedSettings resolvedSettingsFromJson(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw UserError(SourceLocation{file, 0, 0, {}}, fmt::format("not JSON: {}", e.what()));
  }
  Fields f(j, file, "");
  ResolvedSettings r;
  auto& s = r.settings;
  r.script = f.get<std::string>("script");
  r.scriptHash = f.get<std::string>("script_fnv1a");
  s.fps = f.get<double>("fps");
  if (const auto& d = f.at("duration_s"); !d.is_null()) s.duration = f.get<double>("duration_s");
  s.speedKmh = f.get<double>("speed_kmh");
  s.bodyHeight = f.get<double>("body_height_m");
  s.jumpDistance = f.get<double>("jump_distance_m");
  s.model = f.get<std::string>("model");
  r.models = f.get<std::string>("models");
  {
    Fields m(f.at("running_model"), file, "running_model.");
    r.runningForm = m.get<std::string>("form");
    r.runningModelHash = m.get<std::string>("fnv1a");
    m.finish();
  }
  r.jumpingModelHash = f.get<std::string>("jumping_model_fnv1a");
  {
    Fields c(f.at("camera"), file, "camera.");
    s.camera = c.get<std::string>("mode");
    s.cameraAzimuth = c.get<double>("azimuth_deg");
    s.cameraElevation = c.get<double>("elevation_deg");
    s.cameraViewHeight = c.get<double>("view_height_m");
    c.finish();
  }
  s.seed = f.get<std::uint64_t>("seed");
  r.width = f.get<int>("width");
  r.height = f.get<int>("height");
  r.spp = f.get<int>("spp");
  r.bounces = f.get<int>("bounces");
  r.shutterDeg = f.get<double>("shutter_deg");
  r.exposureEv = f.get<float>("exposure_ev");
  r.floatExr = f.get<bool>("float_exr");
  r.exrCompression = f.get<std::string>("exr_compression");
  if (const auto& b = f.at("burn_in"); !b.is_boolean()) {
    Fields font(b, file, "burn_in.");
    r.burnInFont = font.get<std::string>("font");
    r.burnInFontHash = font.get<std::string>("fnv1a");
    font.finish();
  } else if (b.get<bool>()) {
    f.fail("burn_in", "is true: give the font and its hash, or false");
  }
  r.software = f.get<std::string>("software");
  f.finish();
  return r;
}

}  // namespace hashire::sequence
