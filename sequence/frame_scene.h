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

// The body's capsules and the camera at time t. A tracking camera follows the waist's ground point
// (which has no stride bounce or foot-lock wobble) at a fixed height; a fixed one stays at the start.
SceneDescription frameScene(const motion::Timeline& timeline, double t);
ObliqueOrthographicCamera frameCamera(const motion::Timeline& timeline, double t);

// The instants of a shutter centred on t (one when shutterSeconds is 0), all with t's camera.
std::vector<SceneDescription> shutterScenes(const motion::Timeline& timeline, double t, double shutterSeconds);

}  // namespace hashire::sequence
