#include "motion/commands/paper_commands.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "motion/commands/text_input.h"

namespace hashire::motion {

namespace {

struct Word {
  std::u32string_view text;
  Command command;
};

const std::array<Word, 7> kCommands = {{
    {U"走れ", {CommandKind::kRun}},
    {U"停止", {CommandKind::kStop}},
    {U"右折", {CommandKind::kTurn, -90.0}},
    {U"左折", {CommandKind::kTurn, 90.0}},
    {U"加速", {CommandKind::kSpeed, 0.0, 1.0}},
    {U"減速", {CommandKind::kSpeed, 0.0, -1.0}},
    {U"跳躍", {CommandKind::kJump}},
}};

const Word* commandWord(std::u32string_view s) {
  for (const auto& w : kCommands)
    if (w.text == s) return &w;
  return nullptr;
}

bool isDigit(char32_t c) { return c >= U'0' && c <= U'9'; }

// Characters a paper subcommand is made of: an input ending in a command whose prefix uses only
// these is an attempt at the paper's form, and gets the paper's strict rules.
bool subcommandLike(std::u32string_view prefix) {
  for (char32_t c : prefix)
    if (!(isDigit(c) || c == U'.' || c == U'+' || c == U'-' || std::u32string_view(U"大きく小さ").find(c) != std::u32string_view::npos)) return false;
  return !prefix.empty();
}

[[noreturn]] void fail(const SourceLocation& where, std::u32string_view input, const std::string& why) {
  throw UserError(where, fmt::format("'{}': {} (did you mean {}?)", toUtf8(input), why, joinAlternatives(nearestPaperCommands(input))));
}

// A jump distance: a decimal number of metres, optionally signed (1.5, 2.25, .75, 2, -1.0), so
// that a distance out of range is refused for its value, not its characters.
std::optional<double> jumpDistance(std::u32string_view s) {
  std::string ascii;
  for (char32_t c : s) {
    if (!isDigit(c) && c != U'.' && c != U'+' && c != U'-') return std::nullopt;
    ascii.push_back(static_cast<char>(c));
  }
  const bool sign = ascii.front() == '+' || ascii.front() == '-';
  const std::string body = sign ? ascii.substr(1) : ascii;
  const bool digits = std::any_of(body.begin(), body.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || std::count(body.begin(), body.end(), '.') > 1 || body.find_first_of("+-") != std::string::npos) return std::nullopt;
  const std::string number = body.front() == '.' ? "0" + body : body;
  double d = 0.0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), d);
  if (error == std::errc::result_out_of_range)  // 400 nines, or 0.000…1: far outside any jump either way
    d = number.find_first_not_of('0') < number.find('.') ? HUGE_VAL : 0.0;
  else if (error != std::errc() || end != number.data() + number.size())
    return std::nullopt;
  return ascii.front() == '-' ? -d : d;
}

// Candidate suggestions in order of preference, which breaks ties of edit distance: angles made of
// the input's own digits (1000右折 → 100右折), then the bare commands, then the subcommand forms.
std::vector<std::u32string> allPaperForms(std::u32string_view near) {
  std::vector<std::u32string> forms;
  std::u32string digits;
  for (char32_t c : near)
    if (isDigit(c)) digits.push_back(c);
  std::vector<std::u32string> numbers;
  if (digits.size() >= 3) numbers.push_back(digits.substr(0, 3)), numbers.push_back(digits.substr(digits.size() - 3));
  if (!digits.empty() && digits.size() < 3) numbers.push_back(std::u32string(3 - digits.size(), U'0') + digits);
  // Angles from the input's digits only where the input is about turning (1000右折 → 100右折; not
  // 15キロ → 015右折).
  const bool paperAngle = near.size() == 5 && digits.size() == 3;  // 045加速: the paper's form of an angle
  const bool turning = paperAngle || near.find_first_of(U"右左折曲回向") != std::u32string_view::npos;
  for (const auto& n : numbers)
    for (auto cmd : {U"右折", U"左折"})
      if (turning) forms.push_back(n + cmd);
  for (const auto& w : kCommands) forms.emplace_back(w.text);
  for (auto sub : {U"大きく", U"小さく"})
    for (auto cmd : {U"加速", U"減速"}) forms.push_back(std::u32string(sub) + cmd);
  for (auto n : {U"045", U"090", U"180"})
    for (auto cmd : {U"右折", U"左折"})
      if (turning) forms.push_back(std::u32string(n) + cmd);
  forms.push_back(U"1.5跳躍");
  return forms;
}

}  // namespace

