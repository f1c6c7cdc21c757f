// Races: a script of `runner NAME:` blocks reads as each runner's own script (the film's settings with
// theirs over them), runners stand in lanes unless told where, and each runs exactly as they would
// alone: a race changes where a runner is, never how they move.

#include "motion/race/race.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "tests/motion/committed_models.h"

namespace hashire::motion {
namespace {

const CommittedModels& models() { return committedModels(); }

Race raceOf(const std::string& text) { return Race(parseScript(text, "race.txt"), models().running, models().jumping); }

constexpr const char* kThree =
    "fps = 30\n"
    "speed = 11\n"
    "runner taro:\n"
    "0 走れ\n"
    "runner hanako:   # a comment after the head\n"
    "speed = 15\n"
    "body_height = 1.6\n"
    "colour = #4080c0\n"
    "0 走れ\n"
    "2 右折\n"
    "runner jiro:\n"
    "start = 3, -4\n"
    "0.5 走れ\n"
    "1.5 跳躍\n"
    "4 停止\n";

TEST(RaceScript, BlocksAreEachRunnersScriptOverTheFilms) {
  const Script s = parseScript(kThree, "race.txt");
  ASSERT_TRUE(s.isRace());
  ASSERT_EQ(s.runners.size(), 3u);
  EXPECT_TRUE(s.events.empty());
  const Script &taro = s.runners[0], &hanako = s.runners[1], &jiro = s.runners[2];
  EXPECT_EQ(taro.runner, "taro");
  EXPECT_EQ(taro.runnerLine, 3);
  EXPECT_EQ(hanako.runner, "hanako");
  EXPECT_EQ(jiro.runnerLine, 11);
  // The film's settings are every runner's; a runner's own override the film's defaults.
  for (const auto& r : s.runners) EXPECT_EQ(r.settings.fps, 30.0);
  EXPECT_EQ(taro.settings.speedKmh, 11.0);
  EXPECT_EQ(hanako.settings.speedKmh, 15.0);
  EXPECT_EQ(hanako.settings.bodyHeight, 1.6);
  ASSERT_TRUE(hanako.settings.colour.has_value());
  EXPECT_NEAR((*hanako.settings.colour)[0], std::pow((0x40 / 255.0 + 0.055) / 1.055, 2.4), 1e-12);  // sRGB → linear
  EXPECT_NEAR((*hanako.settings.colour)[2], std::pow((0xc0 / 255.0 + 0.055) / 1.055, 2.4), 1e-12);
  EXPECT_FALSE(taro.settings.colour.has_value());
  EXPECT_EQ(jiro.settings.speedKmh, 11.0);
  // Each block's commands, timed from its own start.
  ASSERT_EQ(taro.events.size(), 1u);
  ASSERT_EQ(hanako.events.size(), 2u);
  EXPECT_EQ(hanako.events[1].line, 10);
  EXPECT_EQ(jiro.events.front().time, 0.5);
  EXPECT_EQ(jiro.settingLines.at("start"), 12);
  EXPECT_EQ(hanako.settingLines.at("speed"), 6);
  EXPECT_EQ(taro.settingLines.at("speed"), 2);
}

TEST(RaceScript, RunnersStandInLanesUnlessToldWhere) {
  const Script s = parseScript(kThree, "race.txt");
  EXPECT_EQ(s.runners[0].settings.start, (std::array<double, 2>{0.0, 0.0}));
  EXPECT_EQ(s.runners[1].settings.start, (std::array<double, 2>{0.0, 1.22}));  // one lane to the right (+Z)
  EXPECT_EQ(s.runners[2].settings.start, (std::array<double, 2>{3.0, -4.0}));  // their own
  // Lanes run across the film's start heading, from its start.
  const Script turned = parseScript("start = 1, 2\nstart_heading = 90\nlane_width = 2\nrunner a:\n0 走れ\nrunner b:\n0 走れ\n", "race.txt");
  EXPECT_EQ(turned.runners[0].settings.start, (std::array<double, 2>{1.0, 2.0}));
  EXPECT_NEAR(turned.runners[1].settings.start[0], 3.0, 1e-12);  // facing −Z (90° counter-clockwise), the right is +X
  EXPECT_NEAR(turned.runners[1].settings.start[1], 2.0, 1e-12);
}

TEST(RaceScript, AOneRunnerScriptIsReadAsItAlwaysWas) {
  const Script s = parseScript("speed = 12\n0 走れ\n3 停止\n", "one.txt");
  EXPECT_FALSE(s.isRace());
  EXPECT_TRUE(s.runner.empty());
  EXPECT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.settings.start, (std::array<double, 2>{0.0, 0.0}));
  const Race race(s, models().running, models().jumping);
  EXPECT_TRUE(race.solo());
  EXPECT_EQ(race.size(), 1u);
  EXPECT_FALSE(raceColour(race[0], 0).has_value());  // the scene's own suit
}

TEST(RaceScript, ColoursDoNotStartComments) {
  const Script s = parseScript("colour = #102030   # the club's\n0 走れ # go\n", "c.txt");
  ASSERT_TRUE(s.settings.colour.has_value());
  EXPECT_NEAR((*s.settings.colour)[1], std::pow((0x20 / 255.0 + 0.055) / 1.055, 2.4), 1e-12);
  EXPECT_EQ(s.events.front().input, "走れ");
  const Script linear = parseScript("colour = 0.1, 0.2,0.3\n0 走れ\n", "c.txt");
  EXPECT_EQ(*linear.settings.colour, (std::array<double, 3>{0.1, 0.2, 0.3}));
}

TEST(Race, EveryRunnerLastsAsLongAsTheLongest) {
  const Race race = raceOf(kThree);
  ASSERT_EQ(race.size(), 3u);
  for (std::size_t i = 0; i < race.size(); ++i) {
    EXPECT_EQ(race[i].duration(), race.duration()) << race.name(i);
    EXPECT_EQ(race[i].frameCount(), race.frameCount());
  }
  // Without a duration each runner's film would end 3 s after their last command (taro's at 3 s,
  // hanako's at 5 s); the race's ends with the last of them, jiro's 停止 at 4 s.
  EXPECT_EQ(race.duration(), 7.0);
  EXPECT_EQ(race.find("hanako"), &race[1]);
  EXPECT_EQ(race.find("nobody"), nullptr);
  // The suits: the first runner wears the scene's, the others their own or the race's colours in turn.
  EXPECT_FALSE(raceColour(race[0], 0).has_value());
  EXPECT_EQ(raceColour(race[1], 1), race[1].script().settings.colour);
  EXPECT_EQ(raceColour(race[2], 2), kRaceColours[1]);
}

// A runner in a race moves exactly as the same commands alone, moved to where the race puts them.
TEST(Race, ARunnerMovesAsTheSameScriptAloneDoesPlacedAndTurned) {
  const Race race =
      raceOf("runner a:\n0 走れ\n2 右折\n3.5 跳躍\n5 停止\nrunner b:\nstart = 7, -3\nstart_heading = 135\n0 走れ\n2 右折\n3.5 跳躍\n5 停止\n");
  const Timeline alone(parseScript("0 走れ\n2 右折\n3.5 跳躍\n5 停止\n", "alone.txt"), models().running, models().jumping);
  const double h = 135.0 * std::numbers::pi / 180.0;
  const glm::dvec3 offset(7.0, 0.0, -3.0);
  // Heading counter-clockwise seen from above (Y up): +X turns towards −Z.
  const auto place = [&](const glm::dvec3& p) {
    return offset + glm::dvec3(std::cos(h) * p.x + std::sin(h) * p.z, p.y, -std::sin(h) * p.x + std::cos(h) * p.z);
  };
  ASSERT_EQ(race[0].footsteps().size(), alone.footsteps().size());
  ASSERT_EQ(race[1].footsteps().size(), alone.footsteps().size());
  for (double t = 0.0; t <= alone.duration(); t += 0.05) {
    const MotionState s = alone.stateAt(t), a = race[0].stateAt(t), b = race[1].stateAt(t);
    EXPECT_EQ(a.position, s.position) << t;  // at the origin, facing +X: bit for bit
    EXPECT_EQ(a.speedKmh, s.speedKmh) << t;
    EXPECT_NEAR(glm::distance(b.position, place(s.position)), 0.0, 1e-9) << t;
    EXPECT_NEAR(b.heading, s.heading + h, 1e-9) << t;
    EXPECT_NEAR(b.speedKmh, s.speedKmh, 1e-9) << t;
    EXPECT_EQ(b.state, s.state) << t;
    const BodyPose pb = race[1].poseAt(t), ps = alone.poseAt(t);
    EXPECT_NEAR(glm::distance(pb.root, place(ps.root)), 0.0, 1e-9) << t;
    for (int i = 0; i < kAngleCount; ++i) EXPECT_NEAR(pb.right[i], ps.right[i], 1e-9) << t;
  }
  for (std::size_t k = 0; k < alone.footsteps().size(); ++k) {
    EXPECT_NEAR(race[1].footsteps()[k].down, alone.footsteps()[k].down, 1e-9);
    EXPECT_EQ(race[1].footsteps()[k].side, alone.footsteps()[k].side);
  }
}

TEST(Race, ARunnerWhoFinishesEarlyStandsUntilTheEnd) {
  const Race race = raceOf("runner quick:\n0 走れ\n1 停止\nrunner long:\n0 走れ\n6 停止\n");
  const Timeline alone(parseScript("0 走れ\n1 停止\n", "alone.txt"), models().running, models().jumping);
  ASSERT_GT(race.duration(), alone.duration());
  for (double t = 0.0; t <= alone.duration(); t += 0.1) EXPECT_EQ(race[0].stateAt(t).position, alone.stateAt(t).position) << t;
  const glm::dvec3 rest = alone.stateAt(alone.duration()).position;
  for (double t = alone.duration(); t <= race.duration(); t += 0.25) {
    EXPECT_EQ(race[0].stateAt(t).state, Activity::kStanding) << t;
    EXPECT_NEAR(glm::distance(race[0].stateAt(t).position, rest), 0.0, 1e-9) << t;
  }
}

}  // namespace
}  // namespace hashire::motion
