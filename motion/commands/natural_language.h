#pragma once
// The paper's stated future work: natural Japanese and English, mapped by deterministic rules to the
// same canonical commands (docs/natural-language.md lists the grammar). 走って、右に曲がって、跳べ is three
// commands; 時速15キロで走れ / run at 15 km/h is an absolute speed then run. Anything the rules cannot
// read is not guessed at: the caller reports it with suggestions.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/user_error.h"
#include "motion/commands/command.h"

namespace hashire::motion {

// `input` is normalised (text_input.h: NFKC, trimmed, spaces folded). Returns nullopt when the
// rules do not read the input; throws UserError at `where` only for input they read but that asks
// for something impossible (an angle or speed out of range), naming it.
std::optional<std::vector<Command>> parseNaturalLanguage(std::u32string_view input, const SourceLocation& where);

// Phrases the rules read, offered as suggestions when an input is not understood.
const std::vector<std::u32string>& naturalLanguageExamples();

}  // namespace hashire::motion
