#include "tools/sweep_values.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "base/user_error.h"

namespace hashire::tools {

namespace {

// A whole finite number, nothing else (std::stod would accept "12abc", "nan" and "inf").
bool parseNumber(const std::string& text, double& out) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  return static_cast<bool>(in >> out) && in.peek() == std::char_traits<char>::eof() && std::isfinite(out);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

}  // namespace

std::vector<double> parseSweepValues(const std::string& text, const std::string& option) {
  const auto fail = [&](const std::string& why) -> std::vector<double> {
    throw UserError(SourceLocation{{}, 0, 0, option}, fmt::format("{} (got '{}')", why, text));
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    const auto parts = split(text, ':');
    double first = 0, last = 0, step = 0;
    if (parts.size() != 3 || !parseNumber(parts[0], first) || !parseNumber(parts[1], last) || !parseNumber(parts[2], step))
      return fail("expected FIRST:LAST:STEP, e.g. 8:20:2, or a list 9,12.5,16");
    if (step <= 0) return fail("STEP must be more than 0");
    if (last < first) return fail("LAST must not be less than FIRST");
    const double count = std::floor((last - first) / step + 1e-6) + 1;
    if (count > kMaxSweepVariants) return fail(fmt::format("that is {:.0f} variants; the limit is {}", count, kMaxSweepVariants));
    for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(first + i * step);
  } else {
    for (const auto& part : split(text, ',')) {
      double v = 0;
      if (!parseNumber(part, v)) return fail("expected FIRST:LAST:STEP, e.g. 8:20:2, or a list 9,12.5,16");
      for (double seen : values)
        if (seen == v) return fail(fmt::format("lists {} twice: each variant is one film", v));
      values.push_back(v);
    }
    if (values.size() > static_cast<std::size_t>(kMaxSweepVariants))
      return fail(fmt::format("that is {} variants; the limit is {}", values.size(), kMaxSweepVariants));
  }
  return values;
}

}  // namespace hashire::tools
