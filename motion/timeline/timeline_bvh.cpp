#include "motion/timeline/timeline_bvh.h"

#include <cmath>

#include "motion/body/bvh_skeleton.h"

namespace hashire::motion {

int frameCount(double durationSeconds, double fps) { return static_cast<int>(std::floor(durationSeconds * fps + 1e-9)) + 1; }

BvhClip timelineToBvh(const Timeline& timeline, double rate) {
  const double fps = rate > 0.0 ? rate : timeline.script().settings.fps;
  const int frames = frameCount(timeline.duration(), fps);
  BvhBody bvh = bvhBody(timeline.body());
  bvh.clip.source = timeline.script().file;
  bvh.clip.frameTime = 1.0 / fps;
  bvh.clip.values.reserve(static_cast<std::size_t>(frames) * static_cast<std::size_t>(bvh.clip.channelCount));
  for (int f = 0; f < frames; ++f) appendBvhFrame(bvh, timeline.poseAt(f / fps), timeline.body());
  return std::move(bvh.clip);
}

}  // namespace hashire::motion
