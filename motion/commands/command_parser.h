#pragma once
// One input → canonical commands: normalised (text_input.h), then the paper's table
// (paper_commands.h), then natural language (natural_language.h). Anything else is an error naming
// the input and suggesting the nearest valid ones; nothing is guessed.

#include <string_view>
#include <vector>

#include "base/user_error.h"
#include "motion/commands/command.h"

namespace hashire::motion {

std::vector<Command> parseCommandText(std::string_view utf8, const SourceLocation& where = {});

}  // namespace hashire::motion
