#include "geometry/scene_description.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "base/user_error.h"

namespace hashire {

std::map<std::string, Material> defaultMaterials() {
  return {
      {"body", {{0.62, 0.34, 0.22}}},  // a warm running suit that reads against grey ground and blue sky
      {"skin", {{0.61, 0.45, 0.36}}}, {"shirt", {{0.20, 0.33, 0.60}}}, {"shorts", {{0.10, 0.10, 0.12}}},
      {"shoe", {{0.75, 0.75, 0.75}}}, {"hair", {{0.05, 0.04, 0.03}}},  {"white", {{1.0, 1.0, 1.0}}},  // for furnace-style checks
  };
}

std::vector<std::string> SceneDescription::groups() const {
  std::vector<std::string> names;
  const auto add = [&](const std::string& g) {
    if (std::find(names.begin(), names.end(), g) == names.end()) names.push_back(g);
  };
  for (const auto& c : capsules) add(c.group);
  for (const auto& s : spheres) add(s.group);
  return names;
}

std::vector<std::string> SceneDescription::objectNames() const {
  std::vector<std::string> names;
  names.reserve(capsules.size() + spheres.size());
  for (const auto& c : capsules) names.push_back(c.name);
  for (const auto& s : spheres) names.push_back(s.name);
  return names;
}

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct Checker {
  const std::string& file;
  void fail(const std::string& field, const std::string& message) const { throw UserError(SourceLocation{file, 0, 0, field}, message); }
  void point(const glm::dvec3& v, const std::string& field) const {
    if (!finite(v)) fail(field, "coordinates must be finite numbers");
  }
  void positive(double x, const std::string& field) const {
    if (!std::isfinite(x) || x <= 0.0) fail(field, fmt::format("must be a finite number > 0 (got {})", x));
  }
  void colour(const glm::dvec3& c, double max, const std::string& field) const {
    if (!finite(c) || c.x < 0 || c.y < 0 || c.z < 0 || c.x > max || c.y > max || c.z > max)
      fail(field, fmt::format("each channel must be a finite number in [0, {}] (got [{}, {}, {}])", max, c.x, c.y, c.z));
  }
  // The id AOV indexes the comma-separated `hashire:objects` list: a repeated name, or a comma in
  // one, would make it ambiguous. Unnamed objects are allowed (they stay anonymous in the list).
  void uniqueNames(const SceneDescription& scene) const {
    std::map<std::string, std::string> seen;  // name -> where it first appeared
    auto check = [&](const std::string& name, const std::string& at) {
      if (name.empty()) return;
      if (name.find(',') != std::string::npos) fail(at + ".name", fmt::format("'{}': a name cannot contain a comma", name));
      const auto [it, inserted] = seen.emplace(name, at);
      if (!inserted) fail(at + ".name", fmt::format("'{}' is already the name of {}", name, it->second));
    };
    for (std::size_t i = 0; i < scene.capsules.size(); ++i) check(scene.capsules[i].name, fmt::format("capsules[{}]", i));
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) check(scene.spheres[i].name, fmt::format("spheres[{}]", i));
  }
  void material(const SceneDescription& scene, const std::string& name, const std::string& field) const {
    if (scene.materials.count(name)) return;
    std::string known;
    for (const auto& [k, v] : scene.materials) known += (known.empty() ? "" : ", ") + k;
    fail(field, fmt::format("unknown material '{}' (known: {})", name, known));
  }
};

}  // namespace

CameraAxes cameraAxes(const ObliqueOrthographicCamera& camera) {
  const double az = glm::radians(camera.azimuth_deg);
  const double el = glm::radians(camera.elevation_deg);
  const glm::dvec3 back = glm::normalize(glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az)));
  const glm::dvec3 up = glm::normalize(glm::dvec3(0, 1, 0) - back.y * back);  // elevation < 90° keeps this defined
  return {glm::cross(up, back), up, back};
}

void validate(const SceneDescription& scene, const std::string& file) {
  const Checker check{file};
  for (std::size_t i = 0; i < scene.capsules.size(); ++i) {
    const auto& c = scene.capsules[i];
    const std::string at = fmt::format("capsules[{}]", i);
    check.point(c.a, at + ".a");
    check.point(c.b, at + ".b");
    check.positive(c.radius, at + ".radius");
    check.material(scene, c.material, at + ".material");
  }
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const auto& s = scene.spheres[i];
    const std::string at = fmt::format("spheres[{}]", i);
    check.point(s.center, at + ".center");
    check.positive(s.radius, at + ".radius");
    check.material(scene, s.material, at + ".material");
  }
  check.uniqueNames(scene);
  const auto& cam = scene.camera;
  check.point(cam.target, "camera.target");
  // As a script's camera_azimuth: a whole turn either way is plenty, and 1e300 is a typo.
  if (!(std::abs(cam.azimuth_deg) <= 360.0))
    check.fail("camera.azimuth_deg", fmt::format("must be a finite number in [-360, 360] (got {})", cam.azimuth_deg));
  if (!std::isfinite(cam.elevation_deg) || cam.elevation_deg <= -90.0 || cam.elevation_deg >= 90.0)
    check.fail("camera.elevation_deg", fmt::format("must be a finite number strictly between -90 and 90 (got {})", cam.elevation_deg));
  check.positive(cam.view_height, "camera.view_height");

  check.point(scene.sun.direction, "sun.direction");
  if (glm::dvec3 d = scene.sun.direction; d.x * d.x + d.y * d.y + d.z * d.z < 1e-12) check.fail("sun.direction", "must not be the zero vector");
  if (!std::isfinite(scene.sun.angular_diameter_deg) || scene.sun.angular_diameter_deg < 0.0 || scene.sun.angular_diameter_deg > 90.0)
    check.fail("sun.angular_diameter_deg", fmt::format("must be a finite number in [0, 90] (got {})", scene.sun.angular_diameter_deg));
  constexpr double kMaxLight = 1e6;  // far above any sane exposure; catches typos and overflow
  check.colour(scene.sun.irradiance, kMaxLight, "sun.irradiance");
  check.colour(scene.sky.zenith, kMaxLight, "sky.zenith");
  check.colour(scene.sky.horizon, kMaxLight, "sky.horizon");
  check.colour(scene.ground.albedo, 1.0, "ground.albedo");
  check.colour(scene.ground.checker_albedo, 1.0, "ground.checker_albedo");
  check.positive(scene.ground.checker_size_m, "ground.checker_size_m");
  for (const auto& [name, m] : scene.materials) check.colour(m.albedo, 1.0, "materials." + name + ".albedo");
}

}  // namespace hashire
