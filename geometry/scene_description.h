#pragma once
// The plain description of one instant: capsules, spheres, camera, lights and materials.
// It is the contract between motion/ (which produces it) and renderer/ (which traces it), and the
// in-memory form of the JSON schema in docs/geometry.md. Values here are the defaults a file may omit.

#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace hashire {

// A cylinder of `radius` from a to b with a hemisphere at each end (both ends always closed).
struct Capsule {
  std::string name;
  glm::dvec3 a{0.0};
  glm::dvec3 b{0.0};
  double radius = 0.05;
  std::string material = "body";
  std::string group;  // see SceneDescription::groups()
};

struct Sphere {
  std::string name;
  glm::dvec3 center{0.0};
  double radius = 0.1;
  std::string material = "body";
  std::string group;
};

// The paper's view: orthographic, from obliquely above. The direction from the target towards the camera
// is (cos(el)·sin(az), sin(el), −cos(el)·cos(az)); view_height is the height of the view in metres.
struct ObliqueOrthographicCamera {
  glm::dvec3 target{0.2, 0.9, 0.0};
  double azimuth_deg = -45.0;
  double elevation_deg = 30.0;
  double view_height = 2.6;
};

// The camera's axes in the world: `back` points from the target towards the camera, `up` is world +Y
// with its `back` component removed, `right` completes them. The renderer's rays and anything that
// frames a view (a fixed camera fitting a runner's path) use the same ones.
struct CameraAxes {
  glm::dvec3 right, up, back;
};
CameraAxes cameraAxes(const ObliqueOrthographicCamera& camera);

// A disc light at infinity. `irradiance` is what a surface facing the sun receives (W/m² per channel in
// relative units); the radiance follows from it and the solid angle, so the angular size softens
// shadows without changing the exposure.
struct Sun {
  glm::dvec3 direction{0.45, 1.0, 0.35};  // towards the sun; normalised on load
  double angular_diameter_deg = 3.0;      // 0 = hard shadows
  glm::dvec3 irradiance{3.0, 2.85, 2.6};
};

// Environment radiance, a vertical gradient from the horizon to the zenith (equal = constant sky).
struct Sky {
  glm::dvec3 zenith{0.32, 0.40, 0.52};
  glm::dvec3 horizon{0.32, 0.40, 0.52};
};

struct Material {
  glm::dvec3 albedo{0.5};  // diffuse reflectance, linear, each channel in [0, 1]
};

// The ground is the plane y = 0: a checker of two albedos so that motion and direction read.
struct Ground {
  bool enabled = true;
  glm::dvec3 albedo{0.42, 0.42, 0.40};
  glm::dvec3 checker_albedo{0.33, 0.33, 0.32};
  double checker_size_m = 1.0;
};

// Materials every scene knows; a file may override them or add its own.
std::map<std::string, Material> defaultMaterials();

struct SceneDescription {
  std::vector<Capsule> capsules;
  std::vector<Sphere> spheres;
  ObliqueOrthographicCamera camera;
  Sun sun;
  Sky sky;
  Ground ground;
  std::map<std::string, Material> materials = defaultMaterials();

  // Names of all objects in id order (capsules first, then spheres); id 0 is the ground.
  std::vector<std::string> objectNames() const;
  // The distinct groups of the capsules and spheres, in order of first appearance (capsules first).
  // A group is one body among several (a race's runner): the renderer traces each as an instance of
  // its own. Objects without a group are one group, "".
  std::vector<std::string> groups() const;
};

// Checks the values that no JSON parser can (finite, positive radii, known materials, ...).
// Throws UserError naming the offending field, with `file` as the location's file.
void validate(const SceneDescription& scene, const std::string& file);

}  // namespace hashire
