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
  // The tip is a point of the foot's surface (the front of its ball sphere): it is on the ground at
  // height 0, which it reaches as the foot pushes off, not when it stands flat.
  floor.tipHeight = 0.0;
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
