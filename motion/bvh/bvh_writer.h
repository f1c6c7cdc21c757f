#pragma once
// BVH text from a BvhClip: the inverse of parseBvh (bvh.h), for any clip — a vendored capture or the
// motion hashire generates. Writes one ROOT, JOINT/End Site blocks in the clip's tree, each joint's
// channels in its own order, and one line of values per frame.

#include <string>

#include "motion/bvh/bvh.h"

namespace hashire::motion {

// Offsets and channel values get six decimals: each is within 5e-7 of its value (units, degrees),
// so a joint five bones from the root re-reads within a few 1e-6 units, and a clip read from a file
// with at most six decimals (CMU's have five) writes back exactly. The frame time is written in
// full, so that 1/fps reads back as exactly the same double. Throws std::logic_error for a clip no
// BVH file can hold (no single root first, a parent after its child, an End Site with channels or
// children, a name with a line break, a frame time not > 0): bugs in whoever built the clip, not
// user mistakes.
std::string writeBvh(const BvhClip& clip);

}  // namespace hashire::motion
