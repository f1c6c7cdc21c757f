#include "geometry/scene_json.h"

#include <fmt/format.h>

#include "base/json_document.h"
#include "base/text_file.h"
#include "base/user_error.h"

namespace hashire {

namespace {

glm::dvec3 vec3(const JsonDocument& doc, const Json& v, const std::string& field) {
  const Json& a = doc.array(v, field, 3);
  return {doc.number(a[0], JsonDocument::index(field, 0)), doc.number(a[1], JsonDocument::index(field, 1)),
          doc.number(a[2], JsonDocument::index(field, 2))};
}

void readVec3(JsonObject& o, std::string_view key, glm::dvec3& out) {
  if (const Json* v = o.optional(key)) out = vec3(o.document(), *v, o.field(key));
}

Capsule readCapsule(const JsonDocument& doc, const Json& j, const std::string& at) {
  JsonObject o(doc, j, at);
  Capsule c;
  o.read("name", c.name);
  c.a = vec3(doc, o.required("a"), o.field("a"));
  c.b = vec3(doc, o.required("b"), o.field("b"));
  c.radius = o.number("radius");
  o.read("material", c.material);
  o.read("group", c.group);
  o.finish();
  return c;
}

Sphere readSphere(const JsonDocument& doc, const Json& j, const std::string& at) {
  JsonObject o(doc, j, at);
  Sphere s;
  o.read("name", s.name);
  s.center = vec3(doc, o.required("center"), o.field("center"));
  s.radius = o.number("radius");
  o.read("material", s.material);
  o.read("group", s.group);
  o.finish();
  return s;
}

ObliqueOrthographicCamera readCamera(const JsonDocument& doc, const Json& j) {
  JsonObject o(doc, j, "camera");
  ObliqueOrthographicCamera cam;
  std::string projection = "oblique_orthographic";
  o.read("projection", projection);
  if (projection != "oblique_orthographic")
    o.fail("projection", fmt::format("unsupported projection '{}' (supported: oblique_orthographic)", projection));
  readVec3(o, "target", cam.target);
  o.read("azimuth_deg", cam.azimuth_deg);
  o.read("elevation_deg", cam.elevation_deg);
  o.read("view_height", cam.view_height);
  o.finish();
  return cam;
}

void readLights(const JsonDocument& doc, JsonObject& top, SceneDescription& scene) {
  if (const Json* sun = top.optional("sun")) {
    JsonObject o(doc, *sun, "sun");
    readVec3(o, "direction", scene.sun.direction);
    o.read("angular_diameter_deg", scene.sun.angular_diameter_deg);
    readVec3(o, "irradiance", scene.sun.irradiance);
    o.finish();
  }
  if (const Json* sky = top.optional("sky")) {
    JsonObject o(doc, *sky, "sky");
    if (sky->contains("radiance") && (sky->contains("zenith") || sky->contains("horizon")))
      doc.fail("sky", "give either radiance (constant sky) or zenith and horizon (gradient), not both");
    if (const Json* c = o.optional("radiance")) scene.sky.zenith = scene.sky.horizon = vec3(doc, *c, "sky.radiance");
    readVec3(o, "zenith", scene.sky.zenith);
    readVec3(o, "horizon", scene.sky.horizon);
    o.finish();
  }
}

void readSurfaces(const JsonDocument& doc, JsonObject& top, SceneDescription& scene) {
  if (const Json* ground = top.optional("ground")) {
    JsonObject o(doc, *ground, "ground");
    o.read("enabled", scene.ground.enabled);
    readVec3(o, "albedo", scene.ground.albedo);
    readVec3(o, "checker_albedo", scene.ground.checker_albedo);
    o.read("checker_size_m", scene.ground.checker_size_m);
    o.finish();
  }
  if (const Json* materials = top.optional("materials")) {
    if (!materials->is_object()) doc.fail("materials", "expected an object of name: {albedo: [r, g, b]}");
    for (const auto& [name, m] : materials->items()) {
      JsonObject o(doc, m, "materials." + name);
      scene.materials[name].albedo = vec3(doc, o.required("albedo"), o.field("albedo"));
      o.finish();
    }
  }
}

Json write(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

}  // namespace

SceneDescription sceneFromJson(const std::string& text, const std::string& file) {
  const JsonDocument doc(text, file);
  JsonObject top(doc, doc.root(), "");
  if (const Json* units = top.optional("units"); units && doc.string(*units, "units") != "m") doc.fail("units", "only \"m\" (metres) is supported");
  if (const Json* up = top.optional("up"); up && doc.string(*up, "up") != "+Y") doc.fail("up", "only \"+Y\" is supported");

  SceneDescription scene;
  readLights(doc, top, scene);
  readSurfaces(doc, top, scene);  // materials first: capsules are validated against them
  if (const Json* capsules = top.optional("capsules")) {
    doc.array(*capsules, "capsules");
    for (std::size_t i = 0; i < capsules->size(); ++i) scene.capsules.push_back(readCapsule(doc, (*capsules)[i], JsonDocument::index("capsules", i)));
  }
  if (const Json* spheres = top.optional("spheres")) {
    doc.array(*spheres, "spheres");
    for (std::size_t i = 0; i < spheres->size(); ++i) scene.spheres.push_back(readSphere(doc, (*spheres)[i], JsonDocument::index("spheres", i)));
  }
  if (const Json* camera = top.optional("camera")) scene.camera = readCamera(doc, *camera);
  top.finish();
  try {
    validate(scene, file);
  } catch (const UserError& e) {
    // validate() names the field; the document knows where it is.
    if (e.where().field.empty()) throw;
    throw UserError(doc.locate(e.where().field), e.message());
  }
  return scene;
}

SceneDescription loadScene(const std::string& path) { return sceneFromJson(readTextFile(path), path); }

std::string sceneToJson(const SceneDescription& scene) {
  Json doc;
  doc["units"] = "m";
  doc["up"] = "+Y";
  doc["capsules"] = Json::array();
  // A group is written only when there is one, so that a one-body scene reads as it always did.
  for (const auto& c : scene.capsules) {
    doc["capsules"].push_back({{"name", c.name}, {"a", write(c.a)}, {"b", write(c.b)}, {"radius", c.radius}, {"material", c.material}});
    if (!c.group.empty()) doc["capsules"].back()["group"] = c.group;
  }
  doc["spheres"] = Json::array();
  for (const auto& s : scene.spheres) {
    doc["spheres"].push_back({{"name", s.name}, {"center", write(s.center)}, {"radius", s.radius}, {"material", s.material}});
    if (!s.group.empty()) doc["spheres"].back()["group"] = s.group;
  }
  const auto& cam = scene.camera;
  doc["camera"] = {{"projection", "oblique_orthographic"},
                   {"target", write(cam.target)},
                   {"azimuth_deg", cam.azimuth_deg},
                   {"elevation_deg", cam.elevation_deg},
                   {"view_height", cam.view_height}};
  doc["sun"] = {{"direction", write(scene.sun.direction)},
                {"angular_diameter_deg", scene.sun.angular_diameter_deg},
                {"irradiance", write(scene.sun.irradiance)}};
  doc["sky"] = {{"zenith", write(scene.sky.zenith)}, {"horizon", write(scene.sky.horizon)}};
  doc["ground"] = {{"enabled", scene.ground.enabled},
                   {"albedo", write(scene.ground.albedo)},
                   {"checker_albedo", write(scene.ground.checker_albedo)},
                   {"checker_size_m", scene.ground.checker_size_m}};
  doc["materials"] = Json::object();
  for (const auto& [name, m] : scene.materials) doc["materials"][name] = {{"albedo", write(m.albedo)}};
  return doc.dump(1) + "\n";
}

}  // namespace hashire
