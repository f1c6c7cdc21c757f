#pragma once
// The geometry a script's timeline gives at an instant: what `render` traces and `export --geometry`
// writes (so that render-geometry reproduces a rendered frame).

#include <span>
#include <string>
#include <vector>

#include "geometry/scene_description.h"
#include "motion/timeline/timeline.h"

namespace hashire::sequence {

// Motion blur samples the body at this many instants spread over the shutter (Embree's multi-segment
// motion blur): enough for a limb's arc to stay round at 24 fps.
constexpr int kShutterInstants = 3;

// The script's camera over its timeline (docs/commands.md, camera settings):
//  - tracking: looks at the waist's ground point (which has no stride bounce or foot-lock wobble) at
//    0.55 of the body's height; camera_follow = heading turns camera_azimuth with the runner;
//  - fixed: looks at camera_target, or by default at the middle of the whole path, and unless
//    camera_view_height is given, frames the path (the runner's full height at every point of it)
//    with a margin, for images of the given aspect (width / height).
// A race (several runners, docs/races.md): the tracking camera follows camera_runner, or frames all
// the runners at every instant (looking at the middle of their ground points, and widening from
// camera_view_height as far as they spread); a fixed one frames all their paths.
// Built once per film: a fixed camera measures the paths once. The runners must outlive it.
class FrameCamera {
 public:
  // `topInset`: the fraction of the image's height at its top that a burn-in covers, which a
  // camera framing a whole race keeps the runners out of.
  FrameCamera(std::span<const motion::Timeline> runners, double aspect, double topInset = 0.0);
  FrameCamera(const motion::Timeline& timeline, double aspect) : FrameCamera(std::span(&timeline, 1), aspect) {}
  ObliqueOrthographicCamera at(double t) const;

 private:
  std::span<const motion::Timeline> runners_;
  double aspect_, topInset_;
  const motion::Timeline* followed_ = nullptr;  // tracking one runner (the only one, or camera_runner)
  ObliqueOrthographicCamera fixed_;             // camera = fixed: the whole film's
};

// The aspect `export --geometry` frames for, having no image: the renderer's default 16:9.
constexpr double kDefaultAspect = 16.0 / 9.0;

// The bodies' capsules and the camera at time t. In a race each runner's objects are named
// `NAME/part` and grouped by the runner's name (one instance each in the renderer), and a runner's
// suit is the material `NAME/suit` when they wear a colour of their own (motion::raceColour).
SceneDescription frameScene(std::span<const motion::Timeline> runners, const FrameCamera& camera, double t);
inline SceneDescription frameScene(const motion::Timeline& timeline, const FrameCamera& camera, double t) {
  return frameScene(std::span(&timeline, 1), camera, t);
}

// The instants of a shutter centred on t (one when shutterSeconds is 0), all with t's camera.
std::vector<SceneDescription> shutterScenes(std::span<const motion::Timeline> runners, const FrameCamera& camera, double t, double shutterSeconds);

// Which runner an object of a frame's scene belongs to, as the EXR metadata names them
// ("taro:1-19,hanako:20-38": each runner's range of ids in the id channel); empty for one runner.
std::string runnerIdRanges(const SceneDescription& scene);

}  // namespace hashire::sequence
