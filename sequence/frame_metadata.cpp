#include "sequence/frame_metadata.h"

#include <fmt/format.h>

#include "renderer/render_frame.h"
#include "sequence/frame_scene.h"

namespace hashire::sequence {

render::ImageMetadata describeRender(const render::RenderSettings& settings, const SceneDescription& scene, const render::OrthographicCamera& camera,
                                     const std::string& source) {
  render::ImageMetadata m;
  const auto& c = scene.camera;
  std::string objects = "ground";
  for (const auto& name : scene.objectNames()) objects += "," + name;
  m.strings = {
      {"Software", "hashire " HASHIRE_VERSION},
      {"hashire:source", source},
      {"hashire:seed", fmt::format("{}", settings.seed)},
      {"hashire:camera", fmt::format("oblique_orthographic target=({},{},{}) azimuth_deg={} elevation_deg={} view_height={}", c.target.x, c.target.y,
                                     c.target.z, c.azimuth_deg, c.elevation_deg, c.view_height)},
      {"hashire:filter", fmt::format("gaussian sigma={}px radius={}px", render::kFilterSigma, render::kFilterRadius)},
      {"hashire:objects", objects},  // the id channel indexes this list: 0 = ground, -1 = sky
  };
  // A race's (or any scene's of several bodies): who is who in the id channel.
  if (const std::vector<std::string> groups = scene.groups(); !groups.empty() && !(groups.size() == 1 && groups.front().empty())) {
    std::string names;
    for (const auto& g : groups) names += (names.empty() ? "" : ",") + g;
    m.strings.push_back({"hashire:runners", names});
    m.strings.push_back({"hashire:runner_ids", runnerIdRanges(scene)});  // each runner's ids in the id channel
  }
  m.ints = {{"hashire:spp", settings.spp}, {"hashire:bounces", settings.bounces}, {"hashire:frame", static_cast<int>(settings.frame)}};
  m.floats = {{"hashire:view_width_m", camera.viewWidth()}, {"hashire:view_height_m", camera.viewHeight()}};
  if (settings.adaptive()) m.floats.push_back({"hashire:noise_threshold", static_cast<float>(settings.noiseThreshold)});
  m.worldToCamera = camera.worldToCamera();
  return m;
}

}  // namespace hashire::sequence
