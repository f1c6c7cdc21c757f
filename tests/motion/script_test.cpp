#include "motion/script/script.h"

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire::motion {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseScript(text, "s.txt");
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Script, TimesSettingsAndComments) {
  const Script s = parseScript(
      "\xEF\xBB\xBF# demo\r\nfps = 30\r\nspeed = 12   # km/h\r\n0 走れ\r\n+1.5 大きく加速\r\n\r\n4\t０４５右折\r\nduration = 9\r\n", "d.txt");
  EXPECT_EQ(s.settings.fps, 30.0);
  EXPECT_EQ(s.settings.speedKmh, 12.0);
  EXPECT_EQ(*s.settings.duration, 9.0);
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[1].time, 1.5);
  EXPECT_EQ(s.events[1].line, 5);
  EXPECT_EQ(s.events[2].time, 4.0);
  EXPECT_EQ(s.events[2].input, "０４５右折");
  EXPECT_EQ(canonicalText(s.events[2].commands), "045右折");
}

// As typed with a Japanese input method: full-width digits, plus and point in times and settings,
// ideographic spaces, a full-width ＃ comment and ＝. The command keeps what was written.
TEST(Script, FullWidthTimesSpacesAndCommentsReadAsTheirAsciiForms) {
  const Script s = parseScript("ｆｐｓ　＝　３０\n０　走れ\n＋１．５　停止　＃ 止まる\n２．５\t０４５右折\n", "f.txt");
  EXPECT_EQ(s.settings.fps, 30.0);
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].time, 0.0);
  EXPECT_EQ(s.events[1].time, 1.5);
  EXPECT_EQ(s.events[1].input, "停止");
  EXPECT_EQ(s.events[2].time, 2.5);
  EXPECT_EQ(s.events[2].input, "０４５右折");
  // Columns count what was written.
  EXPECT_EQ(errorOf("０　走れ\n１　ほげほげ\n").rfind("s.txt:2:3: ", 0), 0u) << errorOf("０　走れ\n１　ほげほげ\n");
}

// Old Mac editors end lines with CR alone: each is a line, numbered as such.
TEST(Script, CarriageReturnsAloneEndLines) {
  const Script s = parseScript("fps = 30\r0 走れ\r2 停止\r", "cr.txt");
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[1].line, 3);
  EXPECT_EQ(s.events[1].input, "停止");
  EXPECT_EQ(errorOf("0 走れ\r2 停止\r1 走れ\r"), "s.txt:3:1: time 1 is not after the previous command's 2");
}

TEST(Script, SettingsRememberTheirLines) {
  const Script s = parseScript("# speed below\nfps = 30\n\nspeed = 25\n0 走れ\n", "l.txt");
  EXPECT_EQ(s.settingLines.at("fps"), 2);
  EXPECT_EQ(s.settingLines.at("speed"), 4);
}

TEST(Script, DefaultsAreDocumented) {
  const Script s = parseScript("0 走れ\n", "d.txt");
  EXPECT_EQ(s.settings.fps, 24.0);
  EXPECT_FALSE(s.settings.duration.has_value());
  EXPECT_EQ(s.settings.speedKmh, 10.0);
  EXPECT_EQ(s.settings.bodyHeight, 1.70);
  EXPECT_EQ(s.settings.jumpDistance, 1.0);
  EXPECT_EQ(s.settings.model, "default");
}

TEST(Script, MistakesAreNamedByLineAndColumn) {
  EXPECT_EQ(errorOf("fps = 24\ngravity = 9.8\n"),
            "s.txt:2:1: unknown setting 'gravity' (known: body_height, camera, camera_azimuth, camera_elevation, camera_follow, camera_runner, "
            "camera_target, camera_view_height, colour, duration, fps, jump_distance, lane_width, model, seed, speed, start, start_heading)");
  EXPECT_EQ(errorOf("fps = 24\ncolour = red\n"),
            "s.txt:2:10: colour: expected a linear albedo r, g, b of three numbers from 0 to 1 (0.2, 0.4, 0.8) or an sRGB #RRGGBB (got 'red')");
  EXPECT_EQ(errorOf("fps = 24\n fps = 30\n"), "s.txt:2:2: 'fps' is already set on line 1");
  EXPECT_EQ(errorOf("fps = fast\n"), "s.txt:1:7: fps: expected a number from 1 to 240 frames per second (got 'fast')");
  EXPECT_EQ(errorOf("speed = nan\n"), "s.txt:1:9: speed: expected a number from 1 to 40 km/h (got 'nan')");
  EXPECT_EQ(errorOf("model = cubic\n"), "s.txt:1:9: model: expected default or sine or fourier (got 'cubic')");
  EXPECT_EQ(errorOf("fps =\n"), "s.txt:1:5: 'fps' needs a value");
  EXPECT_EQ(errorOf("0 走れ\n2 停止\n1 走れ\n"), "s.txt:3:1: time 1 is not after the previous command's 2");
  EXPECT_EQ(errorOf("0 走れ\n0 停止\n"), "s.txt:2:1: time 0 is not after the previous command's 0");
  EXPECT_EQ(errorOf("-1 走れ\n"), "s.txt:1:1: time -1 is negative");
  EXPECT_EQ(errorOf("+1 走れ\n"), "s.txt:1:1: a relative time (+…) needs a command before it");
  EXPECT_EQ(errorOf("0 走れ\n+0 停止\n"), "s.txt:2:1: a relative time must be more than 0 (got +0)");
  EXPECT_EQ(errorOf("走れ\n"),
            "s.txt:1:1: expected a time in seconds (2.5) or after the previous command (+1.5), or a setting 'name = value'; found '走れ'");
  EXPECT_EQ(errorOf("3\n"), "s.txt:1:2: a time needs a command after it");
  EXPECT_EQ(errorOf("0 走れ\n  2.5   1000右折\n"),
            "s.txt:2:9: '1000右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 100右折, 000右折 or 100左折?)");
  EXPECT_EQ(errorOf("duration = 5\n0 走れ\n6 停止\n"), "s.txt:3:1: command at 6 s is after the end of the script (duration = 5)");
  EXPECT_EQ(errorOf("0 走れ\n1 \xff停止\n"), "s.txt:2:3: invalid UTF-8 (byte 0xFF)");
  EXPECT_EQ(errorOf("9999 走れ\n"), "s.txt:1:1: time 9999 is beyond the longest script (3600 s)");
  EXPECT_EQ(errorOf(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)), "s.txt: not a text file (it has NUL bytes): a script is UTF-8 text");
  // No command at all: named at the end of the file, where one is missing.
  const std::string none = ": the script has no commands: give at least one, as a time and a command (0 走れ, or 0 停止 to stand)";
  EXPECT_EQ(errorOf(""), "s.txt:1:1" + none);
  EXPECT_EQ(errorOf("# only a comment\n\n"), "s.txt:3:1" + none);
  EXPECT_EQ(errorOf("fps = 30\nduration = 4"), "s.txt:2:1" + none);
}

}  // namespace
}  // namespace hashire::motion
