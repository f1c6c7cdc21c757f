#include "motion/body/model_poses.h"

#include <cmath>

namespace hashire::motion {

BodyPose runningPose(const RunningModel& model, const BodyDimensions& body, double v, double phase) {
  BodyPose pose;
  pose.right = model.angles(v, phase);
  pose.left = model.angles(v, phase + 3.14159265358979323846);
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
