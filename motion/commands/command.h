#pragma once
// The canonical commands every input is reduced to: the paper's seven (run, stop, turn, speed change,
// jump) plus an absolute speed (natural language: "run at 15 km/h").

#include <string>
#include <vector>

namespace hashire::motion {

enum class CommandKind { kRun, kStop, kTurn, kSpeed, kSetSpeed, kJump };

// How a stop or a jump is done (natural language's adverbs: そっと止まって, 思い切り跳べ).
//  - stop: kGentle brakes at half the usual rate; kForceful (急に, suddenly) is the usual stop, which
//    already brakes as hard as the captures do.
//  - jump: kGentle is the shortest jump the model allows at that moment, kForceful the longest
//    (standing: the jumping model's valid range; out of a run: what a leap at that speed can fly).
enum class Manner { kPlain, kGentle, kForceful };

struct Command {
  CommandKind kind = CommandKind::kRun;
  double degrees = 0.0;            // kTurn: positive = left, negative = right
  double deltaKmh = 0.0;           // kSpeed
  double speedKmh = 0.0;           // kSetSpeed
  double distanceM = 0.0;          // kJump; 0 = the script's default distance (or the manner's)
  Manner manner = Manner::kPlain;  // kStop, kJump
  bool operator==(const Command&) const = default;
};

// The longest jump a command may ask for; the models' valid ranges are far shorter (they clamp, warning).
constexpr double kMaxJumpDistanceM = 10.0;

// The JSON name of a kind: run, stop, turn, speed, set_speed, jump.
const char* kindName(CommandKind kind);
// The JSON name of a manner: plain, gentle, forceful.
const char* mannerName(Manner manner);

// The command written in the paper's notation where it has one (走れ, 045右折, 大きく加速, 1.5跳躍),
// or in hashire's extension otherwise (時速15キロ for an absolute speed).
std::string canonicalText(const Command& c);

std::string canonicalText(const std::vector<Command>& commands);  // joined by "、"

}  // namespace hashire::motion
