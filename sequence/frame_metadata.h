#pragma once
// The metadata every written image carries: how it was rendered (samples, seed, frame, camera,
// filter, objects) and from what, so that a frame can be traced back to how it was made.

#include <string>

#include "geometry/scene_description.h"
#include "renderer/camera.h"
#include "renderer/image_output.h"
#include "renderer/render_settings.h"

namespace hashire::sequence {

// The seed is written in full as decimal text (`hashire:seed`): an EXR int attribute has 32 bits.
render::ImageMetadata describeRender(const render::RenderSettings& settings, const SceneDescription& scene, const render::OrthographicCamera& camera,
                                     const std::string& source);

}  // namespace hashire::sequence
