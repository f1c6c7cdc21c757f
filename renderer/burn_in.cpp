#include "renderer/burn_in.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <unordered_map>

#include <fmt/format.h>
#include <ft2build.h>
#include <utf8proc.h>
#include FT_FREETYPE_H

#include "base/user_error.h"

namespace hashire::render {

namespace {

constexpr char32_t kReplacement = 0xFFFD;

[[noreturn]] void failFont(const std::string& path, const std::string& message) { throw UserError(SourceLocation{path, 0, 0, {}}, message); }

void check(bool ok, const char* field, const std::string& message) {
  if (!ok) throw UserError(SourceLocation{{}, 0, 0, fmt::format("burn-in {}", field)}, message);
}

void validateStyle(const BurnInStyle& s) {
  // Written so that NaN fails every check.
  check(s.textHeightFraction > 0.0f && s.textHeightFraction <= 1.0f, "textHeightFraction",
        fmt::format("must be in (0, 1] (got {})", s.textHeightFraction));
  check(s.lineSpacing >= 1.0f && s.lineSpacing <= 4.0f, "lineSpacing", fmt::format("must be in [1, 4] ems (got {})", s.lineSpacing));
  check(s.padding >= 0.0f && s.padding <= 4.0f, "padding", fmt::format("must be in [0, 4] ems (got {})", s.padding));
  check(s.boxOpacity >= 0.0f && s.boxOpacity <= 1.0f, "boxOpacity", fmt::format("must be in [0, 1] (got {})", s.boxOpacity));
  check(s.textLevel > 0.0f && std::isfinite(s.textLevel), "textLevel", fmt::format("must be a positive finite radiance (got {})", s.textLevel));
}

// One rendered glyph at the current size: its coverage bitmap (rows × width, tightly packed), where
// it sits relative to the pen on the baseline (left, top: FreeType's bitmap_left/bitmap_top) and
// the pen's advance in 26.6 pixels.
struct Glyph {
  FT_UInt index = 0;
  int width = 0, rows = 0, left = 0, top = 0;
  FT_Pos advance = 0;
  std::vector<unsigned char> coverage;
};

// utf8proc_iterate says only that the sequence at `s` is invalid, not how many bytes to replace.
// Unicode's maximal subpart is the longest start of it that begins some valid sequence. A start of
// k >= 2 bytes does exactly when, completed with the smallest continuation byte 0x80, it decodes to
// a sequence longer than k (only the lead and the second byte restrict what may follow: overlongs,
// surrogates, values above U+10FFFF). Otherwise the lead byte alone is replaced, and the next byte
// starts the next attempt.
utf8proc_ssize_t maximalInvalidSubpart(const utf8proc_uint8_t* s, utf8proc_ssize_t size) {
  for (utf8proc_ssize_t k = std::min<utf8proc_ssize_t>(size, 3); k >= 2; --k) {
    std::array<utf8proc_uint8_t, 4> completed{0x80, 0x80, 0x80, 0x80};
    std::copy_n(s, k, completed.begin());
    utf8proc_int32_t cp = 0;
    if (utf8proc_iterate(completed.data(), completed.size(), &cp) > k) return k;
  }
  return 1;
}

std::vector<std::u32string> splitLines(const std::vector<std::string>& utf8Lines) {
  std::vector<std::u32string> lines;
  for (const std::string& s : utf8Lines) {
    std::u32string line;
    for (char32_t c : decodeUtf8(s)) {
      if (c == U'\n') {
        lines.push_back(std::move(line));
        line.clear();
      } else if (c >= 0x20 && c != 0x7F) {
        line.push_back(c);
      }
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace

std::u32string decodeUtf8(std::string_view utf8) {
  std::u32string out;
  out.reserve(utf8.size());
  const auto* bytes = reinterpret_cast<const utf8proc_uint8_t*>(utf8.data());
  const auto size = static_cast<utf8proc_ssize_t>(utf8.size());
  for (utf8proc_ssize_t i = 0; i < size;) {
    utf8proc_int32_t cp = 0;
    const utf8proc_ssize_t n = utf8proc_iterate(bytes + i, size - i, &cp);
    out.push_back(n > 0 ? static_cast<char32_t>(cp) : kReplacement);
    i += n > 0 ? n : maximalInvalidSubpart(bytes + i, size - i);
  }
  return out;
}

struct BurnIn::Impl {
  BurnInStyle style;
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  float ascender = 0.8f, descender = -0.2f;  // in ems, from the font's own metrics

  std::mutex mutex;  // guards the face (its size and glyph slot) and the cache
  FT_F26Dot6 cachedSize = 0;
  std::unordered_map<char32_t, Glyph> cache;  // for cachedSize only

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  static FT_F26Dot6 emSize(float fraction, int imageHeight) {  // 26.6 pixels, at least 1 pixel
    return std::max<FT_F26Dot6>(64, std::lround(static_cast<double>(fraction) * imageHeight * 64.0));
  }

  void setSize(FT_F26Dot6 size) {
    if (size == cachedSize) return;
    if (FT_Set_Char_Size(face, 0, size, 72, 72) != 0)  // 72 dpi: points are pixels
      failFont(style.fontPath, fmt::format("the font cannot be scaled to {:.2f} pixels", static_cast<double>(size) / 64.0));
    cache.clear();
    cachedSize = size;
  }

  const Glyph& glyph(char32_t c) {
    auto it = cache.find(c);
    if (it != cache.end()) return it->second;
    Glyph g;
    // Unhinted, so that a glyph keeps its shape from 160x90 to 8K. An unmapped code point loads
    // glyph 0, the font's .notdef.
    g.index = FT_Get_Char_Index(face, c);
    if (FT_Load_Char(face, c, FT_LOAD_RENDER | FT_LOAD_NO_HINTING) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      const FT_Bitmap& bm = slot->bitmap;
      g.advance = slot->linearHoriAdvance >> 10;  // 16.16 → 26.6, unrounded
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      if (bm.pixel_mode == FT_PIXEL_MODE_GRAY || bm.pixel_mode == FT_PIXEL_MODE_MONO) {
        g.width = static_cast<int>(bm.width);
        g.rows = static_cast<int>(bm.rows);
        g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
        const float scale = bm.pixel_mode == FT_PIXEL_MODE_GRAY && bm.num_grays > 1 ? 255.0f / static_cast<float>(bm.num_grays - 1) : 255.0f;
        for (int y = 0; y < g.rows; ++y) {
          const unsigned char* row = bm.buffer + static_cast<std::ptrdiff_t>(y) * bm.pitch;  // pitch may be negative
          for (int x = 0; x < g.width; ++x) {
            const unsigned v = bm.pixel_mode == FT_PIXEL_MODE_GRAY ? row[x] : ((row[x >> 3] >> (7 - (x & 7))) & 1u);
            g.coverage[static_cast<std::size_t>(y) * g.width + x] =
                static_cast<unsigned char>(std::min(255.0f, std::round(static_cast<float>(v) * scale)));
          }
        }
      }
      // Other pixel modes (colour bitmaps) keep their advance and draw nothing.
    }
    return cache.emplace(c, std::move(g)).first->second;
  }
};

BurnIn::BurnIn(const BurnInStyle& style) : impl_(std::make_unique<Impl>()) {
  validateStyle(style);
  impl_->style = style;
  const std::string& path = style.fontPath;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) failFont(path, "burn-in font not found");
  if (std::filesystem::is_directory(path, ec)) failFont(path, "burn-in font is a folder, not a font file");
  if (FT_Init_FreeType(&impl_->library) != 0) failFont(path, "cannot initialise FreeType for the burn-in font");
  const FT_Error error = FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face);
  if (error == FT_Err_Unknown_File_Format) failFont(path, "burn-in font is not a font FreeType can read");
  if (error != 0) failFont(path, fmt::format("cannot read the burn-in font (FreeType error {:#x})", error));
  if (FT_Select_Charmap(impl_->face, FT_ENCODING_UNICODE) != 0) failFont(path, "burn-in font has no Unicode character map");
  if (FT_IS_SCALABLE(impl_->face) && impl_->face->units_per_EM > 0) {
    impl_->ascender = static_cast<float>(impl_->face->ascender) / impl_->face->units_per_EM;
    impl_->descender = static_cast<float>(impl_->face->descender) / impl_->face->units_per_EM;
  }
}

BurnIn::~BurnIn() = default;
BurnIn::BurnIn(BurnIn&&) noexcept = default;
BurnIn& BurnIn::operator=(BurnIn&&) noexcept = default;

const BurnInStyle& BurnIn::style() const { return impl_->style; }

int BurnIn::boxHeight(int imageHeight, int lineCount) const {
  if (lineCount <= 0 || imageHeight <= 0) return 0;
  const BurnInStyle& s = impl_->style;
  const double em = static_cast<double>(Impl::emSize(s.textHeightFraction, imageHeight)) / 64.0;
  const double rows = em * (lineCount * static_cast<double>(s.lineSpacing) + 2.0 * s.padding);
  return std::clamp(static_cast<int>(std::lround(rows)), 1, imageHeight);
}

void BurnIn::draw(Film& film, const std::vector<std::string>& utf8Lines) const {
  if (utf8Lines.empty() || film.width() <= 0 || film.height() <= 0) return;
  const std::vector<std::u32string> lines = splitLines(utf8Lines);
  Impl& impl = *impl_;
  const BurnInStyle& s = impl.style;
  const int width = film.width();
  const int box = boxHeight(film.height(), static_cast<int>(lines.size()));
  const float level = s.textLevel;

  // The box: clamp to the text's level so that it stays dark over bright radiance, then darken.
  const float keep = 1.0f - s.boxOpacity;
  for (int y = 0; y < box; ++y) {
    float* p = film.pixel(0, y);
    for (int x = 0; x < width; ++x, p += Film::kChannels)
      for (int c = Film::kR; c <= Film::kB; ++c) p[c] = std::min(p[c], level) * keep;
  }

  std::lock_guard lock(impl.mutex);
  const FT_F26Dot6 size = Impl::emSize(s.textHeightFraction, film.height());
  impl.setSize(size);
  const double em = static_cast<double>(size) / 64.0;
  const bool kerning = FT_HAS_KERNING(impl.face);
  // Centre the font's ascender-to-descender span in each line's pitch.
  const double baselineInLine = (s.lineSpacing - (impl.ascender - impl.descender)) / 2.0 + impl.ascender;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int baseline = static_cast<int>(std::lround(em * (s.padding + static_cast<double>(i) * s.lineSpacing + baselineInLine)));
    FT_Pos pen = std::lround(em * s.padding * 64.0);  // 26.6
    FT_UInt previous = 0;
    for (char32_t c : lines[i]) {
      if ((pen >> 6) >= width) break;
      const Glyph& g = impl.glyph(c);
      if (kerning && previous != 0 && g.index != 0) {
        FT_Vector delta{0, 0};
        if (FT_Get_Kerning(impl.face, previous, g.index, FT_KERNING_UNFITTED, &delta) == 0) pen += delta.x;
      }
      previous = g.index;
      const int x0 = static_cast<int>((pen + 32) >> 6) + g.left;
      const int y0 = baseline - g.top;
      // Clipped to the image's width and to the box.
      const int gx0 = std::max(0, -x0), gx1 = std::min(g.width, width - x0);
      const int gy0 = std::max(0, -y0), gy1 = std::min(g.rows, box - y0);
      for (int gy = gy0; gy < gy1; ++gy) {
        const unsigned char* cov = &g.coverage[static_cast<std::size_t>(gy) * g.width];
        float* p = film.pixel(x0 + gx0, y0 + gy);
        for (int gx = gx0; gx < gx1; ++gx, p += Film::kChannels) {
          if (cov[gx] == 0) continue;
          const float a = static_cast<float>(cov[gx]) * (1.0f / 255.0f);
          for (int ch = Film::kR; ch <= Film::kB; ++ch) p[ch] = p[ch] * (1.0f - a) + level * a;
        }
      }
      pen += g.advance;
    }
  }
}

}  // namespace hashire::render
