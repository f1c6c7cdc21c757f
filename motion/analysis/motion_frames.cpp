#include "motion/analysis/motion_frames.h"

#include <algorithm>

#include <fmt/format.h>
#include <glm/matrix.hpp>

#include "base/user_error.h"

namespace hashire::motion {

Floor calibratedFloor(const std::vector<AnalysisFrame>& frames) {
  Floor floor;
  floor.ankleHeight = floor.ballHeight = floor.tipHeight = 1e30;
  for (const AnalysisFrame& f : frames)
    for (const FootPoints& foot : f.feet) {
      floor.ankleHeight = std::min(floor.ankleHeight, foot.ankle.y);
      floor.ballHeight = std::min(floor.ballHeight, foot.ball.y);
      floor.tipHeight = std::min(floor.tipHeight, foot.tip.y);
    }
  return floor;
}

MotionFrames framesFromBvh(const BvhClip& clip, const FramesFromBvh& options) {
  const AnalysisJoints& j = options.joints;
  const int rHip = clip.require(j.rightHip), lHip = clip.require(j.leftHip);
  const int rShoulder = clip.require(j.rightShoulder), lShoulder = clip.require(j.leftShoulder);
  const int rAnkle = clip.require(j.rightAnkle), lAnkle = clip.require(j.leftAnkle);
  const int rBall = clip.require(j.rightBall), lBall = clip.require(j.leftBall);
  auto endSiteOf = [&](int parent) {
    for (std::size_t i = 0; i < clip.joints.size(); ++i)
      if (clip.joints[i].endSite && clip.joints[i].parent == parent) return static_cast<int>(i);
    return -1;
  };
  // The heel: the End Site of the heel joint, which only hashire's skeleton has (CMU's ankle has just
  // the toe below it). Exports before the heel joint had the heel as an End Site of the foot itself.
  auto heelOf = [&](const std::string& name, int ankle) {
    if (const int joint = clip.find(name); joint >= 0) return endSiteOf(joint);
    return endSiteOf(ankle);
  };
  const int rHeel = heelOf(j.rightHeel, rAnkle), lHeel = heelOf(j.leftHeel, lAnkle);
  const int rTip = endSiteOf(rBall), lTip = endSiteOf(lBall);
  if (rTip < 0 || lTip < 0)
    throw UserError(SourceLocation{clip.source, 0, 0, {}},
                    fmt::format("joint '{}' has no End Site (the toe tip)", rTip < 0 ? j.rightBall : j.leftBall));
  const int count = clip.frameCount() - options.skipFrames;
  if (count < 3)
    throw UserError(SourceLocation{clip.source, 0, 0, {}},
                    fmt::format("only {} frames after skipping {}; need at least 3", std::max(count, 0), options.skipFrames));
  MotionFrames out;
  out.source = clip.source;
  out.frameTime = options.frameTime > 0.0 ? options.frameTime : clip.frameTime;
  std::vector<int> rotating;
  for (std::size_t i = 0; i < clip.joints.size(); ++i)
    if (!clip.joints[i].endSite) rotating.push_back(static_cast<int>(i)), out.jointNames.push_back(clip.joints[i].name);
  const double s = options.metresPerUnit;
  for (int f = options.skipFrames; f < clip.frameCount(); ++f) {
    const std::vector<glm::dmat4> world = worldFromJoints(clip, f);
    auto at = [&](int joint) { return glm::dvec3(world[static_cast<std::size_t>(joint)][3]) * s; };
    AnalysisFrame a;
    a.rightHip = at(rHip), a.leftHip = at(lHip);
    a.waist = 0.5 * (a.rightHip + a.leftHip);
    a.shoulderCentre = 0.5 * (at(rShoulder) + at(lShoulder));
    a.feet[0].ankle = at(rAnkle), a.feet[0].ball = at(rBall), a.feet[0].tip = at(rTip);
    a.feet[1].ankle = at(lAnkle), a.feet[1].ball = at(lBall), a.feet[1].tip = at(lTip);
    if (rHeel >= 0 && lHeel >= 0) {
      a.feet[0].heel = at(rHeel), a.feet[1].heel = at(lHeel);
      a.feet[0].hasHeel = a.feet[1].hasHeel = true;
    }
    out.frames.push_back(a);
    std::vector<glm::dmat3> local;
    local.reserve(rotating.size());
    for (int joint : rotating) {
      const int parent = clip.joints[static_cast<std::size_t>(joint)].parent;
      const glm::dmat3 r(world[static_cast<std::size_t>(joint)]);
      local.push_back(parent < 0 ? r : glm::transpose(glm::dmat3(world[static_cast<std::size_t>(parent)])) * r);
    }
    out.rotations.push_back(std::move(local));
  }
  out.floor = calibratedFloor(out.frames);
  return out;
}

}  // namespace hashire::motion
