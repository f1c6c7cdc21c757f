#include "geometry/scene_json.h"

#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "base/user_error.h"

namespace hashire {

namespace {

using nlohmann::json;

// Walks the parsed document with a field path for error messages ("capsules[3].radius").
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const { throw UserError(SourceLocation{file_, 0, 0, field}, message); }

  void expectObject(const json& j, const std::string& field, std::initializer_list<const char*> allowed) const {
    if (!j.is_object()) fail(field.empty() ? "(top level)" : field, "expected an object");
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (known) continue;
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(join(field, key), fmt::format("unknown field (expected one of: {})", list));
    }
  }

  static std::string join(const std::string& field, const std::string& key) { return field.empty() ? key : field + "." + key; }

  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    return j.get<double>();
  }
  std::string string(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.get<std::string>();
  }
  bool boolean(const json& j, const std::string& field) const {
    if (!j.is_boolean()) fail(field, "expected true or false");
    return j.get<bool>();
  }
  glm::dvec3 vec3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected an array of 3 numbers");
    return {number(j[0], field + "[0]"), number(j[1], field + "[1]"), number(j[2], field + "[2]")};
  }

  // Reads obj[key] into out with `read` when the key is present; leaves the default otherwise.
  template <typename T, typename F>
  void optional(const json& obj, const std::string& field, const char* key, T& out, F read) const {
    if (auto it = obj.find(key); it != obj.end()) out = (this->*read)(*it, join(field, key));
  }
  template <typename T, typename F>
  void required(const json& obj, const std::string& field, const char* key, T& out, F read) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(field, key), "missing required field");
    out = (this->*read)(*it, join(field, key));
  }

 private:
  std::string file_;
};

Capsule readCapsule(const Reader& r, const json& j, const std::string& at) {
  r.expectObject(j, at, {"name", "a", "b", "radius", "material"});
  Capsule c;
  r.optional(j, at, "name", c.name, &Reader::string);
  r.required(j, at, "a", c.a, &Reader::vec3);
  r.required(j, at, "b", c.b, &Reader::vec3);
  r.required(j, at, "radius", c.radius, &Reader::number);
  r.optional(j, at, "material", c.material, &Reader::string);
  return c;
}

Sphere readSphere(const Reader& r, const json& j, const std::string& at) {
  r.expectObject(j, at, {"name", "center", "radius", "material"});
  Sphere s;
  r.optional(j, at, "name", s.name, &Reader::string);
  r.required(j, at, "center", s.center, &Reader::vec3);
  r.required(j, at, "radius", s.radius, &Reader::number);
  r.optional(j, at, "material", s.material, &Reader::string);
  return s;
}

ObliqueOrthographicCamera readCamera(const Reader& r, const json& j) {
  r.expectObject(j, "camera", {"projection", "target", "azimuth_deg", "elevation_deg", "view_height"});
  ObliqueOrthographicCamera cam;
  std::string projection = "oblique_orthographic";
  r.optional(j, "camera", "projection", projection, &Reader::string);
  if (projection != "oblique_orthographic")
    r.fail("camera.projection", fmt::format("unsupported projection '{}' (supported: oblique_orthographic)", projection));
  r.optional(j, "camera", "target", cam.target, &Reader::vec3);
  r.optional(j, "camera", "azimuth_deg", cam.azimuth_deg, &Reader::number);
  r.optional(j, "camera", "elevation_deg", cam.elevation_deg, &Reader::number);
  r.optional(j, "camera", "view_height", cam.view_height, &Reader::number);
  return cam;
}

void readLights(const Reader& r, const json& doc, SceneDescription& scene) {
  if (auto it = doc.find("sun"); it != doc.end()) {
    r.expectObject(*it, "sun", {"direction", "angular_diameter_deg", "irradiance"});
    r.optional(*it, "sun", "direction", scene.sun.direction, &Reader::vec3);
    r.optional(*it, "sun", "angular_diameter_deg", scene.sun.angular_diameter_deg, &Reader::number);
    r.optional(*it, "sun", "irradiance", scene.sun.irradiance, &Reader::vec3);
  }
  if (auto it = doc.find("sky"); it != doc.end()) {
    r.expectObject(*it, "sky", {"radiance", "zenith", "horizon"});
    if (it->contains("radiance") && (it->contains("zenith") || it->contains("horizon")))
      r.fail("sky", "give either radiance (constant sky) or zenith and horizon (gradient), not both");
    if (auto c = it->find("radiance"); c != it->end()) scene.sky.zenith = scene.sky.horizon = r.vec3(*c, "sky.radiance");
    r.optional(*it, "sky", "zenith", scene.sky.zenith, &Reader::vec3);
    r.optional(*it, "sky", "horizon", scene.sky.horizon, &Reader::vec3);
  }
}

void readSurfaces(const Reader& r, const json& doc, SceneDescription& scene) {
  if (auto it = doc.find("ground"); it != doc.end()) {
    r.expectObject(*it, "ground", {"enabled", "albedo", "checker_albedo", "checker_size_m"});
    r.optional(*it, "ground", "enabled", scene.ground.enabled, &Reader::boolean);
    r.optional(*it, "ground", "albedo", scene.ground.albedo, &Reader::vec3);
    r.optional(*it, "ground", "checker_albedo", scene.ground.checker_albedo, &Reader::vec3);
    r.optional(*it, "ground", "checker_size_m", scene.ground.checker_size_m, &Reader::number);
  }
  if (auto it = doc.find("materials"); it != doc.end()) {
    if (!it->is_object()) r.fail("materials", "expected an object of name: {albedo: [r, g, b]}");
    for (const auto& [name, m] : it->items()) {
      const std::string at = "materials." + name;
      r.expectObject(m, at, {"albedo"});
      r.required(m, at, "albedo", scene.materials[name].albedo, &Reader::vec3);
    }
  }
}

