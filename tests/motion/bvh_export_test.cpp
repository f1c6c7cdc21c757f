// The BVH export (motion/body/bvh_skeleton.h, motion/timeline/timeline_bvh.h) against the body it
// comes from: written as text, re-read with our own parser, every frame's joints must be where
// markers() puts the same instant's points, on both sides — while running, turning (heading past
// ±180°, leaning into the turn) and jumping. Measured: the largest error over all the scripts here
// is 8.2e-7 m (the file's six decimals; the limit is 1e-4 m).

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "motion/analysis/motion_frames.h"
#include "motion/body/bvh_skeleton.h"
#include "motion/bvh/bvh_writer.h"
#include "motion/timeline/timeline_bvh.h"
#include "tests/motion/committed_models.h"

namespace hashire::motion {
namespace {

const CommittedModels& models() { return committedModels(); }

// A script, its timeline, and its BVH as another tool would see it: written, then read back.
struct Export {
  Script script;
  Timeline timeline{script, models().running, models().jumping};
  std::string text = writeBvh(timelineToBvh(timeline));
  BvhClip clip = parseBvh(text, "export.bvh");
  BvhBody skeleton = bvhBody(timeline.body());
  explicit Export(Script s) : script(std::move(s)) {}
};
// (members are built in order: the timeline refers to the script, so an Export never moves)
std::unique_ptr<Export> exportOf(Script script) { return std::make_unique<Export>(std::move(script)); }
std::unique_ptr<Export> exportOfFile(const std::string& relative) { return exportOf(loadScript(std::string(HASHIRE_SOURCE_DIR "/") + relative)); }

// Where skeleton.cpp puts the eye corner and temple in the head's frame (x forward along the face,
// y up the head, z to the right), lateral = +1 right, −1 left.
glm::dvec3 eyeCornerInHead(const BodyDimensions& b, double lateral) { return {0.8 * b.headRadius, 0.5 * b.head, lateral * 0.45 * b.headRadius}; }
glm::dvec3 templeInHead(const BodyDimensions& b, double lateral) { return {0.3 * b.headRadius, 0.65 * b.head, lateral * 0.85 * b.headRadius}; }

struct Comparison {
  double largest = 0.0;
  std::string where;  // the worst point and frame
  double largestLeanDeg = 0.0, headingTravelDeg = 0.0;
  int jumpingFrames = 0;
};

// Every frame: each point of markers() against its joint in the re-read BVH.
Comparison compare(const Export& e) {
  const BodyDimensions& body = e.timeline.body();
  const double fps = e.script.settings.fps;
  Comparison out;
  double previousHeading = 0.0;
  for (int f = 0; f < e.clip.frameCount(); ++f) {
    const double t = f / fps;
    const BodyPose pose = e.timeline.poseAt(t);
    const BodyMarkers m = markers(pose, body);
    const auto world = worldFromJoints(e.clip, f);
    auto at = [&](int joint) { return glm::dvec3(world[static_cast<std::size_t>(joint)][3]); };
    auto in = [&](int joint, glm::dvec3 local) { return glm::dvec3(world[static_cast<std::size_t>(joint)] * glm::dvec4(local, 1.0)); };
    auto check = [&](const char* name, glm::dvec3 bvh, glm::dvec3 marker) {
      const double error = glm::length(bvh - marker);
      if (error > out.largest) out.largest = error, out.where = fmt::format("{} at frame {}", name, f);
    };
    check("waist", at(e.skeleton.waist), 0.5 * (m.right.hipJoint + m.left.hipJoint));
    for (int s = 0; s < 2; ++s) {
      const SideMarkers& x = s == 0 ? m.right : m.left;
      const BvhSideJoints& j = s == 0 ? e.skeleton.right : e.skeleton.left;
      const double lateral = s == 0 ? 1.0 : -1.0;
      check("hip joint", at(j.hipJoint), x.hipJoint);
      check("waist marker", at(j.hipJoint), x.p[kWaist]);
      check("knee", at(j.knee), x.p[kKnee]);
      check("ankle", at(j.ankle), x.ankle);
      check("heel", at(j.heel), x.p[kHeel]);
      check("toe", at(j.toe), x.p[kToe]);
      check("toe tip", at(j.tip), x.toeTip);
      check("shoulder centre", at(j.shoulderCentre), x.shoulderCentre);
      check("head joint", at(j.headJoint), x.headJoint);
      check("head top", at(j.headTop), x.headTop);
      check("eye corner", in(j.headJoint, eyeCornerInHead(body, lateral)), x.p[kEyeCorner]);
      check("temple", in(j.headJoint, templeInHead(body, lateral)), x.p[kTemple]);
      check("shoulder", at(j.shoulder), x.p[kShoulder]);
      check("elbow", at(j.elbow), x.p[kElbow]);
      check("wrist", at(j.wrist), x.p[kWrist]);
      // The hand sphere sits 0.45 of the hand's length along the forearm (skeleton.cpp).
      check("hand", at(j.wrist) + 0.45 * (at(j.fingertips) - at(j.wrist)), x.hand);
    }
    out.largestLeanDeg = std::max(out.largestLeanDeg, std::abs(pose.lean) * 180.0 / std::numbers::pi);
    if (f > 0) out.headingTravelDeg += std::abs(pose.heading - previousHeading) * 180.0 / std::numbers::pi;
    previousHeading = pose.heading;
    out.jumpingFrames += e.timeline.stateAt(t).state == Activity::kJumping ? 1 : 0;
  }
  return out;
}

constexpr double kLimit = 1e-4;  // metres

void expectMarkersReproduced(const std::string& script) {
  const auto e = exportOfFile(script);
  ASSERT_EQ(e->clip.frameCount(), frameCount(e->timeline.duration(), e->script.settings.fps));
  const Comparison c = compare(*e);
  EXPECT_LT(c.largest, kLimit) << c.where;
  ::testing::Test::RecordProperty("max_marker_error_m", fmt::format("{:.3g}", c.largest));
  std::printf("%s: max marker error %.3g m (%s)\n", script.c_str(), c.largest, c.where.c_str());
}

TEST(BvhExport, RunningReproducesTheMarkers) {
  const auto e = exportOfFile("scenes/commands/accelerate.txt");
  const Comparison c = compare(*e);
  EXPECT_LT(c.largest, kLimit) << c.where;
  std::printf("accelerate.txt: max marker error %.3g m (%s)\n", c.largest, c.where.c_str());
}

// A turn longer than two whole circles: heading far past ±180°, the body leaning into it.
Script longTurn() { return parseScript("duration = 12\n0 走れ\n1 999左折\n", "long_turn.txt"); }

TEST(BvhExport, TurningReproducesTheMarkers) {
  for (const char* file : {"scenes/commands/turn_left.txt", "scenes/commands/turn_right.txt"}) {
    const auto e = exportOfFile(file);
    const Comparison c = compare(*e);
    ASSERT_GT(c.largestLeanDeg, 5.0) << file << " must lean the body";
    EXPECT_LT(c.largest, kLimit) << file << ": " << c.where;
    std::printf("%s: max marker error %.3g m (%s); lean up to %.1f°\n", file, c.largest, c.where.c_str(), c.largestLeanDeg);
  }
  const auto e = exportOf(longTurn());
  const Comparison c = compare(*e);
  ASSERT_GT(c.headingTravelDeg, 720.0) << "the script must turn past ±180° more than once";
  EXPECT_LT(c.largest, kLimit) << c.where;
  std::printf("long_turn.txt: max marker error %.3g m (%s); heading travel %.0f°\n", c.largest, c.where.c_str(), c.headingTravelDeg);
}

TEST(BvhExport, JumpingReproducesTheMarkers) {
  const auto e = exportOfFile("scenes/commands/jump.txt");
  const Comparison c = compare(*e);
  ASSERT_GT(c.jumpingFrames, 24) << "the script must jump";
  EXPECT_LT(c.largest, kLimit) << c.where;
  std::printf("jump.txt: max marker error %.3g m (%s)\n", c.largest, c.where.c_str());
}

TEST(BvhExport, DemoReproducesTheMarkers) { expectMarkersReproduced("scenes/demo.txt"); }

TEST(BvhExport, AnyBodyHeightReproducesTheMarkers) {
  const auto e = exportOf(parseScript("body_height = 1.93\nduration = 3\n0 走れ\n1 045右折\n", "tall.txt"));
  const Comparison c = compare(*e);
  EXPECT_LT(c.largest, kLimit) << c.where;
}

// The test above can fail: the same numbers read with the rotation channels in another order put
// the leaning body centimetres away (only the root has more than one non-zero angle, so this tests
// the root's decomposition in particular).
TEST(BvhExport, AnotherRotationOrderWouldNotReproduceThem) {
  auto e = exportOfFile("scenes/commands/turn_left.txt");
  std::string text = e->text;
  for (std::size_t at = 0; (at = text.find("Zrotation Xrotation Yrotation", at)) != std::string::npos;)
    text.replace(at, 29, "Yrotation Xrotation Zrotation");
  e->clip = parseBvh(text, "reordered.bvh");
  EXPECT_GT(compare(*e).largest, 0.01);
}

TEST(BvhExport, HierarchyChannelsAndFrames) {
  const auto e = exportOf(parseScript("fps = 30\nduration = 2.5\n0 走れ\n", "thirty.txt"));
  const BvhClip& clip = e->clip;
  using C = BvhChannel;
  ASSERT_FALSE(clip.joints.empty());
  EXPECT_EQ(clip.joints[0].name, "Hips");
  EXPECT_EQ(clip.joints[0].channels, (std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation}));
  std::string names;
  for (std::size_t j = 1; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    names += (names.empty() ? "" : " ") + joint.name;
    if (joint.endSite) continue;
    EXPECT_EQ(joint.channels, (std::vector<C>{C::Zrotation, C::Xrotation, C::Yrotation})) << joint.name;
  }
  EXPECT_EQ(names,
            "RightUpLeg RightLeg RightFoot RightHeel RightHeel_End RightToeBase RightToeBase_End "
            "LeftUpLeg LeftLeg LeftFoot LeftHeel LeftHeel_End LeftToeBase LeftToeBase_End "
            "RightSpine RightNeck RightHead RightHead_End RightArm RightForeArm RightHand RightHand_End "
            "LeftSpine LeftNeck LeftHead LeftHead_End LeftArm LeftForeArm LeftHand LeftHand_End");
  EXPECT_EQ(clip.frameTime, 1.0 / 30.0);
  EXPECT_EQ(clip.frameCount(), 76) << "2.5 s at 30 fps: frames 0 … 75, as `hashire render` counts them";
  EXPECT_NE(e->text.find("MOTION\nFrames: 76\nFrame Time: 0.03333333333333333\n"), std::string::npos);
  EXPECT_EQ(frameCount(2.51, 30.0), 76);
  EXPECT_EQ(frameCount(12.0, 24.0), 289);
}

// Standard BVH: an End Site ends a chain, so a joint has at most one, and then no other child (the
// heel used to be a second End Site under the foot, beside the toe base). Read back with our parser.
TEST(BvhExport, EveryEndSiteIsItsJointsOnlyChild) {
  const auto e = exportOfFile("scenes/demo.txt");
  const BvhClip& clip = e->clip;
  std::vector<int> endSites(clip.joints.size(), 0), children(clip.joints.size(), 0);
  for (const BvhJoint& joint : clip.joints) {
    if (joint.parent < 0) continue;
    ++children[static_cast<std::size_t>(joint.parent)];
    if (joint.endSite) ++endSites[static_cast<std::size_t>(joint.parent)];
  }
  int withEndSite = 0;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    EXPECT_LE(endSites[j], 1) << clip.joints[j].name;
    if (endSites[j] == 1) {
      EXPECT_EQ(children[j], 1) << clip.joints[j].name << " has an End Site and other children";
    }
    withEndSite += endSites[j];
  }
  EXPECT_EQ(withEndSite, 8) << "per side: the heel, the toes' tip, the top of the head and the fingertips";
  // The heel joint sits at the ankle and never turns; its End Site is the heel point.
  for (const BvhSideJoints* side : {&e->skeleton.right, &e->skeleton.left}) {
    EXPECT_EQ(clip.joints[static_cast<std::size_t>(side->heelJoint)].parent, side->ankle);
    EXPECT_EQ(clip.joints[static_cast<std::size_t>(side->heelJoint)].offset, glm::dvec3(0.0));
    EXPECT_EQ(clip.joints[static_cast<std::size_t>(side->heel)].parent, side->heelJoint);
    for (int f = 0; f < clip.frameCount(); ++f)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(clip.frame(f)[clip.joints[static_cast<std::size_t>(side->heelJoint)].firstChannel + c], 0.0);
  }
}

