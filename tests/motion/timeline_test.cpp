// The timeline against its rules — no pops, bounded turns that trace curves, commands waiting for a
// landing, clamping and no-ops as warnings, the heading conventions — and the motion it makes against
// what a person does, measured by `hashire analyze` (motion/analysis/motion_analysis.h) exactly as it
// measures the captures: planted feet, a waist that bounces and surges as a runner's, leans that build
// smoothly, starts and stops that take steps.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "motion/analysis/motion_analysis.h"
#include "motion/bvh/bvh.h"
#include "motion/fit/clip_manifest.h"
#include "motion/timeline/timeline.h"
#include "motion/timeline/timeline_frames.h"
#include "tests/motion/committed_models.h"

namespace hashire::motion {
namespace {

const CommittedModels& models() { return committedModels(); }

// A script's timeline (it refers to its script, which therefore lives beside it).
struct Motion {
  Script script;
  Timeline timeline;
  explicit Motion(const std::string& text, const RunningModel& running = models().running)
      : script(parseScript(text, "test.txt")), timeline(script, running, models().jumping) {}
  MotionReport analysed(double fps = 120.0) const { return analyseMotion(framesFromTimeline(timeline, fps)); }
};

// How far a joint turns between two local rotations (degrees).
double turnDeg(const glm::dmat3& a, const glm::dmat3& b) {
  const glm::dmat3 r = glm::transpose(a) * b;
  return std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// The largest turn of any joint between frames `span` frames apart, over the frames in [from, to] s:
// measured on the joints as exported (the legs as inverse kinematics places them), as `analyze` does.
double largestTurn(const MotionFrames& m, int span, double from, double to) {
  double largest = 0.0;
  for (std::size_t i = static_cast<std::size_t>(span); i < m.rotations.size(); ++i) {
    const double t = static_cast<double>(i) * m.frameTime;
    if (t - span * m.frameTime < from - 1e-9 || t > to + 1e-9) continue;
    for (std::size_t j = 0; j < m.rotations[i].size(); ++j)
      largest = std::max(largest, turnDeg(m.rotations[i - static_cast<std::size_t>(span)][j], m.rotations[i][j]));
  }
  return largest;
}

// The largest one-frame turn at 24 fps, whatever the frame grid's alignment (sampled at 120 fps,
// compared five frames apart).
double largestTurnAt24(const Timeline& t, double from, double to) { return largestTurn(framesFromTimeline(t, 120.0), 5, from, to); }

// The motions themselves set the bar: steady running at the fastest valid speed, and a jump on its
// own (its push-off plantarflexes the foot faster than any running step). Transitions must add no
// turn larger than these.
TEST(Timeline, TransitionsTurnNoJointFasterThanTheMotionsThemselves) {
  const Motion steady("speed = 20\nduration = 4\n0 走れ\n");
  const double runningStep = largestTurnAt24(steady.timeline, 2.5, 4.0);
  const Motion jumpAlone("0 1.5跳躍\n");
  const double jumpingStep = largestTurnAt24(jumpAlone.timeline, 0.0, jumpAlone.timeline.duration());
  ASSERT_GT(runningStep, 5.0);  // the references are real motion
  // Every transition: start, accelerate hard, turn a lot, jump from a run, slow, stop, jump standing.
  const Motion busy("0 走れ\n1 大きく加速\n1.5 大きく加速\n2 180左折\n4 1.5跳躍\n6.5 小さく減速\n7 大きく減速\n8 停止\n9 1.5跳躍\n");
  EXPECT_LE(largestTurnAt24(busy.timeline, 0.0, busy.timeline.duration()), std::max(runningStep, jumpingStep));
  // Outside the jumps, nothing moves faster than running: start, speed changes, turn, stop.
  const Motion noJumps("0 走れ\n1 大きく加速\n1.5 大きく加速\n2 180左折\n5 小さく減速\n6 大きく減速\n7 停止\n9 走れ\n");
  EXPECT_LE(largestTurnAt24(noJumps.timeline, 0.0, noJumps.timeline.duration()), runningStep);
}

// The first step from standing, against the one captured start (104_06): from its left foot's lift
// to its touch-down, no joint of ours turns faster than the capture's did.
TEST(Acceptance, AStartStepsOffNoFasterThanTheCapturedStart) {
  const std::string folder = HASHIRE_SOURCE_DIR "/motion/mocap/cmu";
  const ClipManifest manifest = loadManifest(folder);
  FramesFromBvh options;
  options.metresPerUnit = manifest.metresPerUnit;
  options.skipFrames = manifest.skipFrames;
  const MotionFrames capture = framesFromBvh(loadBvh(folder + "/104_06.bvh"), options);
  const MotionReport captured = analyseMotion(capture);
  // The left foot's first lift (the stance the clip starts in) and its next touch-down.
  double lift = -1.0, land = -1.0;
  for (const StanceReport& st : captured.stances)
    if (st.side == 1) {
      if (lift < 0.0)
        lift = st.end;
      else if (land < 0.0)
        land = st.start;
    }
  ASSERT_GT(land, lift);
  const int span = static_cast<int>(std::lround(1.0 / (24.0 * capture.frameTime)));
  const double capturedStep = largestTurn(capture, span, lift, land);
  ASSERT_GT(capturedStep, 5.0);
  for (double v : {7.0, 13.0, 20.0}) {
    const Motion r(fmt::format("speed = {}\nduration = 3\n0 走れ\n", v));
    const Footstep* first = nullptr;
    for (const Footstep& f : r.timeline.footsteps())
      if (f.side == 1 && f.down > 0.0) {
        first = &f;
        break;
      }
    ASSERT_NE(first, nullptr);
    EXPECT_LE(largestTurnAt24(r.timeline, 0.0, first->down), capturedStep) << v << " km/h";
  }
}

TEST(Timeline, ActivitiesHaveTheirEnglishAndJapaneseNames) {
  EXPECT_STREQ(englishName(Activity::kStanding), "standing");
  EXPECT_STREQ(englishName(Activity::kTurning), "turning");
  EXPECT_STREQ(japaneseName(Activity::kRunning), "走行中");
  EXPECT_STREQ(japaneseName(Activity::kJumping), "跳躍中");
  const Motion r("0 走れ\n2 右折\n4 停止\n");
  EXPECT_EQ(r.timeline.stateAt(0.0).state, Activity::kRunning);
  EXPECT_EQ(r.timeline.stateAt(2.5).state, Activity::kTurning);
  EXPECT_EQ(r.timeline.stateAt(r.timeline.duration()).state, Activity::kStanding);
}

TEST(Timeline, ALongTurnTakesTimeAndTracesACurve) {
  const Motion r("0 走れ\n1 999左折\n");
  const Timeline& t = r.timeline;
  EXPECT_GE(t.duration(), 4.0);
  // At most 120°/s: after 2 s of turning the heading has not reached 999°.
  EXPECT_LT(t.stateAt(3.0).heading, (999.0 - 100.0) * std::numbers::pi / 180.0);
  const double h1 = t.stateAt(1.5).heading, h2 = t.stateAt(2.5).heading;
  EXPECT_GT(h2 - h1, 1.0);
  const glm::dvec3 a = t.stateAt(1.5).position, b = t.stateAt(2.0).position, c = t.stateAt(2.5).position;
  const glm::dvec3 chord = c - a, mid = b - a;
  EXPECT_GT(std::abs(chord.x * mid.z - chord.z * mid.x), 0.05);
  // Leaning into the (left) turn.
  EXPECT_GT(t.poseAt(2.5).lean, 0.05);
}

TEST(Timeline, LeftIncreasesHeadingAndPointsTheRunnerToMinusZ) {
  const Motion r("0 走れ\n1 左折\nduration = 6\n");
  EXPECT_NEAR(r.timeline.stateAt(6.0).heading, std::numbers::pi / 2, 1e-3);
  EXPECT_LT(r.timeline.stateAt(6.0).position.z - r.timeline.stateAt(5.0).position.z, -2.0);  // moving along −Z
}

TEST(Timeline, CommandsDuringAJumpWaitForTheLanding) {
  const Motion r("0 跳躍\n0.5 走れ\n");
  const double length = models().jumping.durationSeconds(1.0);
  EXPECT_EQ(r.timeline.stateAt(0.4).state, Activity::kJumping);
  EXPECT_EQ(r.timeline.stateAt(length - 0.05).speedKmh, 0.0);  // not yet
  EXPECT_GT(r.timeline.stateAt(length + 1.0).speedKmh, 3.0);   // after landing
  // Later than asked, so said, with when: as the jump ends.
  ASSERT_EQ(r.timeline.warnings().size(), 1u);
  EXPECT_EQ(r.timeline.warnings()[0].line, 2);
  const std::string& message = r.timeline.warnings()[0].message;
  const std::string lead = "waited for the jump to land: takes effect at ";
  ASSERT_EQ(message.rfind(lead, 0), 0u) << message;
  EXPECT_NEAR(std::stod(message.substr(lead.size())), length, 0.01) << message;
  // A stop's last steps hold commands too (from when the first of its last two footsteps plants).
  const Motion reference("0 走れ\n3 停止\n");
  const auto& feet = reference.timeline.footsteps();
  ASSERT_GE(feet.size(), 2u);
  ASSERT_EQ(feet.back().up, kForever);
  const double glide = feet[feet.size() - 2].down;
  const Motion stop(fmt::format("0 走れ\n3 停止\n{:.3f} 右折\n9 走れ\n", glide + 0.05));
  std::vector<std::string> lines;
  for (const auto& w : stop.timeline.warnings()) lines.push_back(std::to_string(w.line) + ": " + w.message);
  // …and, taking effect once the runner stands, it turns at the next 走れ, as any turn given standing.
  ASSERT_EQ(lines.size(), 2u) << ::testing::PrintToString(lines);
  EXPECT_EQ(lines[0].rfind("3: waited for the stop's last steps: takes effect at ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1], "3: 右折 while standing turns at the next 走れ (the feet turn with the steps)");
}

TEST(Timeline, ClampingAndNoOpsAreWarningsWithTheirLines) {
  const Motion r("0 減速\n0.5 右折\n1 走れ\n2 大きく加速\n2.5 大きく加速\n3 大きく加速\n3.5 大きく加速\n5 9.9跳躍\n6 走れ\n");
  std::vector<std::string> lines;
  for (const auto& w : r.timeline.warnings()) lines.push_back(std::to_string(w.line) + ": " + w.message);
  ASSERT_EQ(lines.size(), 5u) << ::testing::PrintToString(lines);
  EXPECT_EQ(lines[0], "1: 減速 has no effect while standing");
  EXPECT_EQ(lines[1], "2: 右折 while standing turns at the next 走れ (the feet turn with the steps)");
  // The bounds as compared, not rounded (a rounded 20.2 would read as if 20.2 were allowed).
  EXPECT_EQ(lines[2], fmt::format("7: speed 22 km/h is outside the running model's valid range [{}, {}]; using {}", models().running.minSpeed(),
                                  models().running.maxSpeed(), models().running.maxSpeed()));
  // Out of a run, 跳躍 is a running jump: what its flight can cover at the speed bounds it.
  EXPECT_EQ(lines[3].rfind("8: a running jump of 9.90 m at 20.2 km/h is outside what its flight can cover [", 0), 0u) << lines[3];
  // 走れ during a jump out of a run waits for the landing, when the runner is running again.
  EXPECT_EQ(lines[4], "9: already running");
}

// A fixed duration that ends the film in the air says so, on the jump's line.
TEST(Timeline, AJumpCutByTheDurationIsWarnedAbout) {
  const Motion cut("duration = 1.2\n0 1.5跳躍\n");
  ASSERT_EQ(cut.timeline.warnings().size(), 1u);
  EXPECT_EQ(cut.timeline.warnings()[0].line, 2);
  EXPECT_EQ(cut.timeline.warnings()[0].message.rfind("the jump is cut by duration = 1.2 s (it lands and recovers by ", 0), 0u)
      << cut.timeline.warnings()[0].message;
  const Motion whole("0 1.5跳躍\n");
  EXPECT_TRUE(whole.timeline.warnings().empty());
}

// When the runner first stands after `from` seconds.
double standingAfter(const Timeline& t, double from) {
  for (double x = from; x <= t.duration(); x += 0.01)
    if (t.stateAt(x).state == Activity::kStanding) return x;
  return kForever;
}

TEST(Timeline, AGentleStopBrakesAtHalfTheRateAndStillLandsItsSteps) {
  for (double v : {10.0, 13.0, 18.0}) {
    const Motion plain(fmt::format("speed = {}\nduration = 10\n0 走れ\n3 停止\n", v));
    const Motion gentle(fmt::format("speed = {}\nduration = 10\n0 走れ\n3 そっと止まって\n", v));
    const Motion sudden(fmt::format("speed = {}\nduration = 10\n0 走れ\n3 急に止まれ\n", v));
    const double plainTime = standingAfter(plain.timeline, 3.0) - 3.0, gentleTime = standingAfter(gentle.timeline, 3.0) - 3.0;
    // Braking from v to the last steps' speed at half the rate takes Δv/1.5 s instead of Δv/3 s; the
    // last steps are the same. (80 %: the jerk limit rounds both ends of the braking.)
    const double braked = v / 3.6 - 0.9 * kGatherSpeedMs;
    EXPECT_GT(gentleTime, plainTime + 0.8 * braked * (1.0 / kGentleBrakingMs2 - 1.0 / kMaxBrakingMs2)) << v;
    EXPECT_LT(gentleTime, plainTime + 1.2 * braked * (1.0 / kGentleBrakingMs2 - 1.0 / kMaxBrakingMs2)) << v;
    EXPECT_DOUBLE_EQ(standingAfter(sudden.timeline, 3.0), standingAfter(plain.timeline, 3.0)) << v;  // the plain stop is already hard
    const MotionReport m = gentle.analysed();
    EXPECT_LE(m.slideMax, 0.05) << v;
    EXPECT_GE(m.waistVerticalAccelerationMin, -12.0) << v;
    EXPECT_LE(m.waistVerticalAccelerationMax, 25.0) << v;
    EXPECT_TRUE(gentle.timeline.warnings().empty()) << v;
  }
  // The next run brakes as usual again.
  const Motion again("speed = 13\n0 走れ\n3 ゆっくり停止\n8 走れ\n11 停止\n");
  const Motion once("speed = 13\n0 走れ\n3 停止\n8 走れ\n11 停止\n");
  EXPECT_NEAR(standingAfter(again.timeline, 11.0), standingAfter(once.timeline, 11.0), 0.02);
}

TEST(Timeline, AGentleJumpIsTheShortestAndAForcefulOneTheLongest) {
  const JumpingModel& jumping = models().jumping;
  const Motion shortest("0 軽く跳べ\n"), longest("0 思い切り跳べ\n");
  ASSERT_EQ(shortest.timeline.jumps().size(), 1u);
  ASSERT_EQ(longest.timeline.jumps().size(), 1u);
  EXPECT_DOUBLE_EQ(shortest.timeline.jumps()[0].distance, jumping.minDistance());
  EXPECT_DOUBLE_EQ(longest.timeline.jumps()[0].distance, jumping.maxDistance());
  EXPECT_TRUE(shortest.timeline.warnings().empty());
  EXPECT_TRUE(longest.timeline.warnings().empty());  // asked for the longest: no clamping to warn of
  // Out of a run, what a leap at that speed can fly: the longest beyond a plain 2 m leap's, unwarned.
  const Motion runShort("speed = 14\n0 走れ\n2 小さく跳べ\n"), runPlain("speed = 14\n0 走れ\n2 1.0跳躍\n"),
      runLong("speed = 14\n0 走れ\n2 全力で跳躍\n");
  const Motion runTooFar("speed = 14\n0 走れ\n2 9.9跳躍\n");
  ASSERT_EQ(runLong.timeline.leaps().size(), 1u);
  ASSERT_EQ(runShort.timeline.leaps().size(), 1u);
  ASSERT_EQ(runTooFar.timeline.leaps().size(), 1u);
  EXPECT_LT(runShort.timeline.leaps()[0].flight, runPlain.timeline.leaps()[0].flight);
  EXPECT_GT(runLong.timeline.leaps()[0].flight, runPlain.timeline.leaps()[0].flight);
  EXPECT_DOUBLE_EQ(runLong.timeline.leaps()[0].flight, runTooFar.timeline.leaps()[0].flight);  // both the longest
  EXPECT_TRUE(runLong.timeline.warnings().empty());
  EXPECT_TRUE(runShort.timeline.warnings().empty());
  EXPECT_EQ(runTooFar.timeline.warnings().size(), 1u);
  const MotionReport m = runLong.analysed();
  EXPECT_LE(m.waistVerticalAccelerationMax, 25.0);
  EXPECT_LE(m.slideMax, 0.05);
}

// A stop's last steps end a turn where the feet are; what is left of it waits for the next 走れ, as a
// turn given while standing does, and never turns the other way.
TEST(Timeline, ATurnCutShortByAStopIsFinishedByTheNextRun) {
  const Motion r("duration = 12\n0 走れ\n2 右折\n2.001 停止\n6 走れ\n");
  double previous = 0.0;
  for (double t = 2.0; t <= 12.0; t += 0.05) {
    const double heading = r.timeline.stateAt(t).heading;
    EXPECT_LE(heading, previous + 1e-9) << t;  // only ever to the right
    previous = heading;
  }
  EXPECT_GT(r.timeline.stateAt(5.0).heading, -std::numbers::pi / 2 + 0.1);     // standing part-way round
  EXPECT_NEAR(r.timeline.stateAt(12.0).heading, -std::numbers::pi / 2, 1e-4);  // 0.006°
}

TEST(Timeline, RunningSpeedFollowsTheCommandsSmoothly) {
  const Motion r("speed = 12\n0 走れ\n3 加速\n");
  const Timeline& t = r.timeline;
  EXPECT_NEAR(t.stateAt(2.9).speedKmh, 12.0, 1e-3);
  EXPECT_GT(t.stateAt(3.1).speedKmh, 12.0);  // ramping, not jumping
  EXPECT_LT(t.stateAt(3.1).speedKmh, 13.0);
  EXPECT_NEAR(t.stateAt(4.0).speedKmh, 13.0, 1e-3);
  // The distance covered matches the speed once running steadily.
  EXPECT_NEAR(glm::length(t.stateAt(5.0).position - t.stateAt(4.0).position), 13.0 / 3.6, 0.01);
  // Acceleration and jerk stay within their limits.
  double previous = 0.0;
  for (double s = 0.0; s < 5.0; s += 1.0 / kStepsPerSecond) {
    const double a = t.stateAt(s).forwardAcceleration;
    EXPECT_LE(a, kMaxAccelerationMs2 + 1e-9);
    EXPECT_LE(std::abs(a - previous) * kStepsPerSecond, kMaxJerkMs3 + 1e-6) << s;
    previous = a;
  }
}

TEST(Timeline, BonesAndGroundHoldThroughAWholeScript) {
  const Motion r("0 走れ\n1 090右折\n3 跳躍\n6 停止\n");
  const BodyDimensions& b = r.timeline.body();
  for (double s = 0.0; s <= r.timeline.duration(); s += 0.01) {
    const BodyMarkers m = markers(r.timeline.poseAt(s), b);
    EXPECT_GE(lowestFootPoint(m, b), -1e-6) << s;
    for (const SideMarkers* x : {&m.right, &m.left}) {
      EXPECT_NEAR(glm::length(x->p[kKnee] - x->hipJoint), b.thigh, 1e-9) << s;
      EXPECT_NEAR(glm::length(x->ankle - x->p[kKnee]), b.shank, 1e-9) << s;
    }
  }
}

// --- The motion against what people do (docs/motion.md, "Acceptance") -----------------------------

// Every stance of a script: the mean and largest slide, penetration, and that each planned footprint
// is touched (its foot's ball or heel on the ground half-way through it).
void expectPlantedFeet(const Motion& r, const std::string& what, double meanLimit = 0.02, double maxLimit = 0.05) {
  const MotionReport m = r.analysed();
  ASSERT_GE(m.stances.size(), 2u) << what;
  EXPECT_LE(m.slideMean, meanLimit) << what;
  EXPECT_LE(m.slideMax, maxLimit) << what;
  ASSERT_TRUE(m.penetration.has_value());
  EXPECT_LT(*m.penetration, 0.005) << what;
  EXPECT_EQ(m.unplantedStances, 0) << what;
  const BodyDimensions& b = r.timeline.body();
  for (const Footstep& f : r.timeline.footsteps()) {
    const double mid = std::min(0.5 * (f.down + std::min(f.up, r.timeline.duration())), r.timeline.duration());
    const BodyMarkers mk = markers(r.timeline.poseAt(mid), b);
    const SideMarkers& side = f.side == 0 ? mk.right : mk.left;
    EXPECT_LT(std::min(side.p[kHeel].y, side.p[kToe].y) - b.footRadius, 1e-6) << what << ": footprint at " << f.down << " s not touched";
  }
}

TEST(Acceptance, FeetStayPlantedRunningTurningStartingStoppingAndJumping) {
  expectPlantedFeet(Motion("speed = 13\nduration = 6\n0 走れ\n"), "straight running");
  for (int angle : {45, 90, 135, 180})
    expectPlantedFeet(Motion(fmt::format("speed = 13\nduration = 7\n0 走れ\n2 {:03d}右折\n", angle)), fmt::format("a {}° turn", angle));
  expectPlantedFeet(Motion("speed = 16\nduration = 7\n0 走れ\n2 大きく加速\n3 停止\n"), "start and stop from 16 km/h");
  expectPlantedFeet(Motion("0 1.5跳躍\n"), "a standing jump");
}

TEST(Acceptance, TheSkatingRatioOfAScriptWithRunsTurnsAJumpAndAStopIsLow) {
  const MotionReport m = Motion("speed = 13\n0 走れ\n2 右折\n4.5 045左折\n6 停止\n9 跳躍\n").analysed();
  EXPECT_LE(m.skatingRatio, 0.08);
}

TEST(Acceptance, TheWaistBouncesAndSurgesAsARunnersDoes) {
  for (double v : {9.0, 13.0, 16.0, 20.0}) {
    const MotionReport m = Motion(fmt::format("speed = {}\nduration = 7\n0 走れ\n", v)).analysed();
    int steady = 0;
    for (const auto& s : m.strides) {
      if (s.start < 2.5) continue;  // the start is not steady
      ++steady;
      EXPECT_LE(s.maxSpeed / s.meanSpeed - 1.0, 0.20) << v << " km/h";
      EXPECT_LE(1.0 - s.minSpeed / s.meanSpeed, 0.20) << v << " km/h";
    }
    EXPECT_GE(steady, 4) << v;
    // A flight phase at every steady step (a start's first steps have double support, as a walk's).
    for (const auto& s : m.steps)
      if (s.start >= 2.5) {
        EXPECT_GT(s.flightSeconds, 0.0) << v << " km/h, the step at " << s.start << " s";
      }
    ASSERT_TRUE(m.waistFlightMinusStance.has_value());
    if (v == 13.0) {
      EXPECT_GE(*m.waistFlightMinusStance, 0.02);
    }
    EXPECT_GT(*m.waistFlightMinusStance, 0.0) << v;
    EXPECT_GE(m.waistVerticalAccelerationMin, -12.0) << v;
    EXPECT_LE(m.waistVerticalAccelerationMax, 25.0) << v;
  }
}

// Scripts of every kind at speeds across the model's range: a leap soon after the start, a sharp
// turn, a hard speed-up, a leap longer than the legs can launch (clamped), a stop.
TEST(Acceptance, LeapsTurnsAndStopsAtEverySpeedStayWithinWhatLegsAndGravityDo) {
  for (double v : {7.0, 8.5, 11.5, 14.5, 17.5, 20.0}) {
    const Motion r(fmt::format("speed = {}\n0 走れ\n2.3 跳躍\n4 135右折\n6 大きく加速\n7.2 2.2跳躍\n8.5 停止\n", v));
    const MotionReport m = r.analysed();
    EXPECT_GE(m.waistVerticalAccelerationMin, -12.0) << v;
    EXPECT_LE(m.waistVerticalAccelerationMax, 25.0) << v;
    EXPECT_LE(m.slideMean, 0.02) << v;
    EXPECT_LE(m.slideMax, 0.05) << v;
    EXPECT_LE(m.skatingRatio, 0.08) << v;
  }
}

TEST(Acceptance, TheWaistNeverAcceleratesBeyondWhatLegsAndGravityDo) {
  // Running, turning, starting and stopping, and standing jumps as long as the captures' (≤ 1.6 m).
  for (const char* text : {"speed = 13\n0 走れ\n2 180右折\n5 停止\n", "speed = 20\n0 走れ\n3 停止\n", "speed = 7\n0 走れ\n2 090左折\n4 停止\n",
                           "0 0.5跳躍\n", "0 1.0跳躍\n", "0 1.5跳躍\n", "speed = 13\n0 走れ\n2 右折\n4.5 045左折\n6 停止\n9 跳躍\n"}) {
    const MotionReport m = Motion(text).analysed();
    EXPECT_GE(m.waistVerticalAccelerationMin, -12.0) << text;
    EXPECT_LE(m.waistVerticalAccelerationMax, 25.0) << text;
  }
}

TEST(Acceptance, StandingHeelsAreOnTheGround) {
  const Motion r("duration = 2\n1 停止\n");
  const BodyDimensions& b = r.timeline.body();
  for (double s : {0.0, 1.0, 2.0}) {
    const BodyMarkers m = markers(r.timeline.poseAt(s), b);
    for (const SideMarkers* x : {&m.right, &m.left}) {
      EXPECT_LT(x->p[kHeel].y - b.footRadius, 0.01) << s;
      EXPECT_LT(x->p[kToe].y - b.footRadius, 0.01) << s;
    }
  }
}

TEST(Acceptance, TurnsLeanAsFastAsDocumentedAndSmallOnesLess) {
  double lean90 = 0.0, lean20 = 0.0;
  for (int angle : {20, 90}) {
    const Motion r(fmt::format("speed = 13\nduration = 7\n0 走れ\n2 {:03d}左折\n", angle));
    double largest = 0.0, previous = 0.0;
    for (double s = 0.0; s <= r.timeline.duration(); s += 1.0 / kStepsPerSecond) {
      const double lean = r.timeline.stateAt(s).lean;
      largest = std::max(largest, std::abs(lean));
      EXPECT_LE(std::abs(lean - previous) * kStepsPerSecond, kMaxRollDegPerS * std::numbers::pi / 180.0 + 1e-6) << angle << "° at " << s;
      previous = lean;
    }
    (angle == 20 ? lean20 : lean90) = largest;
    // Physics: tan φ = v·ψ̇/g within the lateral acceleration runners manage.
    EXPECT_LE(std::tan(largest), kMaxLateralAccelerationMs2 / kGravity + 1e-6) << angle;
  }
  EXPECT_GT(lean90, 15.0 * std::numbers::pi / 180.0);
  EXPECT_LT(lean20, 0.7 * lean90);
}

TEST(Acceptance, StopsTakeStepsAndEndOnBothFeet) {
  for (double v : {10.0, 13.0, 16.0, 20.0}) {
    const Motion r(fmt::format("speed = {}\n0 走れ\n3 停止\n", v));
    int after = 0;
    for (const Footstep& f : r.timeline.footsteps()) after += f.down > 3.0 ? 1 : 0;
    EXPECT_GE(after, 2) << v << " km/h";
    // Both feet planted at the end, each on its own footprint, and no glide: the last two footprints
    // stay until the end and their feet do not move.
    const auto& steps = r.timeline.footsteps();
    ASSERT_GE(steps.size(), 2u);
    EXPECT_EQ(steps[steps.size() - 1].up, kForever);
    EXPECT_EQ(steps[steps.size() - 2].up, kForever);
    EXPECT_NE(steps[steps.size() - 1].side, steps[steps.size() - 2].side);
    EXPECT_EQ(r.timeline.stateAt(r.timeline.duration()).state, Activity::kStanding);
    const MotionReport m = r.analysed();
    EXPECT_LE(m.slideMax, 0.05) << v;
  }
}

TEST(Acceptance, AJumpOutOfARunLeapsFromOneFootAndRunsOn) {
  for (double v : {10.0, 13.0, 16.0}) {
    const Motion r(fmt::format("speed = {}\nduration = 7\n0 走れ\n3 1.5跳躍\n", v));
    const Timeline& t = r.timeline;
    // Never slower than the run: it runs on without stopping.
    for (double s = 2.5; s <= t.duration(); s += 0.01) EXPECT_NEAR(t.stateAt(s).speedKmh, v, 1e-3) << v << " at " << s;
    // The flight: the longest time both feet are off the ground covers the distance in the air (a
    // frame either side), taking off from one foot and landing on the other.
    const auto& steps = t.footsteps();
    double longest = 0.0;
    int takeOff = -1;
    for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
      if (steps[i].up == kForever) continue;
      // The next touch-down of either foot.
      double next = kForever;
      int landing = -1;
      for (std::size_t j = i + 1; j < steps.size(); ++j)
        if (steps[j].down > steps[i].up && steps[j].down < next) next = steps[j].down, landing = static_cast<int>(j);
      if (landing >= 0 && next - steps[i].up > longest) longest = next - steps[i].up, takeOff = static_cast<int>(i);
    }
    ASSERT_GE(takeOff, 0);
    // (A take-off foot the leg can no longer reach lifts a little before its stance is over.)
    EXPECT_NEAR(longest, 1.5 / (v / 3.6), 0.05) << v;
    const MotionReport m = r.analysed();
    EXPECT_LE(m.slideMean, 0.02) << v;
    EXPECT_LE(m.slideMax, 0.05) << v;
    EXPECT_LE(m.waistVerticalAccelerationMax, 25.0) << v;
    EXPECT_GE(m.waistVerticalAccelerationMin, -12.0) << v;
    EXPECT_EQ(t.stateAt(3.0 + 1.5 / (v / 3.6)).state, Activity::kJumping) << v;
  }
}

TEST(Acceptance, AStartSpeedsUpLeaningForwardWithCadenceRising) {
  const Motion r("speed = 14\nduration = 5\n0 走れ\n");
  double lean = 0.0;
  for (double s = 0.0; s < 1.5; s += 0.01) lean = std::max(lean, r.timeline.poseAt(s).right[kTrunk]);
  EXPECT_GT(lean, 15.0);
  const MotionReport m = r.analysed();
  ASSERT_GE(m.steps.size(), 6u);
  EXPECT_GT(m.steps.front().seconds, m.steps.back().seconds);  // steps quicken as it speeds up
}

}  // namespace
}  // namespace hashire::motion
