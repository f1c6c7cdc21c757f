#include "renderer/camera.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace hashire::render {

OrthographicCamera::OrthographicCamera(const ObliqueOrthographicCamera& desc, int width, int height, float planeDistance) {
  const auto [right, up, w] = cameraAxes(desc);
  forward_ = glm::vec3(-w);
  up_ = glm::vec3(up);
  right_ = glm::vec3(right);
  planeOrigin_ = glm::vec3(desc.target + w * static_cast<double>(planeDistance));
  viewHeight_ = static_cast<float>(desc.view_height);
  viewWidth_ = static_cast<float>(desc.view_height * width / height);
  invWidth_ = 1.0f / static_cast<float>(width);
  invHeight_ = 1.0f / static_cast<float>(height);
}

glm::mat4 OrthographicCamera::worldToCamera() const {
  // Rows are the camera axes in world space; translation moves the plane origin to 0.
  const glm::vec3 back = -forward_;
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c) {
    m[c][0] = right_[c];
    m[c][1] = up_[c];
    m[c][2] = back[c];
  }
  m[3][0] = -glm::dot(right_, planeOrigin_);
  m[3][1] = -glm::dot(up_, planeOrigin_);
  m[3][2] = -glm::dot(back, planeOrigin_);
  return m;
}

}  // namespace hashire::render
