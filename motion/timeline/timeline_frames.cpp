#include "motion/timeline/timeline_frames.h"

#include "motion/timeline/timeline_bvh.h"

namespace hashire::motion {

Floor exactFloor(const BodyDimensions& body) {
  const LegPose flat = flatFootOnGround(glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), body);
  const FootMarkers foot = footMarkers(flat, body);
  Floor floor;
  floor.exact = true;
  floor.ankleHeight = flat.ankle.y;
  floor.ballHeight = foot.toe.y;
  floor.tipHeight = foot.tip.y;
  floor.soleRadius = body.footRadius;
  return floor;
}

MotionFrames framesFromTimeline(const Timeline& timeline, double fps) {
  FramesFromBvh options;  // metres, no reference frame
  MotionFrames frames = framesFromBvh(timelineToBvh(timeline, fps), options);
  frames.floor = exactFloor(timeline.body());
  return frames;
}

}  // namespace hashire::motion
