// The live session: commands entered at times t1…tn on a clock the test drives; what was seen is
// what the recording renders.

#include "sequence/live/live_session.h"

#include <gtest/gtest.h>

#include "base/user_error.h"
#include "motion/script/script.h"
#include "sequence/frame_scene.h"
#include "sequence/model_loading.h"

namespace hashire::sequence {
namespace {

struct Clock {
  double wall = 100.0;  // any start: the session counts from its own construction
};

LiveSession session(Clock& clock, const std::string& base = "") {
  motion::Script script = base.empty() ? motion::Script{} : motion::parseScript(base, "base.txt");
  return LiveSession(std::move(script), loadRunningModel(kDefaultModelDir, "default"), loadJumpingModel(kDefaultModelDir),
                     [&clock] { return clock.wall; });
}

// The capsules of every frame at `fps` up to `until`, from both timelines, must be the same numbers.
void expectSameMotion(const motion::Timeline& live, const motion::Timeline& film, double fps, double until) {
  const FrameCamera liveCamera(live, 16.0 / 9.0), filmCamera(film, 16.0 / 9.0);
  int frames = 0;
  for (int f = 0; f / fps <= until; ++f, ++frames) {
    const SceneDescription a = frameScene(live, liveCamera, f / fps), b = frameScene(film, filmCamera, f / fps);
    ASSERT_EQ(a.capsules.size(), b.capsules.size());
    for (std::size_t i = 0; i < a.capsules.size(); ++i) {
      ASSERT_EQ(a.capsules[i].a, b.capsules[i].a) << "frame " << f << ", capsule " << a.capsules[i].name;
      ASSERT_EQ(a.capsules[i].b, b.capsules[i].b) << "frame " << f << ", capsule " << a.capsules[i].name;
    }
    ASSERT_EQ(a.camera.target, b.camera.target) << "frame " << f;
  }
  EXPECT_GT(frames, 100);
}

TEST(LiveSession, TheRecordingRendersTheMotionThatWasSeen) {
  Clock clock;
  LiveSession live = session(clock);
  // Typed at uneven moments, paper forms and natural language, a jump and turns among them.
  const std::vector<std::pair<double, const char*>> typed = {{0.37, "走れ"},          {2.05, "大きく加速"},   {3.61, "turn slightly left"},
                                                             {5.2, "跳躍"},           {7.93, "右に曲がって"}, {9.4, "jump 120 cm"},
                                                             {11.0, "そっと止まって"}};
  std::vector<double> times;
  for (const auto& [at, text] : typed) {
    clock.wall = 100.0 + at;
    times.push_back(live.submit(text).time);
    EXPECT_NEAR(times.back(), at, 1e-9);
  }
  clock.wall = 100.0 + 16.0;  // watched for a while after
  const auto seen = live.timeline();
  const motion::Script recorded = motion::parseScript(live.recording(), "session.txt");
  ASSERT_EQ(recorded.events.size(), typed.size());
  for (std::size_t i = 0; i < typed.size(); ++i) EXPECT_EQ(recorded.events[i].time, times[i]);  // exactly: times print round-trip
  EXPECT_NEAR(*recorded.settings.duration, 16.0, 1e-9);
  const motion::Timeline film(recorded, loadRunningModel(kDefaultModelDir, "default"), loadJumpingModel(kDefaultModelDir));
  // Every frame of the film, but the last second (where the film's end cuts what the live timeline
  // ran on into), is the live timeline's, to the last bit.
  expectSameMotion(*seen, film, recorded.settings.fps, 15.0);
}

TEST(LiveSession, AScriptPlaysFirstAndTheSessionGoesOnAfterIt) {
  Clock clock;
  LiveSession live = session(clock, "fps = 30\nspeed = 12\n0 走れ\n2 右折\n");
  clock.wall += 4.0;
  live.submit("停止");
  clock.wall += 5.0;
  const std::string text = live.recording();
  const motion::Script recorded = motion::parseScript(text, "session.txt");
  EXPECT_EQ(recorded.settings.fps, 30.0);
  EXPECT_EQ(recorded.settings.speedKmh, 12.0);
  ASSERT_EQ(recorded.events.size(), 3u);
  EXPECT_EQ(recorded.events[2].input, "停止");
  EXPECT_EQ(recorded.events[2].time, 4.0);
  const motion::Timeline film(recorded, loadRunningModel(kDefaultModelDir, "default"), loadJumpingModel(kDefaultModelDir));
  expectSameMotion(*live.timeline(), film, 30.0, 8.0);
  // Restart forgets what was typed, not the script.
  live.restart();
  EXPECT_EQ(live.now(), 0.0);
  EXPECT_EQ(live.status().commands, 2u);
}

TEST(LiveSession, ACommandTypedDuringTheStartingScriptTakesEffectThen) {
  Clock clock;
  LiveSession live = session(clock, "0 走れ\n6 右折\n9 跳躍\n");
  clock.wall += 2.0;
  const LiveEntry entered = live.submit("停止");
  EXPECT_NEAR(entered.time, 2.0, 1e-9);  // now, not after the script's last command
  EXPECT_EQ(entered.canonical, "停止");
  // What has come so far, in the history and the recording: the script's later commands were not seen.
  ASSERT_EQ(live.recent(20).size(), 2u);
  EXPECT_EQ(live.recent(20)[1].input, "停止");
  EXPECT_EQ(live.status().lastInput, "停止");
  EXPECT_EQ(live.status().typed, 1u);
  motion::Script recorded = motion::parseScript(live.recording(), "session.txt");
  ASSERT_EQ(recorded.events.size(), 2u);
  EXPECT_EQ(recorded.events[1].input, "停止");
  EXPECT_NEAR(*recorded.settings.duration, 2.0, 1e-9);
  // Once they have come, they are there too, in time order.
  clock.wall += 8.0;
  recorded = motion::parseScript(live.recording(), "session.txt");
  ASSERT_EQ(recorded.events.size(), 4u);
  EXPECT_EQ(recorded.events[2].input, "右折");
  EXPECT_EQ(live.status().lastInput, "跳躍");
  EXPECT_EQ(live.recent(2)[0].input, "右折");
  // Restart gives back the script's commands, all of them, and not the one typed among them.
  live.restart();
  clock.wall += 10.0;
  recorded = motion::parseScript(live.recording(), "session.txt");
  ASSERT_EQ(recorded.events.size(), 3u);
  EXPECT_EQ(recorded.events[1].input, "右折");
  EXPECT_EQ(recorded.events[2].input, "跳躍");
  EXPECT_EQ(live.status().typed, 0u);
}

TEST(LiveSession, EveryRecordingIsAScriptThatRenders) {
  Clock clock;
  LiveSession idle = session(clock);
  clock.wall += 3.0;
  EXPECT_NO_THROW(motion::parseScript(idle.recording(), "idle.txt"));  // nothing typed: a figure standing
  // Past the hour (a script's longest) at four times the speed: the clock stops at the hour, and the
  // recording ends there.
  LiveSession longer = session(clock);
  longer.submit("走れ");
  longer.setSpeedFactor(4.0);
  clock.wall += 1000.0;
  EXPECT_EQ(longer.now(), kMaxLiveSessionSeconds);
  const motion::Script recorded = motion::parseScript(longer.recording(), "long.txt");
  EXPECT_EQ(*recorded.settings.duration, kMaxLiveSessionSeconds);
  // A script ending just before the hour leaves no room: refused, not recorded past it.
  Clock edge;
  LiveSession late = session(edge, "0 走れ\n3599.999 停止\n");
  edge.wall += 3600.0;
  EXPECT_NO_THROW(late.submit("加速"));          // at the hour itself: the last moment a script may have
  EXPECT_THROW(late.submit("加速"), UserError);  // a millisecond after it
  EXPECT_NO_THROW(motion::parseScript(late.recording(), "late.txt"));
}

TEST(LiveSession, PauseSlowMotionAndCommandsTypedWhilePaused) {
  Clock clock;
  LiveSession live = session(clock);
  clock.wall += 1.0;
  live.pause();
  clock.wall += 10.0;
  EXPECT_EQ(live.now(), 1.0);  // the clock stands still
  EXPECT_EQ(live.submit("走れ").time, 1.0);
  EXPECT_EQ(live.submit("跳躍").time, 1.001);  // still paused: a millisecond later, as a script's times must increase
  live.resume();
  live.setSpeedFactor(0.25);
  clock.wall += 4.0;
  EXPECT_DOUBLE_EQ(live.now(), 2.0);  // 4 s of wall clock at a quarter speed
  EXPECT_NO_THROW(motion::parseScript(live.recording(), "session.txt"));
  EXPECT_THROW(live.setSpeedFactor(0.0), UserError);
  EXPECT_THROW(live.setSpeedFactor(10.0), UserError);
}

TEST(LiveSession, RefusedInputChangesNothing) {
  Clock clock;
  LiveSession live = session(clock);
  const auto errorOf = [&](const std::string& text) {
    try {
      live.submit(text);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(errorOf(""), "command: empty command");
  EXPECT_EQ(errorOf("fly"), "command: unknown command 'fly' (did you mean run, jog or stop?)");
  EXPECT_EQ(errorOf("run # fast"), "command: a command is one line of text, without control characters, # or =");
  EXPECT_EQ(errorOf("speed = 12"), "command: a command is one line of text, without control characters, # or =");
  EXPECT_EQ(errorOf("run\nstop"), "command: a command is one line of text, without control characters, # or =");
  EXPECT_EQ(errorOf(std::string(501, 'a')), "command: longer than 500 bytes (got 501)");
  EXPECT_EQ(errorOf("\xEF\xBB\xBF走れ\n"), "(no error)");  // a pasted line's BOM and ending go
  EXPECT_EQ(live.recent(1).front().input, "走れ");
  live.restart();
  EXPECT_NE(errorOf("\xff走れ").find("invalid UTF-8"), std::string::npos);
  EXPECT_EQ(live.status().commands, 0u);
  EXPECT_EQ(live.recent(5).size(), 0u);
}

}  // namespace
}  // namespace hashire::sequence
