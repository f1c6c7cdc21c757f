#include "motion/commands/command_parser.h"

#include <algorithm>

#include <fmt/format.h>

#include "motion/commands/natural_language.h"
#include "motion/commands/paper_commands.h"
#include "motion/commands/text_input.h"

namespace hashire::motion {

std::vector<Command> parseCommandText(std::string_view utf8, const SourceLocation& where) {
  const std::u32string input = normaliseInput(utf8, where.file, where.line);
  if (input.empty()) throw UserError(where, "empty command");
  if (auto paper = parsePaperCommand(input, where)) return {*paper};
  if (auto words = parseNaturalLanguage(input, where)) return *words;

  // Suggestions: the nearest paper commands and natural phrases, by edit distance.
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const auto& s : nearestPaperCommands(input, 3)) {
    const auto n = normaliseInput(s);
    ranked.push_back({editDistance(input, n), s});
  }
  for (const auto& phrase : naturalLanguageExamples()) ranked.push_back({editDistance(input, phrase), toUtf8(phrase)});
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> best;
  for (const auto& [d, s] : ranked)
    if (best.size() < 3 && std::find(best.begin(), best.end(), s) == best.end()) best.push_back(s);
  throw UserError(where, fmt::format("unknown command '{}' (did you mean {}?)", toUtf8(input), joinAlternatives(best)));
}

}  // namespace hashire::motion
