// The paper's command table exactly, hashire's strictness where the paper's rule would misread, and
// input as people type it.

#include <gtest/gtest.h>

#include "base/user_error.h"
#include "motion/commands/command_parser.h"

namespace hashire::motion {
namespace {

std::string parsed(const std::string& input) { return canonicalText(parseCommandText(input)); }

std::string errorOf(const std::string& input) {
  try {
    parseCommandText(input, SourceLocation{"s.txt", 3, 7, {}});
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PaperCommands, TheSevenTwoCharacterCommands) {
  const auto c = [](const std::string& s) { return parseCommandText(s).at(0); };
  EXPECT_EQ(c("走れ").kind, CommandKind::kRun);
  EXPECT_EQ(c("停止").kind, CommandKind::kStop);
  EXPECT_EQ(c("右折").degrees, -90.0);
  EXPECT_EQ(c("左折").degrees, 90.0);
  EXPECT_EQ(c("加速").deltaKmh, 1.0);
  EXPECT_EQ(c("減速").deltaKmh, -1.0);
  EXPECT_EQ(c("跳躍").kind, CommandKind::kJump);
  EXPECT_EQ(c("跳躍").distanceM, 0.0);  // the script's default distance
}

TEST(PaperCommands, SubcommandsAsInTheTable) {
  EXPECT_EQ(parseCommandText("大きく加速").at(0).deltaKmh, 3.0);
  EXPECT_EQ(parseCommandText("小さく加速").at(0).deltaKmh, 0.5);
  EXPECT_EQ(parseCommandText("大きく減速").at(0).deltaKmh, -3.0);
  EXPECT_EQ(parseCommandText("小さく減速").at(0).deltaKmh, -0.5);
  EXPECT_EQ(parseCommandText("045右折").at(0).degrees, -45.0);
  EXPECT_EQ(parseCommandText("000左折").at(0).degrees, 0.0);
  EXPECT_EQ(canonicalText(parseCommandText("000右折")), "000右折");  // a right turn of nothing is still one
  EXPECT_EQ(canonicalText(parseCommandText("000左折")), "000左折");
  EXPECT_EQ(parseCommandText("999左折").at(0).degrees, 999.0);  // more than one turn
  EXPECT_EQ(parseCommandText("1.5跳躍").at(0).distanceM, 1.5);  // hashire's extension
  EXPECT_EQ(parseCommandText(".75跳躍").at(0).distanceM, 0.75);
}

TEST(PaperCommands, CanonicalTextRoundTrips) {
  for (const char* s : {"走れ", "停止", "右折", "左折", "加速", "減速", "跳躍", "大きく加速", "小さく減速", "045右折", "180左折", "1.5跳躍"})
    EXPECT_EQ(parsed(s), s);
}

TEST(PaperCommands, InputAsPeopleTypeIt) {
  EXPECT_EQ(parsed("０４５右折"), "045右折");     // full-width digits
  EXPECT_EQ(parsed("\xEF\xBB\xBF走れ"), "走れ");  // byte order mark
  EXPECT_EQ(parsed("  走れ\r\n"), "走れ");        // spaces and CRLF
  EXPECT_EQ(parsed("\u3000停止\u3000"), "停止");  // ideographic spaces
  EXPECT_EQ(parsed("１．５跳躍"), "1.5跳躍");
  // What cannot be seen is not read: a zero-width space pasted from a web page, a soft hyphen, U+0085.
  EXPECT_EQ(parsed("走れ\u200B"), "走れ");
  EXPECT_EQ(parsed("停\u00AD止"), "停止");
  EXPECT_EQ(parsed("\u0085走れ"), "走れ");
}

TEST(PaperCommands, StrictWhereThePapersRuleWouldMisread) {
  EXPECT_EQ(errorOf("1000右折"),
            "s.txt:3:7: '1000右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 100右折, 000右折 or 100左折?)");
  EXPECT_EQ(errorOf("45右折"),
            "s.txt:3:7: '45右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 045右折, 045左折 or 右折?)");
  EXPECT_EQ(errorOf("大きく右折"), "s.txt:3:7: '大きく右折': 大きく goes with 加速 or 減速 (did you mean 大きく加速, 大きく減速 or 右折?)");
  EXPECT_EQ(errorOf("045加速"), "s.txt:3:7: '045加速': an angle goes with 右折 or 左折, not 加速 (did you mean 045右折, 045左折 or 加速?)");
  EXPECT_EQ(errorOf("1.5加速"), "s.txt:3:7: '1.5加速': 加速 takes no subcommand here (did you mean 1.5跳躍, 加速 or 大きく加速?)");
  EXPECT_EQ(errorOf("9.9.跳躍"),
            "s.txt:3:7: '9.9.跳躍': the distance before 跳躍 must be a number of metres, e.g. 1.5 (did you mean "
            "1.5跳躍, 跳躍 or 走れ?)");
}

TEST(PaperCommands, InvalidUtf8NamesTheByte) {
  EXPECT_EQ(errorOf("走\xff\xfeれ"), "s.txt:3:4: invalid UTF-8 (byte 0xFF)");
  EXPECT_EQ(errorOf(""), "s.txt:3:7: empty command");
}

}  // namespace
}  // namespace hashire::motion
