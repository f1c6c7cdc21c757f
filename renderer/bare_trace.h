#pragma once
// The Embree floor for `hashire bench`: the rays a frame casts (camera, a shadow ray towards the sun at
// every vertex that faces it, cosine bounces), generated the same way, but traced one at a time with
// rtcIntersect1 / rtcOccluded1 into a plain Embree scene (body plus the ground as an Embree quad), with
// no shading, no film and none of the renderer's shortcuts. A frame that is faster than this has
// gained more from what it knows than shading costs it.

#include "geometry/scene_description.h"
#include "renderer/embree_device.h"
#include "renderer/integrator.h"
#include "renderer/render_settings.h"

namespace hashire::render {

struct FloorResult {
  RayCounts rays;
  double seconds = 0.0;
};

FloorResult traceFloor(const EmbreeDevice& device, const SceneDescription& desc, const RenderSettings& settings);

}  // namespace hashire::render
