#pragma once
// The geometry a script's timeline gives at an instant: what `render` traces and `export --geometry`
// writes (so that render-geometry reproduces a rendered frame).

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
// Built once per film: a fixed camera measures the path once.
class FrameCamera {
 public:
  FrameCamera(const motion::Timeline& timeline, double aspect);
  ObliqueOrthographicCamera at(double t) const;

 private:
  const motion::Timeline& timeline_;
  ObliqueOrthographicCamera fixed_;  // camera = fixed: the whole film's
};

// The aspect `export --geometry` frames for, having no image: the renderer's default 16:9.
constexpr double kDefaultAspect = 16.0 / 9.0;

// The body's capsules and the camera at time t.
SceneDescription frameScene(const motion::Timeline& timeline, const FrameCamera& camera, double t);

// The instants of a shutter centred on t (one when shutterSeconds is 0), all with t's camera.
std::vector<SceneDescription> shutterScenes(const motion::Timeline& timeline, const FrameCamera& camera, double t, double shutterSeconds);

}  // namespace hashire::sequence
