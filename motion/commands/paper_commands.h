#pragma once
// The paper's command table, exactly (../shared/paper/english.md, section 4.1): a two-character
// input is a command (走れ 停止 右折 左折 加速 減速 跳躍); a five-character input is a three-character
// subcommand plus a two-character command: 大きく / 小さく (±3 / ±0.5 km/h) with 加速 / 減速, a
// three-digit angle 000–999 with 右折 / 左折. hashire's extension in the same form: a three-character
// distance before 跳躍 (1.5跳躍 = jump 1.5 m).
//
// The paper would read 1000右折 as 100°; hashire is strict: an input shaped like a paper command that
// breaks these rules is an error naming it and suggesting the nearest valid commands.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/user_error.h"
#include "motion/commands/command.h"

namespace hashire::motion {

// `input` is normalised (text_input.h). Returns the command when the input is a paper command;
// nullopt when it is not shaped like one at all (natural language gets a chance); throws UserError
// at `where` for a paper-shaped input that breaks the rules.
std::optional<Command> parsePaperCommand(std::u32string_view input, const SourceLocation& where);

// Up to `count` valid paper-notation commands nearest to `input` (edit distance over characters).
std::vector<std::string> nearestPaperCommands(std::u32string_view input, std::size_t count = 3);

// "A", "A or B", "A, B or C".
std::string joinAlternatives(const std::vector<std::string>& options);

// Levenshtein distance between code-point strings.
std::size_t editDistance(std::u32string_view a, std::u32string_view b);

}  // namespace hashire::motion
