#pragma once
// A script's motion as `hashire analyze` measures it: exported to BVH (as `hashire export --bvh`
// writes it) and read back through the same joints as a capture, with the floor known exactly: the
// ground is y = 0 and the body's foot is a capsule of known shape.

#include "motion/analysis/motion_frames.h"
#include "motion/timeline/timeline.h"

namespace hashire::motion {

// `fps` > 0 samples the motion at that rate instead of the script's.
MotionFrames framesFromTimeline(const Timeline& timeline, double fps);

// The floor of hashire's body: where each foot point is when the foot is flat on the ground.
Floor exactFloor(const BodyDimensions& body);

}  // namespace hashire::motion
