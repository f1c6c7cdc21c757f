// A timeline resumed from an earlier one's checkpoint (what the live session builds at every command)
// is bit for bit the timeline built from the start: every simulation step, footstep, jump, leap and
// warning, and the pose at every step, root drop and ballistic flights included. Checked on scripts
// made up from a seed (every kind of command, at times that land in jumps, stops and turns), with a
// command inserted at a random moment as the live box inserts one, chained as a session goes on,
// cut back as a restart cuts it, and lengthened as the live horizon is.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "motion/timeline/timeline.h"
#include "tests/motion/committed_models.h"

namespace hashire::motion {
namespace {

const CommittedModels& models() { return committedModels(); }

struct TimedCommand {
  double time = 0.0;
  std::string text;
};

// Commands of every kind the timeline treats differently, paper form and natural language.
const std::vector<std::string>& commandPool() {
  static const std::vector<std::string> pool = {"走れ", "走れ",       "停止",       "右折", "左折",    "045右折",        "135左折", "加速",
                                                "減速", "大きく加速", "小さく減速", "跳躍", "1.5跳躍", "そっと止まって", "sprint",  "turn left",
                                                "jog",  "jump",       "stop",       "走れ", "030左折", "大きく減速",     "2.0跳躍", "run"};
  return pool;
}

std::vector<TimedCommand> madeUpCommands(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> gap(0.2, 3.5);
  std::uniform_int_distribution<std::size_t> pick(0, commandPool().size() - 1);
  std::vector<TimedCommand> out{{0.0, "走れ"}};
  double t = 0.0;
  for (int i = 1; i < count; ++i) {
    t += std::round(gap(rng) * 1000.0) / 1000.0;  // a script's times, to the millisecond
    out.push_back({t, commandPool()[pick(rng)]});
  }
  return out;
}

Script scriptOf(const std::vector<TimedCommand>& commands, std::optional<double> duration) {
  std::string text = "speed = 12\n";
  if (duration) text += fmt::format("duration = {}\n", *duration);
  for (const TimedCommand& c : commands) text += fmt::format("{} {}\n", c.time, c.text);
  return parseScript(text, "made-up.txt");
}

// The commands with one more at `time` (after any at that moment), as the live box enters one.
std::vector<TimedCommand> withInserted(std::vector<TimedCommand> commands, TimedCommand added) {
  auto at = std::upper_bound(commands.begin(), commands.end(), added.time, [](double t, const TimedCommand& c) { return t < c.time; });
  if (at != commands.begin() && added.time < std::prev(at)->time + 0.001) added.time = std::prev(at)->time + 0.001;
  commands.insert(at, added);
  return commands;
}

#define EXPECT_SAME(a, b, field) EXPECT_TRUE((a).field == (b).field) << #field << " at " << where

void expectSameState(const MotionState& a, const MotionState& b, const std::string& where) {
  EXPECT_SAME(a, b, time);
  EXPECT_SAME(a, b, state);
  EXPECT_SAME(a, b, speedKmh);
  EXPECT_SAME(a, b, runWeight);
  EXPECT_SAME(a, b, phase);
  EXPECT_SAME(a, b, stepping);
  EXPECT_SAME(a, b, heading);
  EXPECT_SAME(a, b, yawRate);
  EXPECT_SAME(a, b, lean);
  EXPECT_SAME(a, b, forwardAcceleration);
  EXPECT_SAME(a, b, position);
  EXPECT_SAME(a, b, jump);
  EXPECT_SAME(a, b, leap);
  EXPECT_SAME(a, b, event);
}

void expectSamePose(const BodyPose& a, const BodyPose& b, const std::string& where) {
  EXPECT_SAME(a, b, right);
  EXPECT_SAME(a, b, left);
  EXPECT_SAME(a, b, root);
  EXPECT_SAME(a, b, heading);
  EXPECT_SAME(a, b, lean);
  ASSERT_EQ(a.legs.has_value(), b.legs.has_value()) << where;
  if (!a.legs) return;
  for (int side = 0; side < 2; ++side) {
    const LegPose &p = (*a.legs)[side], &q = (*b.legs)[side];
    EXPECT_SAME(p, q, knee);
    EXPECT_SAME(p, q, ankle);
    EXPECT_SAME(p, q, kneeAxis);
    EXPECT_SAME(p, q, footForward);
    EXPECT_SAME(p, q, footUp);
  }
}

// Everything a timeline shows, compared exactly; the poses at every simulation step and between.
void expectSameTimeline(const Timeline& resumed, const Timeline& fresh) {
  ASSERT_EQ(resumed.duration(), fresh.duration());
  ASSERT_EQ(resumed.footsteps().size(), fresh.footsteps().size());
  for (std::size_t i = 0; i < fresh.footsteps().size(); ++i) {
    const Footstep &a = resumed.footsteps()[i], &b = fresh.footsteps()[i];
    const std::string where = fmt::format("footstep {}", i);
    EXPECT_SAME(a, b, side);
    EXPECT_SAME(a, b, down);
    EXPECT_SAME(a, b, up);
    EXPECT_SAME(a, b, print.ground);
    EXPECT_SAME(a, b, print.yaw);
    EXPECT_SAME(a, b, landCorrection);
    EXPECT_SAME(a, b, liftCorrection);
    EXPECT_SAME(a, b, liftPitchCorrection);
  }
  ASSERT_EQ(resumed.jumps().size(), fresh.jumps().size());
  for (std::size_t i = 0; i < fresh.jumps().size(); ++i) {
    const std::string where = fmt::format("jump {}", i);
    EXPECT_SAME(resumed.jumps()[i], fresh.jumps()[i], start);
    EXPECT_SAME(resumed.jumps()[i], fresh.jumps()[i], distance);
    EXPECT_SAME(resumed.jumps()[i], fresh.jumps()[i], from);
  }
  ASSERT_EQ(resumed.leaps().size(), fresh.leaps().size());
  for (std::size_t i = 0; i < fresh.leaps().size(); ++i) {
    const std::string where = fmt::format("leap {}", i);
    EXPECT_SAME(resumed.leaps()[i], fresh.leaps()[i], takeOff);
    EXPECT_SAME(resumed.leaps()[i], fresh.leaps()[i], flight);
    EXPECT_SAME(resumed.leaps()[i], fresh.leaps()[i], contact);
    EXPECT_SAME(resumed.leaps()[i], fresh.leaps()[i], landingRise);
  }
  ASSERT_EQ(resumed.warnings().size(), fresh.warnings().size());
  for (std::size_t i = 0; i < fresh.warnings().size(); ++i) {
    EXPECT_EQ(resumed.warnings()[i].line, fresh.warnings()[i].line);
    EXPECT_EQ(resumed.warnings()[i].message, fresh.warnings()[i].message);
  }
  const int steps = static_cast<int>(std::lround(fresh.duration() * kStepsPerSecond));
  for (int k = 0; k <= steps; ++k) {
    for (double at : {k / kStepsPerSecond, (k + 0.37) / kStepsPerSecond}) {
      const std::string where = fmt::format("t = {} s", at);
      expectSameState(resumed.stateAt(at), fresh.stateAt(at), where);
      expectSamePose(resumed.poseAt(at), fresh.poseAt(at), where);
    }
    if (::testing::Test::HasFailure()) return;  // one instant says enough
  }
}

// `later`'s timeline resumed from `earlier`'s, checked against `later`'s built from the start.
Timeline resumedAndChecked(const Script& earlier, const Script& later) {
  const Timeline first(earlier, models().running, models().jumping);
  Timeline resumed(first, later);
  expectSameTimeline(resumed, Timeline(later, models().running, models().jumping));
  return resumed;
}

class TimelineResume : public ::testing::TestWithParam<unsigned> {};

// As the live box does it: a command entered at a moment the timeline already reaches past, with the
// timeline's end moved on.
TEST_P(TimelineResume, ACommandInsertedLaterGivesTheTimelineBuiltFromTheStart) {
  std::mt19937 rng(GetParam());
  const std::vector<TimedCommand> commands = madeUpCommands(rng, 9);
  const double end = commands.back().time + 6.0;
  const Timeline earlier(scriptOf(commands, end), models().running, models().jumping);
  std::uniform_real_distribution<double> when(0.5, end - 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, commandPool().size() - 1);
  const TimedCommand added{std::round(when(rng) * 1000.0) / 1000.0, commandPool()[pick(rng)]};
  const Script later = scriptOf(withInserted(commands, added), end + 4.0);
  const Timeline resumed(earlier, later);
  const Timeline fresh(later, models().running, models().jumping);
  SCOPED_TRACE(fmt::format("seed {}: {} at {} s", GetParam(), added.text, added.time));
  // It did resume, from the last checkpoint whose steps before it had not taken the new command (a
  // command is taken at the first step at or after its time: so up to a step after it).
  EXPECT_LE(resumed.resumedFrom(), added.time + 1.0 / kStepsPerSecond);
  EXPECT_GT(resumed.resumedFrom(), added.time - 1.0 - 1.5 / kStepsPerSecond);
  expectSameTimeline(resumed, fresh);
}

// A film's script (no duration: it ends when the motion settles) with its last commands replaced.
TEST_P(TimelineResume, AnOpenEndedScriptWithDifferentLastCommands) {
  std::mt19937 rng(GetParam() + 1000);
  std::vector<TimedCommand> commands = madeUpCommands(rng, 8);
  const Timeline earlier(scriptOf(commands, std::nullopt), models().running, models().jumping);
  commands.resize(5);
  commands.push_back({commands.back().time + 1.25, "跳躍"});
  commands.push_back({commands.back().time + 2.5, "停止"});
  const Script later = scriptOf(commands, std::nullopt);
  const Timeline resumed(earlier, later);
  expectSameTimeline(resumed, Timeline(later, models().running, models().jumping));
  EXPECT_GT(resumed.resumedFrom(), commands[4].time - 1.0 - 1.5 / kStepsPerSecond);
}

INSTANTIATE_TEST_SUITE_P(MadeUpScripts, TimelineResume, ::testing::Range(1u, 17u));

// A session: each command resumes the timeline the one before it built.
TEST(TimelineResumeChain, EachCommandResumesThePreviousTimeline) {
  std::mt19937 rng(77);
  std::vector<TimedCommand> commands{{0.0, "走れ"}};
  Timeline current(scriptOf(commands, 12.0), models().running, models().jumping);
  std::uniform_real_distribution<double> gap(0.3, 2.0);
  std::uniform_int_distribution<std::size_t> pick(0, commandPool().size() - 1);
  for (int i = 0; i < 8; ++i) {
    commands.push_back({std::round((commands.back().time + gap(rng)) * 1000.0) / 1000.0, commandPool()[pick(rng)]});
    const Script script = scriptOf(commands, commands.back().time + 10.0);
    Timeline next(current, script);
    EXPECT_GT(next.resumedFrom(), commands.back().time - 1.0 - 1.5 / kStepsPerSecond) << i;
    current = std::move(next);
  }
  expectSameTimeline(current, Timeline(current.script(), models().running, models().jumping));
}

// Lengthened (the live horizon moving on): the same commands, further.
TEST(TimelineResumeChain, ALongerDurationResumesNearTheOldEnd) {
  const std::vector<TimedCommand> commands{{0.0, "走れ"}, {2.0, "045右折"}, {5.5, "跳躍"}, {9.0, "停止"}};
  const Timeline resumed = resumedAndChecked(scriptOf(commands, 20.0), scriptOf(commands, 45.0));
  EXPECT_GE(resumed.resumedFrom(), 19.0);
}

// Cut back (a restart keeps the starting script only) and shortened: still exactly the fresh one.
TEST(TimelineResumeChain, FewerCommandsAndAShorterDuration) {
  const std::vector<TimedCommand> commands{{0.0, "走れ"}, {3.0, "右折"}, {6.0, "大きく加速"}, {8.5, "跳躍"}};
  const Timeline resumed = resumedAndChecked(scriptOf(commands, 30.0), scriptOf({commands.begin(), commands.begin() + 2}, 10.0));
  EXPECT_GE(resumed.resumedFrom(), 5.0);
  EXPECT_LE(resumed.resumedFrom(), 6.0);
}

// The feet planted at the checkpoint are finished by lift-off: the earlier timeline lifted them
// (it ran on), the new one never does (it stays standing).
TEST(TimelineResumeChain, FeetPlantedAtTheCheckpointThatNeverLift) {
  const std::vector<TimedCommand> commands{{0.0, "走れ"}, {2.0, "停止"}, {8.0, "走れ"}, {9.0, "右折"}};
  const Timeline resumed = resumedAndChecked(scriptOf(commands, 14.0), scriptOf({commands.begin(), commands.begin() + 2}, 14.0));
  EXPECT_GE(resumed.resumedFrom(), 7.0);
  ASSERT_FALSE(resumed.footsteps().empty());
  EXPECT_EQ(resumed.footsteps().back().up, kForever);
}

// Other settings shape every step: such a script is simulated from the start.
TEST(TimelineResumeChain, DifferentSettingsStartFromZero) {
  const std::vector<TimedCommand> commands{{0.0, "走れ"}, {3.0, "右折"}, {6.0, "停止"}};
  Script later = scriptOf(commands, 10.0);
  later.settings.bodyHeight = 1.55;
  EXPECT_EQ(resumedAndChecked(scriptOf(commands, 10.0), later).resumedFrom(), 0.0);
}

}  // namespace
}  // namespace hashire::motion
