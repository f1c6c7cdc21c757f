#pragma once
// Input as people type it: UTF-8 with or without a byte order mark, CRLF, full-width digits and
// spaces (０４５右折), half-width katakana. Every input is decoded strictly and NFKC-normalised
// (utf8proc), so "０４５右折" and "045右折" are the same command, then trimmed.

#include <string>
#include <string_view>

namespace hashire::motion {

// Code points after NFKC normalisation without what cannot be seen (default-ignorable code points
// such as U+200B, and control characters), trimmed of white space at both ends, inner runs of white
// space folded to one U+0020. Throws UserError "invalid UTF-8 (byte 0xNN)" at `file`, `line` and
// the byte's 1-based column in `text`.
std::u32string normaliseInput(std::string_view text, const std::string& file = {}, int line = 0);

std::string toUtf8(std::u32string_view text);

}  // namespace hashire::motion
