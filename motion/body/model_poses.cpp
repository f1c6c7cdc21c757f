#include "motion/body/model_poses.h"

#include "motion/body/running_bounce.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hashire::motion {

BodyPose runningPose(const RunningModel& model, const BodyDimensions& body, double v, double phase) {
  BodyPose pose;
  pose.right = model.angles(v, phase);
  pose.left = model.angles(v, phase + std::numbers::pi);
  pose.root = {0.0, model.rootHeight(v, phase) * body.legLength(), 0.0};
  placeOnGround(pose, body);
  return pose;
}

BodyPose jumpingPose(const JumpingModel& model, const BodyDimensions& body, double distance, double seconds) {
  const JumpPose j = model.pose(distance, seconds);
  BodyPose pose;
  pose.right = pose.left = j.angles;
  pose.root = {j.rootForward, j.rootHeight * body.legLength(), 0.0};
  placeOnGround(pose, body);
  return pose;
}

double placeOnGround(BodyPose& pose, const BodyDimensions& body) {
  const double low = lowestFootPoint(markers(pose, body), body);
  if (low >= 0.0) return 0.0;
  pose.root.y -= low;
  return -low;
}

}  // namespace hashire::motion

namespace hashire::motion {

double runningWaistHeight(const RunningModel& model, const BodyDimensions& body, double v, double stanceFraction, double phase) {
  const double step = 0.5 * model.strideSeconds(v);
  const double contact = stanceFraction * 2.0 * step;
  // The right foot at its touch-down (phase 0) with the waist at the bounce's touch-down height over
  // the captured mean: how far its sole is off the ground is how much the mean comes down (or up).
  const double touchDown = model.rootMeanHeight(v) * body.legLength() + bounceOffset(0.0, contact, step);
  BodyPose atTouchDown;
  atTouchDown.right = model.angles(v, 0.0);
  atTouchDown.root = {0.0, touchDown, 0.0};
  const FootMarkers foot = footMarkers(legFromAngles(atTouchDown.right, pelvisFrame(atTouchDown), body, 0), body);
  const double sole = std::min(foot.heel.y, foot.toe.y) - body.footRadius;
  return touchDown - sole + bounceOffset(phase / std::numbers::pi, contact, step) - bounceOffset(0.0, contact, step);
}

}  // namespace hashire::motion