std::size_t editDistance(std::u32string_view a, std::u32string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> nearestPaperCommands(std::u32string_view input, std::size_t count) {
  std::vector<std::u32string> forms;
  for (auto& f : allPaperForms(input))
    if (std::find(forms.begin(), forms.end(), f) == forms.end()) forms.push_back(std::move(f));
  std::stable_sort(forms.begin(), forms.end(), [&](const auto& a, const auto& b) { return editDistance(input, a) < editDistance(input, b); });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < forms.size() && out.size() < count; ++i)
    if (forms[i] != input) out.push_back(toUtf8(forms[i]));
  return out;
}

std::string joinAlternatives(const std::vector<std::string>& options) {
  std::string s;
  for (std::size_t i = 0; i < options.size(); ++i) s += (i == 0 ? "" : i + 1 == options.size() ? " or " : ", ") + options[i];
  return s;
}

std::optional<Command> parsePaperCommand(std::u32string_view input, const SourceLocation& where) {
  if (input.size() < 2) return std::nullopt;
  const Word* word = commandWord(input.substr(input.size() - 2));
  if (!word) return std::nullopt;
  if (input.size() == 2) return word->command;
  const std::u32string_view sub = input.substr(0, input.size() - 2);
  if (!subcommandLike(sub)) return std::nullopt;  // e.g. 全力で走れ: natural language

  Command c = word->command;
  const bool speedWord = c.kind == CommandKind::kSpeed, turnWord = c.kind == CommandKind::kTurn;
  const bool magnitude = sub == U"大きく" || sub == U"小さく";
  const bool digitsOnly = std::all_of(sub.begin(), sub.end(), isDigit);
  if (magnitude) {
    if (!speedWord) fail(where, input, fmt::format("{} goes with 加速 or 減速", toUtf8(sub)));
    c.deltaKmh *= sub == U"大きく" ? 3.0 : 0.5;
    return c;
  }
  if (turnWord) {
    if (!digitsOnly || sub.size() != 3) fail(where, input, fmt::format("the angle before {} must be three digits, 000 to 999", toUtf8(word->text)));
    const int degrees = (static_cast<int>(sub[0] - U'0') * 100) + (static_cast<int>(sub[1] - U'0') * 10) + static_cast<int>(sub[2] - U'0');
    // As a double, so that 000右折 is −0°: a right turn, as canonicalText writes it back.
    c.degrees = c.degrees > 0 ? static_cast<double>(degrees) : -static_cast<double>(degrees);
    return c;
  }
  if (c.kind == CommandKind::kJump) {
    const auto d = jumpDistance(sub);
    if (!d) fail(where, input, "the distance before 跳躍 must be a number of metres, e.g. 1.5");
    if (!(*d > 0.0 && *d <= kMaxJumpDistanceM))
      throw UserError(where, fmt::format("'{}': a jump is more than 0 and at most {} m (got {} m)", toUtf8(input), kMaxJumpDistanceM, toUtf8(sub)));
    c.distanceM = *d;
    return c;
  }
  if (digitsOnly) fail(where, input, fmt::format("an angle goes with 右折 or 左折, not {}", toUtf8(word->text)));
  fail(where, input, fmt::format("{} takes no subcommand here", toUtf8(word->text)));
}

}  // namespace hashire::motion
