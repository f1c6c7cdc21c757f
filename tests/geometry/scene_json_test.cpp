#include "geometry/scene_json.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire {
namespace {

std::string errorOf(const std::string& json) {
  try {
    sceneFromJson(json, "t.json");
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneJson, LoadsTheBenchSceneAsIs) {
  const SceneDescription s = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  ASSERT_EQ(s.capsules.size(), 12u);
  ASSERT_EQ(s.spheres.size(), 1u);
  EXPECT_EQ(s.capsules[0].name, "r_thigh");
  EXPECT_DOUBLE_EQ(s.capsules[0].radius, 0.065);
  EXPECT_DOUBLE_EQ(s.capsules[1].b.y, -0.07797427493757109);
  EXPECT_EQ(s.spheres[0].name, "head");
  EXPECT_DOUBLE_EQ(s.camera.azimuth_deg, -45.0);
  EXPECT_DOUBLE_EQ(s.camera.view_height, 2.6);
}

TEST(SceneJson, VendoredBenchSceneIsTheSharedOne) {
  const std::filesystem::path shared = HASHIRE_SOURCE_DIR "/../shared/bench/pose.json";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << "no ../shared beside the checkout";
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(shared), read(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json"));
}

TEST(SceneJson, RoundTripsEveryField) {
  SceneDescription s = loadScene(HASHIRE_SOURCE_DIR "/scenes/bench/pose.json");
  s.sun.angular_diameter_deg = 0.5;
  s.sky.zenith = {0.1, 0.2, 0.3};
  s.ground.enabled = false;
  s.materials["mine"] = Material{{0.25, 0.5, 0.75}};
  s.spheres[0].material = "mine";
  const SceneDescription back = sceneFromJson(sceneToJson(s), "round-trip");
  EXPECT_EQ(sceneToJson(back), sceneToJson(s));
  EXPECT_EQ(back.spheres[0].material, "mine");
  EXPECT_FALSE(back.ground.enabled);
  EXPECT_DOUBLE_EQ(back.capsules[3].b.x, s.capsules[3].b.x);
}

TEST(SceneJson, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_EQ(errorOf("{\n  \"capsules\": [\n    {\"radius\": NaN}\n  ]\n}"),
            "t.json:3:16: invalid JSON: syntax error while parsing value - invalid literal");
  EXPECT_EQ(errorOf("{\"capsules\": [}"),
            "t.json:1:15: invalid JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal");
}

TEST(SceneJson, RejectsUnknownFieldsEverywhere) {
  EXPECT_EQ(errorOf(R"({"capsule": []})"),
            "t.json:1:2: capsule: unknown field (expected one of: units, up, sun, sky, ground, materials, capsules, spheres, camera)");
  EXPECT_EQ(errorOf(R"({"capsules": [{"a":[0,0,0],"b":[1,0,0],"radius":0.1,"colour":"red"}]})"),
            "t.json:1:53: capsules[0].colour: unknown field (expected one of: name, a, b, radius, material, group)");
  EXPECT_EQ(errorOf(R"({"camera": {"fov": 40}})"),
            "t.json:1:13: camera.fov: unknown field (expected one of: projection, target, azimuth_deg, elevation_deg, view_height)");
}

TEST(SceneJson, RejectsBadValuesNamingTheField) {
  EXPECT_EQ(errorOf(R"({"capsules": [{"a":[0,0,0],"b":[1,0,0],"radius":-0.1}]})"),
            "t.json:1:49: capsules[0].radius: must be a finite number > 0 (got -0.1)");
  EXPECT_EQ(errorOf(R"({"capsules": [{"a":[0,0,0],"b":[1,0,0]}]})"), "t.json:1:15: capsules[0].radius: missing required field");
  EXPECT_EQ(errorOf(R"({"capsules": [{"a":[0,0],"b":[1,0,0],"radius":1}]})"), "t.json:1:20: capsules[0].a: expected an array of 3 elements");
  EXPECT_EQ(errorOf("{\n \"spheres\": [{\"center\":[0,1e999,0],\"radius\":1}]}"), "t.json:2:27: invalid JSON: number 1e999 is out of range");
  EXPECT_EQ(errorOf(R"({"spheres": [{"center":[0,"1",0],"radius":1}]})"), "t.json:1:27: spheres[0].center[1]: expected a number, found a string");
  EXPECT_EQ(errorOf(R"({"spheres": [{"center":[0,1,0],"radius":1,"material":"gold"}]})"),
            "t.json:1:54: spheres[0].material: unknown material 'gold' (known: body, hair, shirt, shoe, shorts, skin, white)");
  EXPECT_EQ(errorOf(R"({"camera": {"projection": "perspective"}})"),
            "t.json:1:27: camera.projection: unsupported projection 'perspective' (supported: oblique_orthographic)");
  EXPECT_EQ(errorOf(R"({"camera": {"elevation_deg": 90}})"),
            "t.json:1:30: camera.elevation_deg: must be a finite number strictly between -90 and 90 (got 90)");
  EXPECT_EQ(errorOf(R"({"camera": {"azimuth_deg": -400}})"), "t.json:1:28: camera.azimuth_deg: must be a finite number in [-360, 360] (got -400)");
  EXPECT_EQ(errorOf(R"({"sun": {"direction": [0,0,0]}})"), "t.json:1:23: sun.direction: must not be the zero vector");
  EXPECT_EQ(errorOf(R"({"materials": {"x": {"albedo": [2,0,0]}}})"),
            "t.json:1:32: materials.x.albedo: each channel must be a finite number in [0, 1] (got [2, 0, 0])");
  // A key given twice would be kept last and silently; the path through arrays and objects names it.
  EXPECT_EQ(errorOf(R"({"spheres": [{"center":[0,1,0],"radius":1}, {"center":[0,1,0],"radius":1,"radius":2}]})"),
            "t.json:1:74: spheres[1].radius: appears twice in the same object (JSON would keep the last silently)");
  EXPECT_EQ(errorOf(R"({"materials": {"x": {"albedo": [1,0,0]}, "x": {"albedo": [0,1,0]}}})"),
            "t.json:1:42: materials.x: appears twice in the same object (JSON would keep the last silently)");
  EXPECT_EQ(
      errorOf(R"({"capsules": [{"name":"arm","a":[0,1,0],"b":[1,1,0],"radius":0.1}], "spheres": [{"name":"arm","center":[0,1,0],"radius":1}]})"),
      "t.json:1:89: spheres[0].name: 'arm' is already the name of capsules[0]");
  EXPECT_EQ(errorOf(R"({"units": "cm"})"), "t.json:1:11: units: only \"m\" (metres) is supported");
  EXPECT_EQ(errorOf(R"([1,2])"), "t.json:1:1: (top level): expected an object, found an array");
}

TEST(SceneJson, MissingFileIsAUserError) { EXPECT_THROW(loadScene("/nonexistent/scene.json"), UserError); }

}  // namespace
}  // namespace hashire
