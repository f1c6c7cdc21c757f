#include "sequence/resolved_settings.h"

#include <functional>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "motion/script/script.h"

namespace hashire::sequence {
namespace {

const std::string kScriptText = "fps = 24\n0 走れ\n2 右折\n";

struct Fixture {
  motion::Script script = motion::parseScript(kScriptText, "s.txt");
  SequenceLook look;
  Fixture() {
    look.scriptPath = "s.txt";
    look.modelsDir = "motion/models";
    look.scriptText = kScriptText;
    look.script = &script;
    look.render.width = 320;
    look.render.height = 180;
    look.render.spp = 8;
    look.burnInFont = "/usr/share/fonts/opentype/ipafont-gothic/ipag.ttf";
  }
  std::string hash() const { return settingsHash(resolvedSettingsJson(look)); }
};

TEST(ResolvedSettings, TheHashIsStable) {
  Fixture a, b;
  EXPECT_EQ(a.hash(), a.hash());
  EXPECT_EQ(a.hash(), b.hash()) << "two identical looks hash differently";
  EXPECT_EQ(resolvedSettingsJson(a.look), resolvedSettingsJson(b.look));
  EXPECT_EQ(a.hash().size(), 16u);
  EXPECT_EQ(a.hash().find_first_not_of("0123456789abcdef"), std::string::npos) << a.hash();
}

TEST(ResolvedSettings, TheDocumentIsOneJsonObject) {
  Fixture f;
  const auto j = nlohmann::json::parse(resolvedSettingsJson(f.look));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["fps"], 24.0);
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["spp"], 8);
  EXPECT_EQ(j["script"], "s.txt");
  EXPECT_EQ(j["burn_in"], false);
}

// Every setting that decides pixels, changed one at a time: each must change the hash, and no two
// changes may collide.
TEST(ResolvedSettings, TheHashChangesWhenAnySettingChanges) {
  using Change = std::function<void(Fixture&)>;
  const std::map<std::string, Change> changes = {
      {"script text", [](Fixture& f) { f.look.scriptText += "# edited\n"; }},
      {"script path", [](Fixture& f) { f.look.scriptPath = "t.txt"; }},
      {"models folder", [](Fixture& f) { f.look.modelsDir = "other/models"; }},
      {"fps", [](Fixture& f) { f.script.settings.fps = 25; }},
      {"speed", [](Fixture& f) { f.script.settings.speedKmh = 12; }},
      {"body_height", [](Fixture& f) { f.script.settings.bodyHeight = 1.8; }},
      {"jump_distance", [](Fixture& f) { f.script.settings.jumpDistance = 1.5; }},
      {"model", [](Fixture& f) { f.script.settings.model = "fourier"; }},
      {"camera", [](Fixture& f) { f.script.settings.camera = "fixed"; }},
      {"camera_azimuth", [](Fixture& f) { f.script.settings.cameraAzimuth = -40; }},
      {"camera_elevation", [](Fixture& f) { f.script.settings.cameraElevation = 20; }},
      {"camera_view_height", [](Fixture& f) { f.script.settings.cameraViewHeight = 4; }},
      {"seed", [](Fixture& f) { f.script.settings.seed = 1; }},
      {"width", [](Fixture& f) { f.look.render.width = 321; }},
      {"height", [](Fixture& f) { f.look.render.height = 181; }},
      {"spp", [](Fixture& f) { f.look.render.spp = 16; }},
      {"bounces", [](Fixture& f) { f.look.render.bounces = 2; }},
      {"shutter", [](Fixture& f) { f.look.shutterDeg = 90; }},
      {"shutter off", [](Fixture& f) { f.look.shutterDeg = 0; }},
      {"exposure", [](Fixture& f) { f.look.output.exposureEv = 0.5f; }},
      {"float EXR", [](Fixture& f) { f.look.output.floatExr = true; }},
      {"burn-in", [](Fixture& f) { f.look.burnIn = true; }},
      {"burn-in font", [](Fixture& f) { f.look.burnIn = true, f.look.burnInFont = "other.ttf"; }},
  };
  const std::string base = Fixture().hash();
  std::map<std::string, std::string> seen = {{base, "(unchanged)"}};
  for (const auto& [name, change] : changes) {
    Fixture f;
    change(f);
    const std::string h = f.hash();
    EXPECT_NE(h, base) << name << " does not change the hash";
    const auto [it, fresh] = seen.emplace(h, name);
    EXPECT_TRUE(fresh) << name << " hashes like " << it->second;
  }
}

// What chooses which frames are made, or how fast, is not part of the look.
TEST(ResolvedSettings, WhatDoesNotChangePixelsDoesNotChangeTheHash) {
  const std::string base = Fixture().hash();
  Fixture threads;
  threads.look.render.threads = 7;
  EXPECT_EQ(threads.hash(), base) << "--threads";
  Fixture frame;
  frame.look.render.frame = 12;
  EXPECT_EQ(frame.hash(), base) << "the frame number (set per frame)";
  Fixture font;
  font.look.burnInFont = "other.ttf";  // no burn-in: the font is not used
  EXPECT_EQ(font.hash(), base) << "the burn-in font without --burn-in";
}

TEST(SettingsHash, IsFnv1a64) {
  // The reference values of FNV-1a 64 (www.isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(settingsHash(""), "cbf29ce484222325");
  EXPECT_EQ(settingsHash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(settingsHash("foobar"), "85944171f73967e8");
  EXPECT_NE(settingsHash("ab"), settingsHash("ba"));
}

}  // namespace
}  // namespace hashire::sequence
