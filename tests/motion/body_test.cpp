// Seeded property tests of the body built from the committed models (pbrt style: the seed is in
// every failure message).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "base/user_error.h"
#include "motion/body/model_poses.h"
#include "motion/models/model_files.h"

namespace hashire::motion {
namespace {

RunningModel runningModel(const char* form) {
  const std::string path = std::string(HASHIRE_SOURCE_DIR "/motion/models/running_") + form + ".json";
  return RunningModel(runningModelFromJson(readTextFile(path), path));
}
JumpingModel jumpingModel() {
  const std::string path = HASHIRE_SOURCE_DIR "/motion/models/jumping.json";
  return JumpingModel(jumpingModelFromJson(readTextFile(path), path));
}

struct Random {
  std::uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1p-53;
  }
};

void expectBonesHaveTheirLengths(const BodyMarkers& m, const BodyDimensions& b, const std::string& where) {
  for (const SideMarkers* s : {&m.right, &m.left}) {
    EXPECT_NEAR(glm::length(s->p[kKnee] - s->hipJoint), b.thigh, 1e-9) << where;
    EXPECT_NEAR(glm::length(s->ankle - s->p[kKnee]), b.shank, 1e-9) << where;
    EXPECT_NEAR(glm::length(s->p[kElbow] - s->p[kShoulder]), b.upperArm, 1e-9) << where;
    EXPECT_NEAR(glm::length(s->p[kWrist] - s->p[kElbow]), b.forearm, 1e-9) << where;
    EXPECT_NEAR(glm::length(s->p[kToe] - s->ankle), b.ankleToToe, 1e-9) << where;
    EXPECT_NEAR(glm::length(s->headTop - s->headJoint), b.head, 1e-9) << where;
    EXPECT_NEAR(glm::length(s->headJoint - s->shoulderCentre), b.neck, 1e-9) << where;
  }
  const glm::dvec3 waist = 0.5 * (m.right.hipJoint + m.left.hipJoint);
  EXPECT_NEAR(glm::length(m.right.shoulderCentre - waist), b.trunk, 1e-9) << where;
  EXPECT_NEAR(glm::length(m.right.hipJoint - m.left.hipJoint), 2 * b.hipHalfWidth, 1e-9) << where;
}

TEST(Body, BoneLengthsAreConstantWhileRunningJumpingAndTurning) {
  const auto run = runningModel("sine");
  const auto jump = jumpingModel();
  Random rnd{2024};
  for (int i = 0; i < 300; ++i) {
    const auto body = BodyDimensions::fromHeight(1.5 + 0.4 * rnd());
    BodyPose pose = i % 2 ? runningPose(run, body, run.minSpeed() + rnd() * (run.maxSpeed() - run.minSpeed()), 6.3 * rnd())
                          : jumpingPose(jump, body, jump.minDistance() + rnd() * (jump.maxDistance() - jump.minDistance()), rnd() * 3.0);
    pose.heading = 6.3 * rnd();
    pose.lean = 0.3 * (rnd() - 0.5);
    expectBonesHaveTheirLengths(markers(pose, body), body, "seed 2024, sample " + std::to_string(i));
  }
}

TEST(Body, LeftSideIsTheRightSideHalfAStrideLater) {
  const auto run = runningModel("sine");
  const auto body = BodyDimensions::fromHeight(1.7);
  for (double phase = 0.0; phase < 6.3; phase += 0.37) {
    const BodyPose now = runningPose(run, body, 13.0, phase);
    const BodyPose later = runningPose(run, body, 13.0, phase + std::numbers::pi);
    for (int i = 0; i < kAngleCount; ++i) EXPECT_NEAR(now.left[i], later.right[i], 1e-9);
  }
}

TEST(Body, FeetNeverGoThroughTheGround) {
  const auto body = BodyDimensions::fromHeight(1.7);
  for (const char* form : {"sine", "fourier"}) {
    const auto run = runningModel(form);
    for (double v = run.minSpeed(); v <= run.maxSpeed(); v += 1.0)
      for (int k = 0; k < 200; ++k)
        EXPECT_GE(lowestFootPoint(markers(runningPose(run, body, v, 2 * std::numbers::pi * k / 200), body), body), -0.01) << form << " " << v;
  }
  const auto jump = jumpingModel();
  for (double d = jump.minDistance(); d <= jump.maxDistance(); d += 0.2)
    for (int k = 0; k <= 100; ++k)
      EXPECT_GE(lowestFootPoint(markers(jumpingPose(jump, body, d, jump.durationSeconds(d) * k / 100), body), body), -0.01) << d;
}

TEST(Body, HeadingZeroFacesPlusXWithTheRightSideOnPlusZ) {
  const auto body = BodyDimensions::fromHeight(1.7);
  BodyPose pose;
  pose.right = pose.left = Angles{0, 0, 0, 0, 0, 30, 0, 0};  // thighs 30° forward
  pose.root = {0, 0.9, 0};
  BodyMarkers m = markers(pose, body);
  EXPECT_GT(m.right.p[kKnee].x, 0.1);
  EXPECT_GT(m.right.p[kKnee].z, 0.0);
  EXPECT_LT(m.left.p[kKnee].z, 0.0);
  pose.heading = std::numbers::pi / 2;  // counter-clockwise seen from above: now facing −Z
  m = markers(pose, body);
  EXPECT_LT(m.right.p[kKnee].z, -0.1);
  EXPECT_GT(m.right.p[kShoulder].x, 0.0);  // the right side is now +X
  pose.heading = 0;
  pose.lean = 0.2;  // leaning into a left turn: the head moves to the left (−Z)
  m = markers(pose, body);
  EXPECT_LT(m.right.headTop.z, -0.1);
}

TEST(Body, CapsulesAreNamedAndSized) {
  const auto body = BodyDimensions::fromHeight(1.7);
  std::vector<Capsule> capsules;
  std::vector<Sphere> spheres;
  appendBodyGeometry(markers(runningPose(runningModel("sine"), body, 13.0, 1.0), body), body, capsules, spheres);
  std::vector<std::string> names;
  for (const auto& c : capsules) names.push_back(c.name);
  for (const char* n : {"r_thigh", "r_shank", "r_foot", "l_thigh", "l_shank", "l_foot", "r_upper_arm", "r_forearm", "l_upper_arm", "l_forearm",
                        "trunk", "pelvis", "shoulders", "neck"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  ASSERT_EQ(spheres.size(), 3u);  // two hands and the head
  EXPECT_EQ(spheres.back().name, "head");
  EXPECT_NEAR(spheres.back().radius, 0.11, 0.005);  // the bench pose's head at 1.70 m
  for (const auto& c : capsules) EXPECT_GT(c.radius, 0.0);
}

TEST(Body, RefusesImplausibleHeights) {
  EXPECT_THROW(BodyDimensions::fromHeight(0.2), UserError);
  EXPECT_THROW(BodyDimensions::fromHeight(NAN), UserError);
  EXPECT_NO_THROW(BodyDimensions::fromHeight(2.1));
}

}  // namespace
}  // namespace hashire::motion
