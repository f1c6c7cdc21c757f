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
  // An input in Latin letters only is English: paper forms (150右折 for "jump 150 feet") would not help.
  std::vector<std::pair<std::size_t, std::string>> ranked;
  const bool latin = std::any_of(input.begin(), input.end(), [](char32_t c) { return (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z'); });
  const bool japanese = std::any_of(input.begin(), input.end(), [](char32_t c) { return c >= 0x3000; });  // kana, kanji, CJK punctuation
  const bool english = latin && !japanese;
  if (!english)
    for (const auto& s : nearestPaperCommands(input, 3)) ranked.push_back({editDistance(input, normaliseInput(s)), s});
  const auto isAscii = [](const std::u32string& s) { return std::all_of(s.begin(), s.end(), [](char32_t c) { return c < 0x80; }); };
  for (const auto& phrase : naturalLanguageExamples())
    if (!english || isAscii(phrase)) {
      // A phrase that completes what was typed ("turn" → "turn right") comes first.
      const bool completes = phrase.size() > input.size() && phrase.starts_with(input) && phrase[input.size()] == U' ';
      ranked.push_back({completes ? 0 : editDistance(input, phrase), toUtf8(phrase)});
    }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> best;
  for (const auto& [d, s] : ranked)
    if (best.size() < 3 && std::find(best.begin(), best.end(), s) == best.end()) best.push_back(s);
  throw UserError(where, fmt::format("unknown command '{}' (did you mean {}?)", toUtf8(input), joinAlternatives(best)));
}

}  // namespace hashire::motion
