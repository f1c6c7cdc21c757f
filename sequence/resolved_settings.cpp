#include "sequence/resolved_settings.h"

#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/json_document.h"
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
  r.cameraViewHeightGiven = script.script().settingLines.count("camera_view_height") > 0;  // a fixed camera frames the path otherwise
  r.width = look.render.width, r.height = look.render.height, r.spp = look.render.spp, r.bounces = look.render.bounces;
  r.noiseThreshold = look.render.noiseThreshold;
  r.shutterDeg = look.shutterDeg;
  r.exposureEv = look.output.exposureEv;
  r.floatExr = look.output.floatExr;
  r.exrCompression = look.output.exrCompression;
  r.exrChannels = look.output.exrChannels;
  r.burnInFont = look.burnInFont;
  if (look.burnInFont) r.burnInFontHash = fnv1a(readTextFile(*look.burnInFont));
  if (!script.race.solo())
    for (std::size_t i = 0; i < script.race.size(); ++i) {
      ResolvedSettings::Runner runner{script.race.name(i), script.race[i].script().settings};
      runner.settings.colour = motion::raceColour(script.race[i], i);  // what they wear, the race's colours too
      r.runners.push_back(std::move(runner));
    }
  return r;
}

namespace {

// What a race's runner has of their own (the film's settings are every runner's).
nlohmann::ordered_json runnerJson(const ResolvedSettings::Runner& runner) {
  const auto& s = runner.settings;
  return {{"name", runner.name},
          {"speed_kmh", s.speedKmh},
          {"body_height_m", s.bodyHeight},
          {"jump_distance_m", s.jumpDistance},
          {"start_xz", {s.start[0], s.start[1]}},
          {"start_heading_deg", s.startHeadingDeg},
          {"colour", s.colour ? nlohmann::ordered_json{(*s.colour)[0], (*s.colour)[1], (*s.colour)[2]} : nlohmann::ordered_json(nullptr)}};
}

ResolvedSettings::Runner runnerFromJson(const JsonDocument& doc, const Json& j, const std::string& at, const motion::ScriptSettings& film) {
  JsonObject o(doc, j, at);
  ResolvedSettings::Runner r{o.string("name"), film};
  auto& s = r.settings;
  s.speedKmh = o.number("speed_kmh");
  s.bodyHeight = o.number("body_height_m");
  s.jumpDistance = o.number("jump_distance_m");
  const Json& start = o.required("start_xz");
  doc.array(start, at + ".start_xz", 2);
  s.start = {doc.number(start[0], at + ".start_xz[0]"), doc.number(start[1], at + ".start_xz[1]")};
  s.startHeadingDeg = o.number("start_heading_deg");
  if (const Json& c = o.required("colour"); !c.is_null()) {
    doc.array(c, at + ".colour", 3);
    s.colour = std::array<double, 3>{doc.number(c[0], at + ".colour[0]"), doc.number(c[1], at + ".colour[1]"), doc.number(c[2], at + ".colour[2]")};
  }
  o.finish();
  return r;
}

}  // namespace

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
      {"camera",
       {{"mode", s.camera},
        {"azimuth_deg", s.cameraAzimuth},
        {"elevation_deg", s.cameraElevation},
        {"view_height_m", s.cameraViewHeight},
        {"view_height_given", r.cameraViewHeightGiven},
        {"target_xz", s.cameraTarget ? nlohmann::ordered_json::array({(*s.cameraTarget)[0], (*s.cameraTarget)[1]}) : nlohmann::ordered_json(nullptr)},
        {"follow", s.cameraFollow}}},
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
  // Written only when on: a film rendered without it keeps the settings hash it always had.
  if (r.noiseThreshold > 0.0) j["noise_threshold"] = r.noiseThreshold;
  if (r.exrChannels != "all") j["exr_channels"] = r.exrChannels;  // likewise
  if (!r.runners.empty()) {
    j["runners"] = nlohmann::ordered_json::array();
    for (const auto& runner : r.runners) j["runners"].push_back(runnerJson(runner));
  }
  return j.dump(1) + "\n";
}

ResolvedSettings resolvedSettingsFromJson(const std::string& text, const std::string& file) {
  const JsonDocument doc(text, file);
  JsonObject f(doc, doc.root(), "");
  ResolvedSettings r;
  auto& s = r.settings;
  r.script = f.string("script");
  r.scriptHash = f.string("script_fnv1a");
  s.fps = f.number("fps");
  if (const Json& d = f.required("duration_s"); !d.is_null()) s.duration = doc.number(d, "duration_s");
  s.speedKmh = f.number("speed_kmh");
  s.bodyHeight = f.number("body_height_m");
  s.jumpDistance = f.number("jump_distance_m");
  s.model = f.string("model");
  r.models = f.string("models");
  {
    JsonObject m(doc, f.required("running_model"), "running_model");
    r.runningForm = m.string("form");
    r.runningModelHash = m.string("fnv1a");
    m.finish();
  }
  r.jumpingModelHash = f.string("jumping_model_fnv1a");
  {
    JsonObject c(doc, f.required("camera"), "camera");
    s.camera = c.string("mode");
    s.cameraAzimuth = c.number("azimuth_deg");
    s.cameraElevation = c.number("elevation_deg");
    s.cameraViewHeight = c.number("view_height_m");
    r.cameraViewHeightGiven = c.boolean("view_height_given");
    if (const Json& target = c.required("target_xz"); !target.is_null()) {
      doc.array(target, "camera.target_xz", 2);
      s.cameraTarget = std::array<double, 2>{doc.number(target[0], "camera.target_xz[0]"), doc.number(target[1], "camera.target_xz[1]")};
    }
    s.cameraFollow = c.string("follow");
    c.finish();
  }
  s.seed = doc.unsignedInteger(f.required("seed"), "seed");
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
  r.width = static_cast<int>(f.integer("width", 1, kIntMax));
  r.height = static_cast<int>(f.integer("height", 1, kIntMax));
  r.spp = static_cast<int>(f.integer("spp", 1, kIntMax));
  r.bounces = static_cast<int>(f.integer("bounces", 0, kIntMax));
  r.shutterDeg = f.number("shutter_deg");
  r.exposureEv = static_cast<float>(f.number("exposure_ev"));
  r.floatExr = f.boolean("float_exr");
  r.exrCompression = f.string("exr_compression");
  if (const Json& b = f.required("burn_in"); !b.is_boolean()) {
    JsonObject font(doc, b, "burn_in");
    r.burnInFont = font.string("font");
    r.burnInFontHash = font.string("fnv1a");
    font.finish();
  } else if (b.get<bool>()) {
    f.fail("burn_in", "is true: give the font and its hash, or false");
  }
  r.software = f.string("software");
  f.read("noise_threshold", r.noiseThreshold);
  f.read("exr_channels", r.exrChannels);
  if (const Json* runners = f.optional("runners")) {
    if (!runners->is_array()) f.fail("runners", "expected an array of each runner's settings");
    for (std::size_t i = 0; i < runners->size(); ++i) r.runners.push_back(runnerFromJson(doc, (*runners)[i], JsonDocument::index("runners", i), s));
  }
  f.finish();
  return r;
}

}  // namespace hashire::sequence
