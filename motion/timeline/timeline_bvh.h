#pragma once
// A script's whole motion as a BVH clip (motion/body/bvh_skeleton.h): one frame per rendered frame,
// at the script's fps, so that a frame of the BVH and the same frame of `hashire render` show the
// same pose.

#include "motion/bvh/bvh.h"
#include "motion/timeline/timeline.h"

namespace hashire::motion {

// Frames 0 … n−1 at t = f / fps with n = floor(duration · fps + 1e-9) + 1, as `hashire render` counts
// them (the epsilon keeps a duration that is a whole number of frames from losing its last one).
int frameCount(double durationSeconds, double fps);

// One frame per rendered frame at the script's fps, or at `fps` when it is > 0 (for analysis).
BvhClip timelineToBvh(const Timeline& timeline, double fps = 0.0);

}  // namespace hashire::motion
