#pragma once
// The canonical commands every input is reduced to: the paper's seven (run, stop, turn, speed change,
// jump) plus an absolute speed (natural language: "run at 15 km/h").

#include <string>
#include <vector>

namespace hashire::motion {

enum class CommandKind { kRun, kStop, kTurn, kSpeed, kSetSpeed, kJump };

struct Command {
  CommandKind kind = CommandKind::kRun;
  double degrees = 0.0;    // kTurn: positive = left, negative = right
  double deltaKmh = 0.0;   // kSpeed
  double speedKmh = 0.0;   // kSetSpeed
  double distanceM = 0.0;  // kJump; 0 = the script's default distance
  bool operator==(const Command&) const = default;
};

// The JSON name of a kind: run, stop, turn, speed, set_speed, jump.
const char* kindName(CommandKind kind);

// The command written in the paper's notation where it has one (走れ, 045右折, 大きく加速, 1.5跳躍),
// or in hashire's extension otherwise (時速15キロ for an absolute speed).
std::string canonicalText(const Command& c);

std::string canonicalText(const std::vector<Command>& commands);  // joined by "、"

}  // namespace hashire::motion
