#pragma once
// The oblique orthographic camera of the geometry schema: parallel rays looking down at the target
// from (azimuth, elevation). Image x grows to the right, y downwards; the image's up is world +Y
// projected onto the image plane.

#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/scene_description.h"

namespace hashire::render {

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit length
  float tnear = 0.0f;
  float tfar = 1e30f;
  float time = 0.0f;  // within the shutter, [0, 1]: for motion-blurred geometry
};

// The box test's reciprocal of a direction component (Bounds::mayHit): a zero becomes a tiny number
// of its sign, whose huge reciprocal puts that slab's interval at ±infinity exactly as the limit does.
inline float slabInverse(float d) { return 1.0f / (std::abs(d) < 1e-30f ? std::copysign(1e-30f, d) : d); }

class OrthographicCamera {
 public:
  // `planeDistance` is how far behind the target (towards the viewer) the rays start; it must clear
  // everything in the scene. Z in the output is measured from that plane.
  OrthographicCamera(const ObliqueOrthographicCamera& desc, int width, int height, float planeDistance);

  // A ray through the image position (x, y) in pixels (continuous: pixel i spans [i, i+1)).
  Ray generate(glm::vec2 film) const {
    const float sx = (film.x * invWidth_ - 0.5f) * viewWidth_;
    const float sy = (0.5f - film.y * invHeight_) * viewHeight_;
    return Ray{planeOrigin_ + right_ * sx + up_ * sy, forward_};
  }

  glm::vec3 forward() const { return forward_; }  // the direction every ray travels
  glm::vec3 right() const { return right_; }
  glm::vec3 up() const { return up_; }
  float viewWidth() const { return viewWidth_; }
  float viewHeight() const { return viewHeight_; }
  float invWidth() const { return invWidth_; }  // 1 / width in pixels
  float invHeight() const { return invHeight_; }
  glm::vec3 planeOrigin() const { return planeOrigin_; }                                 // world position of the image centre's ray start
  float pixelArea() const { return viewWidth_ * invWidth_ * viewHeight_ * invHeight_; }  // m² per pixel

  // The standard OpenEXR attribute: camera space is x right, y up, looking down −z, origin at the
  // image centre on the ray-start plane.
  glm::mat4 worldToCamera() const;

 private:
  glm::vec3 forward_, right_, up_, planeOrigin_;
  float viewWidth_, viewHeight_, invWidth_, invHeight_;
};

}  // namespace hashire::render
