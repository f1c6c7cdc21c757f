#include "motion/commands/command.h"

#include <cmath>

#include <fmt/format.h>

namespace hashire::motion {

const char* kindName(CommandKind kind) {
  switch (kind) {
    case CommandKind::kRun: return "run";
    case CommandKind::kStop: return "stop";
    case CommandKind::kTurn: return "turn";
    case CommandKind::kSpeed: return "speed";
    case CommandKind::kSetSpeed: return "set_speed";
    case CommandKind::kJump: return "jump";
  }
  return "?";
}

const char* mannerName(Manner manner) {
  switch (manner) {
    case Manner::kPlain: return "plain";
    case Manner::kGentle: return "gentle";
    case Manner::kForceful: return "forceful";
  }
  return "?";
}

namespace {
// Shortest decimal text of a value: 15, 0.5, 1.25.
std::string number(double x) {
  std::string s = fmt::format("{:.3f}", x);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

std::string canonicalText(const Command& c) {
  switch (c.kind) {
    case CommandKind::kRun: return "走れ";
    case CommandKind::kStop: return c.manner == Manner::kGentle ? "ゆっくり停止" : c.manner == Manner::kForceful ? "急停止" : "停止";
    case CommandKind::kTurn: {
      const char* word = std::signbit(c.degrees) ? "右折" : "左折";  // a right turn of 0° is −0
      // (000右折 stays 000右折)
      const double deg = std::abs(c.degrees);
      if (deg == 90.0) return word;
      return fmt::format("{:03d}{}", static_cast<int>(std::lround(deg)), word);
    }
    case CommandKind::kSpeed: {
      const char* word = c.deltaKmh >= 0 ? "加速" : "減速";
      const double d = std::abs(c.deltaKmh);
      if (d == 1.0) return word;
      if (d == 3.0) return std::string("大きく") + word;
      if (d == 0.5) return std::string("小さく") + word;
      return fmt::format("{}km/h{}", number(d), word);  // beyond the paper's table
    }
    case CommandKind::kSetSpeed: return fmt::format("時速{}キロ", number(c.speedKmh));
    case CommandKind::kJump: {
      if (c.manner == Manner::kGentle) return "軽く跳躍";
      if (c.manner == Manner::kForceful) return "全力で跳躍";
      if (c.distanceM <= 0) return "跳躍";
      // In three characters where they suffice, as the paper's subcommands are (2.0, 1.5, .75);
      // paper_commands.cpp reads any decimal number of metres before 跳躍 (2.25跳躍, 10跳躍).
      if (const std::string one = fmt::format("{:.1f}", c.distanceM); one.size() == 3 && std::stod(one) == c.distanceM) return one + "跳躍";
      if (const std::string two = fmt::format("{:.2f}", c.distanceM); c.distanceM < 1 && std::stod(two) == c.distanceM) return two.substr(1) + "跳躍";
      return fmt::format("{}跳躍", c.distanceM);  // the shortest text that reads back as this distance
    }
  }
  return "?";
}

std::string canonicalText(const std::vector<Command>& commands) {
  std::string s;
  for (const auto& c : commands) s += (s.empty() ? "" : "、") + canonicalText(c);
  return s;
}

}  // namespace hashire::motion
