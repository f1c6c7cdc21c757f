#include "renderer/open_ground.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "renderer/render_frame.h"

namespace hashire::render {

namespace {
// Film positions of samples reach kFilterRadius from the pixel centre; the margin covers the
// float rounding of ray generation and of the box's projection many times over.
constexpr float kFootprintReach = kFilterRadius + 1.0f;
}  // namespace

OpenGround::OpenGround(const SceneDescription& desc, const OrthographicCamera& camera, int width, int height, int bounces)
    : camera_(camera),
      albedo_(desc),
      sun_(desc.sun),
      sky_(desc.sky),
      width_(width),
      height_(height),
      bounces_(bounces),
      groundAlbedo_(desc.ground.albedo),
      checkerAlbedo_(desc.ground.checker_albedo),
      checkerSize_(desc.ground.checker_size_m),
      meanLight_(0.0) {}

std::optional<OpenGround> OpenGround::make(const SceneDescription& desc, const OrthographicCamera& camera, const Bounds& body, int width, int height,
                                           int bounces) {
  if (!desc.ground.enabled || !(camera.forward().y < 0.0f)) return std::nullopt;
  OpenGround model(desc, camera, width, height, bounces);
  if (model.sun_.enabled()) {
    // The sun's mean cosine on the ground: the disc's axis times the mean of cos θ, uniform in
    // [cos θmax, 1] as Sunlight samples it; valid only while no part of the disc is below the horizon
    // (Integrator::trace drops those samples).
    const glm::dvec3 axis = glm::normalize(desc.sun.direction);
    const double halfAngle = glm::radians(static_cast<float>(desc.sun.angular_diameter_deg)) * 0.5f;
    if (!(std::asin(axis.y) > halfAngle + 1e-3)) return std::nullopt;
    const double cosMax = std::cos(static_cast<float>(halfAngle));
    model.meanLight_ += glm::dvec3(model.sun_.irradiance()) * (axis.y * 0.5 * (1.0 + cosMax) / std::numbers::pi);
  }
  // The sky's radiance is linear in a direction's height h, and a cosine-weighted hemisphere about
  // the ground's normal has E[h] = 2/3.
  if (bounces >= 1) model.meanLight_ += glm::dvec3(desc.sky.horizon) + (glm::dvec3(desc.sky.zenith) - glm::dvec3(desc.sky.horizon)) * (2.0 / 3.0);

  if (!body.empty())
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1) ? body.hi.x : body.lo.x, (corner & 2) ? body.hi.y : body.lo.y, (corner & 4) ? body.hi.z : body.lo.z);
      const glm::vec3 rel = p - camera.planeOrigin();
      const float film[2] = {(glm::dot(rel, camera.right()) / camera.viewWidth() + 0.5f) * static_cast<float>(width),
                             (0.5f - glm::dot(rel, camera.up()) / camera.viewHeight()) * static_cast<float>(height)};
      for (int a = 0; a < 2; ++a) {
        model.bodyLo_[a] = std::min(model.bodyLo_[a], film[a]);
        model.bodyHi_[a] = std::max(model.bodyHi_[a], film[a]);
      }
    }
  return model;
}

bool OpenGround::covers(int px, int py) const {
  const glm::vec2 c = pixelCentre(px, py);
  return c.x + kFootprintReach < bodyLo_[0] || c.x - kFootprintReach > bodyHi_[0] || c.y + kFootprintReach < bodyLo_[1] ||
         c.y - kFootprintReach > bodyHi_[1];
}

FilmToGround OpenGround::footprint(int px, int py) const {
  // Film to ground, in double: a film step moves the ray's start along right (or −up), and the ground
  // point moves by that step less the part the ray's slant takes back.
  const glm::dvec3 forward(camera_.forward()), right(camera_.right()), up(camera_.up());
  const glm::dvec3 alongX = (right - forward * (right.y / forward.y)) * (static_cast<double>(camera_.viewWidth()) / width_);
  const glm::dvec3 alongY = (up - forward * (up.y / forward.y)) * (-static_cast<double>(camera_.viewHeight()) / height_);
  const glm::dvec2 c(pixelCentre(px, py));
  const glm::dvec3 origin =
      glm::dvec3(camera_.planeOrigin()) + right * ((c.x / width_ - 0.5) * camera_.viewWidth()) + up * ((0.5 - c.y / height_) * camera_.viewHeight());
  const glm::dvec3 centre = origin + forward * (-origin.y / forward.y);
  return {{centre.x, centre.z}, {alongX.x, alongX.z}, {alongY.x, alongY.z}};
}

std::optional<OpenGround::Value> OpenGround::expected(int px, int py) const {
  const double parity = filteredCheckerParity(footprint(px, py), checkerSize_);
  if (std::isnan(parity)) return std::nullopt;
  const glm::dvec3 albedo = (groundAlbedo_ + checkerAlbedo_) * 0.5 + (groundAlbedo_ - checkerAlbedo_) * (0.5 * parity);
  return Value{glm::vec3(albedo * meanLight_), glm::vec3(albedo)};
}

OpenGround::Value OpenGround::sample(const Ray& ray, const PixelSampler& sampler, std::uint32_t index) const {
  // As TraceableScene::intersectGround and Integrator::trace compute them, operation for operation.
  glm::vec3 p = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
  p.y = 0.0f;
  Value v;
  v.albedo = albedo_.at(kGroundId, p);
  if (sun_.enabled()) {
    const glm::vec3 wi = sun_.sampleDirection(sampler.get2D(index, dims::sun(0)));
    if (const float cosTheta = wi.y; cosTheta > 0.0f) v.radiance += v.albedo * (cosTheta / kPi) * sun_.irradiance();
  }
  if (bounces_ >= 1) {
    const glm::vec3 wi = sampleCosineHemisphere(Frame(glm::vec3(0.0f, 1.0f, 0.0f)), sampler.get2D(index, dims::bounce(0)));
    v.radiance += v.albedo * sky_.radiance(wi);
  }
  return v;
}

}  // namespace hashire::render
