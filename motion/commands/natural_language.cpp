#include "motion/commands/natural_language.h"

namespace hashire::motion {

// Placeholder until the rule set lands (issue 4): reads nothing.
std::optional<std::vector<Command>> parseNaturalLanguage(std::u32string_view, const SourceLocation&) { return std::nullopt; }

const std::vector<std::u32string>& naturalLanguageExamples() {
  static const std::vector<std::u32string> examples;
  return examples;
}

}  // namespace hashire::motion
