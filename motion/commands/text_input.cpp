#include "motion/commands/text_input.h"

#include <cstdlib>
#include <memory>

#include <fmt/format.h>
#include <utf8proc.h>

#include "base/user_error.h"

namespace hashire::motion {

namespace {
bool isSpace(char32_t c) { return c == U' ' || c == U'\t' || c == U'\r' || c == U'\n' || c == U'\u3000' || c == U'\uFEFF'; }
}  // namespace

std::u32string normaliseInput(std::string_view text, const std::string& file, int line) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  // Validate first, so that the error can name the byte.
  for (std::size_t i = 0; i < text.size();) {
    utf8proc_int32_t cp = 0;
    const auto n = utf8proc_iterate(reinterpret_cast<const utf8proc_uint8_t*>(text.data() + i), static_cast<utf8proc_ssize_t>(text.size() - i), &cp);
    if (n < 1)  // the column counts bytes from 1, as compilers do
      throw UserError(SourceLocation{file, line, static_cast<int>(i) + 1, {}},
                      fmt::format("invalid UTF-8 (byte 0x{:02X})", static_cast<unsigned char>(text[i])));
    i += static_cast<std::size_t>(n);
  }
  utf8proc_uint8_t* out = nullptr;
  const auto length =
      utf8proc_map(reinterpret_cast<const utf8proc_uint8_t*>(text.data()), static_cast<utf8proc_ssize_t>(text.size()), &out,
                   // IGNORE and STRIPCC: what cannot be seen is not read (a zero-width space
                   // pasted from a web page, U+0085), so 走れ\u200B is 走れ, not an unknown
                   // command that looks exactly like it.
                   static_cast<utf8proc_option_t>(UTF8PROC_STABLE | UTF8PROC_COMPOSE | UTF8PROC_COMPAT | UTF8PROC_IGNORE | UTF8PROC_STRIPCC));
  if (length < 0) throw UserError(SourceLocation{file, line, 0, {}}, std::string("cannot normalise: ") + utf8proc_errmsg(length));
  const std::unique_ptr<utf8proc_uint8_t, decltype(&std::free)> owned(out, &std::free);
  std::u32string cps;
  for (utf8proc_ssize_t i = 0; i < length;) {
    utf8proc_int32_t cp = 0;
    i += utf8proc_iterate(out + i, length - i, &cp);
    cps.push_back(static_cast<char32_t>(cp));
  }
  std::u32string folded;
  for (char32_t c : cps) {
    if (isSpace(c)) {
      if (!folded.empty() && folded.back() != U' ') folded.push_back(U' ');
    } else {
      folded.push_back(c);
    }
  }
  while (!folded.empty() && folded.back() == U' ') folded.pop_back();
  return folded;
}

std::string toUtf8(std::u32string_view text) {
  std::string out;
  for (char32_t c : text) {
    utf8proc_uint8_t buf[4];
    const auto n = utf8proc_encode_char(static_cast<utf8proc_int32_t>(c), buf);
    out.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace hashire::motion
