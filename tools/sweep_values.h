#pragma once
// The values of a sweep, "FIRST:LAST:STEP" (8:20:2 → 8, 10, …, 20; LAST is included when the steps
// land on it within a millionth of STEP), or a comma list "9,12.5,16".

#include <string>
#include <vector>

namespace hashire::tools {

constexpr int kMaxSweepVariants = 200;

// Throws UserError naming `option` when the text is malformed, a value is not finite, STEP <= 0,
// LAST < FIRST, or there would be more than kMaxSweepVariants values.
std::vector<double> parseSweepValues(const std::string& text, const std::string& option);

}  // namespace hashire::tools