// nlohmann reports the byte offset of the last character it read (the end of the offending token);
// editors want line:column.
SourceLocation locate(const std::string& text, std::size_t byte, const std::string& file) {
  SourceLocation where{file, 1, 1, {}};
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {  // count code points, not bytes
      ++where.column;
    }
  }
  return where;
}

// "[json.exception.parse_error.101] parse error at line 2, column 3: syntax error while parsing value -
// invalid literal; last read: '...'" → "syntax error while parsing value - invalid literal".
std::string parseMessage(const std::string& what) {
  std::string msg = what;
  if (auto p = msg.find("syntax error"); p != std::string::npos) msg = msg.substr(p);
  if (auto p = msg.find("; last read"); p != std::string::npos) {
    auto expected = msg.find("; expected", p);
    msg = msg.substr(0, p) + (expected != std::string::npos ? msg.substr(expected) : "");
  }
  for (char& c : msg)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return "invalid JSON: " + msg;
}

// JSON allows a key twice in one object and nlohmann keeps the last silently, which hides a value
// ({"radius": -1, "radius": 0.1}). This parser callback refuses it, naming the field; it follows the
// path ("spheres[0].radius") through the parse events, as the callback gets no position.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string file) : file_(std::move(file)) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: stack_.push_back({true, {}, 0, {}}); break;
      case json::parse_event_t::array_start: stack_.push_back({false, {}, 0, {}}); break;
      case json::parse_event_t::key: {
        Level& top = stack_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw UserError(SourceLocation{file_, 0, 0, path()}, "appears twice in the same object (JSON would keep the last silently)");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack_.pop_back();
        elementDone();
        break;
      case json::parse_event_t::value: elementDone(); break;
    }
    return true;
  }

 private:
  struct Level {
    bool object;
    std::string key;    // the current key, in an object
    std::size_t index;  // the current element, in an array
    std::set<std::string> keys;
  };
  void elementDone() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
  }
  std::string path() const {
    std::string out;
    for (const Level& level : stack_) out += level.object ? (out.empty() ? "" : ".") + level.key : fmt::format("[{}]", level.index);
    return out;
  }
  std::string file_;
  std::vector<Level> stack_;
};

json write(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

SceneDescription sceneFromJson(const std::string& text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text, DuplicateKeyCheck(file));
  } catch (const json::parse_error& e) {
    throw UserError(locate(text, e.byte, file), parseMessage(e.what()));
  } catch (const json::out_of_range& e) {
    // A number too large for a double ("1e999"): nlohmann names the literal but not its position.
    std::string literal = e.what();
    const auto q = literal.find('\'');
    literal = q == std::string::npos ? "" : literal.substr(q + 1, literal.rfind('\'') - q - 1);
    const auto at = literal.empty() ? std::string::npos : text.find(literal);
    SourceLocation where = at == std::string::npos ? SourceLocation{file, 0, 0, {}} : locate(text, at + 1, file);
    throw UserError(where, fmt::format("invalid JSON: number {} is out of range", literal));
  }
  const Reader r(file);
  r.expectObject(doc, "", {"units", "up", "capsules", "spheres", "camera", "sun", "sky", "ground", "materials"});
  if (auto it = doc.find("units"); it != doc.end() && r.string(*it, "units") != "m") r.fail("units", "only \"m\" (metres) is supported");
  if (auto it = doc.find("up"); it != doc.end() && r.string(*it, "up") != "+Y") r.fail("up", "only \"+Y\" is supported");

  SceneDescription scene;
  readLights(r, doc, scene);
  readSurfaces(r, doc, scene);  // materials first: capsules are validated against them
  if (auto it = doc.find("capsules"); it != doc.end()) {
    if (!it->is_array()) r.fail("capsules", "expected an array");
    for (std::size_t i = 0; i < it->size(); ++i) scene.capsules.push_back(readCapsule(r, (*it)[i], fmt::format("capsules[{}]", i)));
  }
  if (auto it = doc.find("spheres"); it != doc.end()) {
    if (!it->is_array()) r.fail("spheres", "expected an array");
    for (std::size_t i = 0; i < it->size(); ++i) scene.spheres.push_back(readSphere(r, (*it)[i], fmt::format("spheres[{}]", i)));
  }
  if (auto it = doc.find("camera"); it != doc.end()) scene.camera = readCamera(r, *it);
  validate(scene, file);
  return scene;
}

SceneDescription loadScene(const std::string& path) { return sceneFromJson(readTextFile(path), path); }

std::string sceneToJson(const SceneDescription& scene) {
  json doc;
  doc["units"] = "m";
  doc["up"] = "+Y";
  doc["capsules"] = json::array();
  for (const auto& c : scene.capsules)
    doc["capsules"].push_back({{"name", c.name}, {"a", write(c.a)}, {"b", write(c.b)}, {"radius", c.radius}, {"material", c.material}});
  doc["spheres"] = json::array();
  for (const auto& s : scene.spheres)
    doc["spheres"].push_back({{"name", s.name}, {"center", write(s.center)}, {"radius", s.radius}, {"material", s.material}});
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
  doc["materials"] = json::object();
  for (const auto& [name, m] : scene.materials) doc["materials"][name] = {{"albedo", write(m.albedo)}};
  return doc.dump(1) + "\n";
}

}  // namespace hashire
