#pragma once
// The running sums of one pixel's camera samples and how they become its film record: shared by the
// fixed-count and the adaptive loops, so that both write every channel the same way.

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/film.h"
#include "renderer/integrator.h"

namespace hashire::render {

struct PixelAccumulator {
  glm::vec3 radiance{0.0f}, normal{0.0f}, albedo{0.0f};
  float coverage = 0.0f;
  // Z and id are not averaged (a mean depth or id across an edge is meaningless): they come from the
  // sample nearest the pixel centre.
  float nearest = 1e30f, depth = Film::kBackgroundDepth;
  int object = kNoObject;

  // `offset`: the sample's position relative to the pixel centre, in pixels.
  void add(const PathSample& sample, glm::vec2 offset) {
    radiance += sample.radiance;
    if (sample.object != kNoObject) {
      coverage += 1.0f;
      normal += sample.normal;
      albedo += sample.albedo;
    }
    if (const float d2 = glm::dot(offset, offset); d2 < nearest) {
      nearest = d2;
      object = sample.object;
      depth = sample.object == kNoObject ? Film::kBackgroundDepth : sample.depth;
    }
  }

  // Every channel is written here, once: a recycled film (renderFrame) is not cleared first.
  void write(float* out, int samples) const {
    static_assert(Film::kChannels == 12, "a new channel must be written below too");
    const float inv = 1.0f / static_cast<float>(samples);
    for (int c = 0; c < 3; ++c) {
      out[Film::kR + c] = radiance[c] * inv;
      out[Film::kNormal + c] = normal[c] * inv;
      out[Film::kAlbedo + c] = albedo[c] * inv;
    }
    out[Film::kA] = coverage * inv;
    out[Film::kZ] = depth;
    out[Film::kId] = static_cast<float>(object);
  }
};

}  // namespace hashire::render
