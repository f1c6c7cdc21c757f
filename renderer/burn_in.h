#pragma once
// Burn-in: lines of UTF-8 text in a box across the top of a Film, drawn with FreeType (like the
// execution screen of the paper, which shows the latest command). renderer/ knows nothing of
// commands: the caller decides what the lines say.
//
// Layout, all in ems (the font size, a fixed fraction of the image height, so a 160x90 and a
// 1920x1080 frame look the same, only sharper):
//   - a band the full width of the image from row 0 down, `padding` em above the first line and
//     below the last, each line `lineSpacing` em high; text starts `padding` em from the left and is
//     clipped at the right edge and at the bottom of the band;
//   - under the band the film's R, G, B are clamped to `textLevel` and scaled by 1 - boxOpacity
//     (a dark, semi-transparent box that stays dark even over radiance above display white);
//   - each glyph's anti-aliased coverage a (FreeType's 8-bit grey bitmap, unhinted so that shapes
//     scale with the image) is composited over that in linear light: c = c·(1 − a) + textLevel·a.
// Only R, G and B of the pixels in the band change: A and every other AOV are left alone. Apply it
// before writeImage so that the text appears in the EXR beauty and the PNG alike.
//
// Text: each string is decoded as UTF-8; a '\n' inside a string starts a new line. Invalid UTF-8
// (stray continuation bytes, truncated or overlong sequences, surrogates, values above U+10FFFF) is
// not an error: each maximal invalid subpart becomes one U+FFFD, as Unicode 15 §3.9 recommends, so
// that a bad byte can never abort a render that already traced. Other C0 controls and DEL are
// skipped. A code point the font lacks is drawn as the font's .notdef glyph (IPA Gothic has no
// U+FFFD, so that is what an invalid byte looks like with the default font). Kerning is applied when
// the font has a kerning table.
//
// Cost (measured once, Release, one core of an AMD EPYC, the line "最新のコマンド: 045右折"): about
// 0.5 ms per 1920x1080 frame once the glyphs are cached (0.2 ms when the band is already in cache:
// the 125-row band is 11.5 MB of interleaved 48-byte pixel records, so it is memory-bound), 0.03 ms
// at 640x360, against seconds of tracing. The first frame at a new image height also renders each
// new glyph once with FreeType: about 1 ms in all at 1080p for these 15 glyphs.
//
// Thread safety: draw() is const and may be called from any thread; calls on the same BurnIn are
// serialised by an internal mutex (the FreeType face and the glyph cache are shared), so use one
// BurnIn per thread if several threads draw at once and the waiting matters.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/film.h"

namespace hashire::render {

inline constexpr const char* kDefaultBurnInFont = "/usr/share/fonts/opentype/ipafont-gothic/ipag.ttf";

struct BurnInStyle {
  std::string fontPath = kDefaultBurnInFont;  // any font FreeType reads with a Unicode character map
  float textHeightFraction = 0.055f;          // font size (the em) as a fraction of the image height, in (0, 1]
  float lineSpacing = 1.3f;                   // baseline-to-baseline distance in ems, in [1, 4]
  float padding = 0.4f;                       // box margin around the text in ems, in [0, 4]
  float boxOpacity = 0.6f;                    // how much of the film the box hides, in [0, 1]
  float textLevel = 1.0f;                     // linear radiance of the text, > 0 (display white at exposure 0;
                                              // use 2^-EV to keep it white in a PNG written with --exposure EV)
};

// UTF-8 → code points (utf8proc), replacing each maximal invalid subpart with U+FFFD (see above).
std::u32string decodeUtf8(std::string_view utf8);

class BurnIn {
 public:
  // Loads the font once. Throws UserError naming the font file when it is missing, unreadable, not a
  // font or has no Unicode character map, and naming the field when a style value is out of range.
  explicit BurnIn(const BurnInStyle& style = {});
  ~BurnIn();
  BurnIn(BurnIn&&) noexcept;
  BurnIn& operator=(BurnIn&&) noexcept;
  BurnIn(const BurnIn&) = delete;
  BurnIn& operator=(const BurnIn&) = delete;  // a moved-from BurnIn may only be destroyed or assigned to

  const BurnInStyle& style() const;

  // Rows [0, boxHeight) are the band for `lineCount` lines (after splitting at '\n') on an image
  // `imageHeight` pixels high, clamped to the image; 0 when there are no lines.
  int boxHeight(int imageHeight, int lineCount) const;

  // Draws the box and the lines into the film's R, G, B. No lines: the film is left untouched.
  void draw(Film& film, const std::vector<std::string>& utf8Lines) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hashire::render
