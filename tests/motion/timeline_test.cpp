// The timeline against its rules: no pops, bounded turns that trace curves, commands waiting for a
// landing, clamping and no-ops as warnings, and the heading conventions.

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "motion/timeline/timeline.h"
#include "tests/motion/committed_models.h"

namespace hashire::motion {
namespace {

const CommittedModels& models() { return committedModels(); }

// The largest change of any angle (either side) between consecutive frames at `fps`.
double largestStep(const Timeline& t, double fps, double from, double to) {
  double largest = 0.0;
  BodyPose previous = t.poseAt(from);
  for (double s = from + 1.0 / fps; s <= to; s += 1.0 / fps) {
    const BodyPose p = t.poseAt(s);
    for (int i = 0; i < kAngleCount; ++i)
      largest = std::max({largest, std::abs(p.right[i] - previous.right[i]), std::abs(p.left[i] - previous.left[i])});
    previous = p;
  }
  return largest;
}

// The largest one-frame change a motion can produce, whatever the frame grid's alignment.
double largestStepAnyAlignment(const Timeline& t, double fps, double from, double to) {
  double largest = 0.0;
  for (int k = 0; k < 8; ++k) largest = std::max(largest, largestStep(t, fps, from + k / (8.0 * fps), to));
  return largest;
}

// The motions themselves set the bar: steady running at the fastest valid speed, and a jump on its
// own (its push-off plantarflexes the foot faster than any running step). Transitions must add no
// step larger than these.
TEST(Timeline, TransitionsChangeNoAngleFasterThanTheMotionsThemselves) {
  const Timeline steady(parseScript("speed = 20\n0 走れ\n", "steady.txt"), models().running, models().jumping);
  const double runningStep = largestStepAnyAlignment(steady, 24.0, 1.5, 3.0);
  const Timeline jumpAlone(parseScript("0 1.5跳躍\n", "jump.txt"), models().running, models().jumping);
  const double jumpingStep = largestStepAnyAlignment(jumpAlone, 24.0, 0.0, jumpAlone.duration());
  ASSERT_GT(runningStep, 5.0);  // the references are real motion
  // Every transition: start, accelerate hard, turn a lot, jump from a run, slow, stop, jump standing.
  const Timeline busy(parseScript("0 走れ\n1 大きく加速\n1.5 大きく加速\n2 180左折\n4 1.5跳躍\n6.5 小さく減速\n7 大きく減速\n8 停止\n9 1.5跳躍\n",
                                  "busy.txt"),
                      models().running, models().jumping);
  EXPECT_LE(largestStep(busy, 24.0, 0.0, busy.duration()), std::max(runningStep, jumpingStep));
  // Outside the jumps, nothing moves faster than running: start, speed changes, turn, stop.
  const Timeline noJumps(parseScript("0 走れ\n1 大きく加速\n1.5 大きく加速\n2 180左折\n5 小さく減速\n6 大きく減速\n7 停止\n9 走れ\n", "run.txt"),
                         models().running, models().jumping);
  EXPECT_LE(largestStep(noJumps, 24.0, 0.0, noJumps.duration()), runningStep);
}

TEST(Timeline, ALongTurnTakesTimeAndTracesACurve) {
  const Script s = parseScript("0 走れ\n1 999左折\n", "turn.txt");
  const Timeline t(s, models().running, models().jumping);
  EXPECT_GE(t.duration(), 4.0);
  // At most 120°/s: after 2 s of turning the heading has not reached 999°.
  EXPECT_LT(t.stateAt(3.0).heading, (999.0 - 100.0) * M_PI / 180.0);
  // Still turning at the end of the default duration, and the path is curved, not straight.
  const double h1 = t.stateAt(1.0).heading, h2 = t.stateAt(2.0).heading;
  EXPECT_GT(h2 - h1, 1.5);
  const glm::dvec3 a = t.stateAt(1.5).position, b = t.stateAt(2.0).position, c = t.stateAt(2.5).position;
  const glm::dvec3 chord = c - a, mid = b - a;
  EXPECT_GT(std::abs(chord.x * mid.z - chord.z * mid.x), 0.05);
  // Leaning into the (left) turn.
  EXPECT_GT(t.poseAt(2.0).lean, 0.05);
}

TEST(Timeline, LeftIncreasesHeadingAndPointsTheRunnerToMinusZ) {
  const Timeline t(parseScript("0 走れ\n1 左折\nduration = 6\n", "left.txt"), models().running, models().jumping);
  EXPECT_NEAR(t.stateAt(6.0).heading, M_PI / 2, 1e-3);
  EXPECT_LT(t.stateAt(6.0).position.z - t.stateAt(5.0).position.z, -2.0);  // moving along −Z
}

TEST(Timeline, CommandsDuringAJumpWaitForTheLanding) {
  const Timeline t(parseScript("0 跳躍\n0.5 左折\n", "jump.txt"), models().running, models().jumping);
  const double length = models().jumping.durationSeconds(1.0);
  EXPECT_EQ(t.stateAt(0.4).state, "jumping");
  EXPECT_NEAR(t.stateAt(length - 0.05).heading, 0.0, 1e-9);  // not yet
  EXPECT_GT(t.stateAt(length + 0.5).heading, 0.3);           // after landing
}

TEST(Timeline, ClampingAndNoOpsAreWarningsWithTheirLines) {
  const Timeline t(
      parseScript("0 減速\n1 走れ\n2 大きく加速\n2.5 大きく加速\n3 大きく加速\n3.5 大きく加速\n5 9.9跳躍\n6 走れ\n", "warn.txt"),
      models().running, models().jumping);
  std::vector<std::string> lines;
  for (const auto& w : t.warnings()) lines.push_back(std::to_string(w.line) + ": " + w.message);
  ASSERT_EQ(lines.size(), 4u) << ::testing::PrintToString(lines);
  EXPECT_EQ(lines[0], "1: 減速 has no effect while standing");
  EXPECT_EQ(lines[1], "6: speed 22.0 km/h is outside the running model's valid range [8.6, 20.1]; using 20.1");
  EXPECT_EQ(lines[2].rfind("7: jump distance 9.90 m is outside the jumping model's valid range [", 0), 0u) << lines[2];
  // 走れ during a jump out of a run waits for the landing, when the runner is running again.
  EXPECT_EQ(lines[3], "8: already running");
}

TEST(Timeline, RunningSpeedFollowsTheCommandsSmoothly) {
  const Timeline t(parseScript("speed = 12\n0 走れ\n2 加速\n", "speed.txt"), models().running, models().jumping);
  EXPECT_NEAR(t.stateAt(1.9).speedKmh, 12.0, 1e-9);
  EXPECT_NEAR(t.stateAt(2.1).speedKmh, 12.0 + 0.1 * kAccelerationKmhPerS, 0.05);  // ramping, not jumping
  EXPECT_NEAR(t.stateAt(3.0).speedKmh, 13.0, 1e-9);
  // The distance covered matches the speed once running steadily.
  const double d = glm::length(t.stateAt(4.0).position - t.stateAt(3.0).position);
  EXPECT_NEAR(d, 13.0 / 3.6, 0.01);
}

TEST(Timeline, BonesAndGroundHoldThroughAWholeScript) {
  const Timeline t(parseScript("0 走れ\n1 090右折\n3 跳躍\n6 停止\n", "s.txt"), models().running, models().jumping);
  for (double s = 0.0; s <= t.duration(); s += 0.05)
    EXPECT_GE(lowestFootPoint(markers(t.poseAt(s), t.body()), t.body()), -0.01) << s;
}

}  // namespace
}  // namespace hashire::motion
