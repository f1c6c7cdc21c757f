#pragma once
// The Embree floor for `hashire bench`: the rays a frame casts (camera, a shadow ray towards the sun at
// every vertex that faces it, cosine bounces), generated the same way, but traced one at a time with
// rtcIntersect1 / rtcOccluded1 into a plain Embree scene (body plus the ground as an Embree quad), with
// no shading, no film and none of the renderer's shortcuts. A frame that is faster than this has
// gained more from what it knows than shading costs it.
//
// The bare floor draws its random numbers from a per-sample hash, the cheapest that are still
// independent; with FloorRandom::kRendererSampler it uses the renderer's Owen-scrambled Sobol'
// sampler instead, and the difference between the two is the sampler's share of a frame.

#include "geometry/scene_description.h"
#include "renderer/embree_device.h"
#include "renderer/integrator.h"
#include "renderer/render_settings.h"

namespace hashire::render {

struct FloorResult {
  RayCounts rays;
  double seconds = 0.0;
};

enum class FloorRandom { kHash, kRendererSampler };

FloorResult traceFloor(const EmbreeDevice& device, const SceneDescription& desc, const RenderSettings& settings,
                       FloorRandom random = FloorRandom::kHash);

}  // namespace hashire::render