// hashire analyze finds the heel (the heel joint's End Site) in an exported file, where the markers put it.
TEST(BvhExport, AnalysisFindsTheHeel) {
  const auto e = exportOfFile("scenes/commands/turn_left.txt");
  const MotionFrames frames = framesFromBvh(e->clip, {});
  ASSERT_EQ(static_cast<int>(frames.frames.size()), e->clip.frameCount());
  double largest = 0.0;
  for (int f = 0; f < e->clip.frameCount(); ++f) {
    const BodyMarkers m = markers(e->timeline.poseAt(f / e->script.settings.fps), e->timeline.body());
    for (int s = 0; s < 2; ++s) {
      const FootPoints& foot = frames.frames[static_cast<std::size_t>(f)].feet[static_cast<std::size_t>(s)];
      ASSERT_TRUE(foot.hasHeel);
      largest = std::max(largest, glm::length(foot.heel - (s == 0 ? m.right : m.left).p[kHeel]));
    }
  }
  EXPECT_LT(largest, kLimit);
}

// The rest pose is the body's dimensions: every offset is one bone, hips and shoulders to the sides.
TEST(BvhExport, OffsetsAreTheBodysBones) {
  const BodyDimensions b = BodyDimensions::fromHeight(1.81);
  const BvhBody bvh = bvhBody(b);
  auto offset = [&](int joint) { return bvh.clip.joints[static_cast<std::size_t>(joint)].offset; };
  for (int s = 0; s < 2; ++s) {
    const BvhSideJoints& j = s == 0 ? bvh.right : bvh.left;
    const double lateral = s == 0 ? 1.0 : -1.0;
    EXPECT_LE(glm::length(offset(j.hipJoint) - glm::dvec3(0, 0, lateral * b.hipHalfWidth)), 1e-12);
    EXPECT_LE(glm::length(offset(j.knee) - glm::dvec3(0, -b.thigh, 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.ankle) - glm::dvec3(0, -b.shank, 0)), 1e-12);
    // The rest foot is flat: heel and ball at the same height, the ankle → ball line tilted down.
    const double flat = flatFootDeg(b) * std::numbers::pi / 180.0;
    EXPECT_LT(flat, 0.0);
    EXPECT_LE(glm::length(offset(j.toe) - b.ankleToToe * glm::dvec3(std::cos(flat), std::sin(flat), 0)), 1e-12);
    EXPECT_NEAR(offset(j.heel).y, offset(j.toe).y, 1e-12);
    EXPECT_LE(glm::length(offset(j.tip) - b.footRadius * glm::dvec3(std::cos(flat), std::sin(flat), 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.spine)), 0.0);
    EXPECT_LE(glm::length(offset(j.shoulderCentre) - glm::dvec3(0, b.trunk, 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.headJoint) - glm::dvec3(0, b.neck, 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.headTop) - glm::dvec3(0, b.head, 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.shoulder) - glm::dvec3(0, b.trunk, lateral * b.shoulderHalfWidth)), 1e-12);
    EXPECT_LE(glm::length(offset(j.elbow) - glm::dvec3(0, -b.upperArm, 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.wrist) - glm::dvec3(0, -b.forearm, 0)), 1e-12);
    EXPECT_LE(glm::length(offset(j.fingertips) - glm::dvec3(0, -b.hand, 0)), 1e-12);
  }
}

// Heading goes round more than twice; the root's angles follow it without jumping by 360° between
// frames. (The largest step, 25°, is the lean at the start of a turn: the timeline starts a large
// turn at the full yaw rate, so the lean reaches its 25° limit within one frame.)
TEST(BvhExport, RootAnglesAreContinuousThroughTurns) {
  const auto e = exportOf(longTurn());
  double largestStep = 0.0, largestAngle = 0.0;
  for (int f = 1; f < e->clip.frameCount(); ++f)
    for (int c = 3; c < 6; ++c) {
      largestStep = std::max(largestStep, std::abs(e->clip.frame(f)[c] - e->clip.frame(f - 1)[c]));
      largestAngle = std::max(largestAngle, std::abs(e->clip.frame(f)[c]));
    }
  EXPECT_LT(largestStep, 30.0);
  EXPECT_GT(largestAngle, 720.0);
}

}  // namespace
}  // namespace hashire::motion
