// The resolved settings: every thing that decides a film's pixels changes the hash (files by their
// bytes), nothing else does, and the document reads back exactly.

#include "sequence/resolved_settings.h"

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "base/atomic_file.h"
#include "base/text_file.h"
#include "base/user_error.h"

namespace hashire::sequence {
namespace {

namespace fs = std::filesystem;

const char* kModels = HASHIRE_SOURCE_DIR "/motion/models";

// A scratch folder, removed afterwards.
struct Scratch {
  fs::path dir = fs::temp_directory_path() /
                 ("hashire-resolved-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string file(const std::string& name, const std::string& text) const {
    const std::string path = (dir / name).string();
    writeFileAtomically(path, text);
    return path;
  }
};

ResolvedSettings sample() {
  ResolvedSettings r;
  r.script = "s.txt", r.scriptHash = fnv1a("fps = 24\n0 走れ\n");
  r.models = "motion/models", r.runningForm = "fourier", r.runningModelHash = fnv1a("r"), r.jumpingModelHash = fnv1a("j");
  r.width = 320, r.height = 180, r.spp = 8, r.bounces = 1;
  r.exrCompression = "zips:1";
  return r;
}
std::string hashOf(const ResolvedSettings& r) { return settingsHash(toJson(r)); }

TEST(ResolvedSettings, TheHashIsStableAndFnv1a) {
  EXPECT_EQ(hashOf(sample()), hashOf(sample()));
  EXPECT_EQ(hashOf(sample()).size(), 16u);
  // The reference values of FNV-1a 64 (www.isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(fnv1a(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a("foobar"), "85944171f73967e8");
}

// Every setting that decides pixels, changed one at a time: each must change the hash, and no two
// changes may collide.
TEST(ResolvedSettings, TheHashChangesWhenAnythingThatDecidesPixelsChanges) {
  using Change = std::function<void(ResolvedSettings&)>;
  const std::map<std::string, Change> changes = {
      {"script text", [](ResolvedSettings& r) { r.scriptHash = fnv1a("edited"); }},
      {"script path", [](ResolvedSettings& r) { r.script = "t.txt"; }},
      {"models folder", [](ResolvedSettings& r) { r.models = "other/models"; }},
      {"running form", [](ResolvedSettings& r) { r.runningForm = "sine"; }},
      {"running model bytes", [](ResolvedSettings& r) { r.runningModelHash = fnv1a("refit"); }},
      {"jumping model bytes", [](ResolvedSettings& r) { r.jumpingModelHash = fnv1a("refit"); }},
      {"fps", [](ResolvedSettings& r) { r.settings.fps = 25; }},
      {"duration", [](ResolvedSettings& r) { r.settings.duration = 4.0; }},
      {"speed", [](ResolvedSettings& r) { r.settings.speedKmh = 12; }},
      {"body_height", [](ResolvedSettings& r) { r.settings.bodyHeight = 1.8; }},
      {"jump_distance", [](ResolvedSettings& r) { r.settings.jumpDistance = 1.5; }},
      {"model", [](ResolvedSettings& r) { r.settings.model = "fourier"; }},
      {"camera", [](ResolvedSettings& r) { r.settings.camera = "fixed"; }},
      {"camera_azimuth", [](ResolvedSettings& r) { r.settings.cameraAzimuth = -40; }},
      {"camera_elevation", [](ResolvedSettings& r) { r.settings.cameraElevation = 20; }},
      {"camera_view_height", [](ResolvedSettings& r) { r.settings.cameraViewHeight = 4; }},
      {"seed", [](ResolvedSettings& r) { r.settings.seed = 1; }},
      {"seed's high bits", [](ResolvedSettings& r) { r.settings.seed = 1ULL << 40; }},
      {"width", [](ResolvedSettings& r) { r.width = 321; }},
      {"height", [](ResolvedSettings& r) { r.height = 181; }},
      {"spp", [](ResolvedSettings& r) { r.spp = 16; }},
      {"bounces", [](ResolvedSettings& r) { r.bounces = 2; }},
      {"noise threshold", [](ResolvedSettings& r) { r.noiseThreshold = 0.01; }},
      {"shutter", [](ResolvedSettings& r) { r.shutterDeg = 90; }},
      {"shutter off", [](ResolvedSettings& r) { r.shutterDeg = 0; }},
      {"exposure", [](ResolvedSettings& r) { r.exposureEv = 0.5f; }},
      {"float EXR", [](ResolvedSettings& r) { r.floatExr = true; }},
      {"EXR codec", [](ResolvedSettings& r) { r.exrCompression = "piz"; }},
      {"EXR channels", [](ResolvedSettings& r) { r.exrChannels = "rgba"; }},
      {"burn-in", [](ResolvedSettings& r) { r.burnInFont = "f.ttf", r.burnInFontHash = fnv1a("font"); }},
      {"burn-in font bytes", [](ResolvedSettings& r) { r.burnInFont = "f.ttf", r.burnInFontHash = fnv1a("another font"); }},
  };
  const std::string base = hashOf(sample());
  std::map<std::string, std::string> seen = {{base, "(unchanged)"}};
  for (const auto& [name, change] : changes) {
    ResolvedSettings r = sample();
    change(r);
    const std::string h = hashOf(r);
    EXPECT_NE(h, base) << name << " does not change the hash";
    const auto [it, fresh] = seen.emplace(h, name);
    EXPECT_TRUE(fresh) << name << " hashes like " << it->second;
  }
}

// A refit written into the same models folder, and another font file at the same path, are other
// looks: what is hashed is the files' bytes. The thread count and the frame number are not.
TEST(ResolvedSettings, FilesCountByTheirBytesAndTheThreadCountNotAtAll) {
  Scratch s;
  const fs::path models = s.dir / "models";
  fs::create_directories(models);
  for (const char* name : {"running_sine.json", "running_fourier.json", "jumping.json"}) fs::copy_file(fs::path(kModels) / name, models / name);
  const std::string script = s.file("s.txt", "0 走れ\n2 跳躍\n");
  const std::string font = s.file("font.ttf", "glyphs");
  FilmLook look;
  look.burnInFont = font;
  const LoadedScript loaded = loadScript(script, models.string());
  const std::string base = hashOf(resolveSettings(loaded, look));

  FilmLook threads = look;
  threads.render.threads = 7, threads.render.frame = 12;
  EXPECT_EQ(hashOf(resolveSettings(loaded, threads)), base);

  s.file("font.ttf", "other glyphs");
  EXPECT_NE(hashOf(resolveSettings(loaded, look)), base) << "the font's bytes";
  s.file("font.ttf", "glyphs");
  EXPECT_EQ(hashOf(resolveSettings(loaded, look)), base);

  // A refit: the jumping model's text changes (an extra space keeps it valid JSON).
  writeFileAtomically((models / "jumping.json").string(), readTextFile((models / "jumping.json").string()) + " ");
  EXPECT_NE(hashOf(resolveSettings(loadScript(script, models.string()), look)), base) << "the model files' bytes";
}

TEST(ResolvedSettings, TheDocumentReadsBackExactly) {
  ResolvedSettings r = sample();
  r.settings.seed = 18446744073709551557ULL;  // the largest 64-bit prime: every bit counts
  r.settings.duration = 7.25;
  r.burnInFont = "/usr/share/fonts/x.ttf", r.burnInFontHash = fnv1a("x");
  const std::string json = toJson(r);
  const ResolvedSettings back = resolvedSettingsFromJson(json, "run.settings.json");
  EXPECT_EQ(toJson(back), json);
  EXPECT_EQ(back.settings.seed, r.settings.seed);
  EXPECT_EQ(nlohmann::json::parse(json)["seed"].get<std::uint64_t>(), r.settings.seed);
  const ResolvedSettings plain = resolvedSettingsFromJson(toJson(sample()), "run.settings.json");
  EXPECT_FALSE(plain.burnInFont.has_value());
  EXPECT_FALSE(plain.settings.duration.has_value());
  // Adaptive sampling is in the document only when on: a film without it keeps its old hash.
  EXPECT_EQ(plain.noiseThreshold, 0.0);
  EXPECT_FALSE(nlohmann::json::parse(toJson(sample())).contains("noise_threshold"));
  ResolvedSettings adaptive = sample();
  adaptive.noiseThreshold = 0.02;
  EXPECT_EQ(resolvedSettingsFromJson(toJson(adaptive), "run.settings.json").noiseThreshold, 0.02);
}

// What a hand-edited or foreign file gets: the file and the field named.
TEST(ResolvedSettings, ABadDocumentNamesTheFileAndTheField) {
  auto message = [](const std::string& text) {
    try {
      resolvedSettingsFromJson(text, "run.settings.json");
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(toJson(sample()));
  auto without = j;
  without.erase("spp");
  EXPECT_NE(message(without.dump()).find("run.settings.json"), std::string::npos);
  EXPECT_NE(message(without.dump()).find("spp"), std::string::npos) << message(without.dump());
  auto extra = j;
  extra["spp_typo"] = 3;
  EXPECT_NE(message(extra.dump()).find("spp_typo: unknown field"), std::string::npos) << message(extra.dump());
  auto wrong = j;
  wrong["camera"]["azimuth_deg"] = "east";
  EXPECT_NE(message(wrong.dump()).find("camera.azimuth_deg"), std::string::npos) << message(wrong.dump());
  EXPECT_NE(message("{\"fps\": ").find("run.settings.json:1:9: invalid JSON"), std::string::npos) << message("{\"fps\": ");
}

}  // namespace
}  // namespace hashire::sequence
