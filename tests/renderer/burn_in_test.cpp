#include "renderer/burn_in.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include "base/user_error.h"
#include "renderer/image_output.h"

namespace hashire::render {
namespace {

namespace fs = std::filesystem;

// Every channel of every pixel set, the AOVs to values the burn-in must not touch.
Film filmOf(int width, int height, float radiance) {
  Film film(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float* p = film.pixel(x, y);
      for (int c = 0; c < Film::kChannels; ++c) p[c] = 0.25f + 0.01f * static_cast<float>(c);
      p[Film::kR] = p[Film::kG] = p[Film::kB] = radiance;
      p[Film::kA] = 1.0f;
      p[Film::kZ] = 7.0f + static_cast<float>(x);
      p[Film::kId] = static_cast<float>(y % 5);
    }
  return film;
}

Film drawn(const BurnIn& burnIn, int width, int height, float radiance, const std::vector<std::string>& lines) {
  Film film = filmOf(width, height, radiance);
  burnIn.draw(film, lines);
  return film;
}

struct Ink {
  int pixels = 0;
  double coverage = 0.0;                             // sum of R over the ink: on a black film a pixel's R is its coverage
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive bounding box
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// Pixels brighter than `threshold` in R, in the top `rows` rows.
Ink inkOf(const Film& film, float threshold, int rows = 1 << 30) {
  Ink ink;
  for (int y = 0; y < std::min(rows, film.height()); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const float r = film.pixel(x, y)[Film::kR];
      if (r <= threshold) continue;
      ++ink.pixels;
      ink.coverage += r;
      ink.x0 = std::min(ink.x0, x), ink.x1 = std::max(ink.x1, x);
      ink.y0 = std::min(ink.y0, y), ink.y1 = std::max(ink.y1, y);
    }
  return ink;
}

bool sameRgb(const Film& a, const Film& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = Film::kR; c <= Film::kB; ++c)
        if (a.pixel(x, y)[c] != b.pixel(x, y)[c]) return false;
  return true;
}

// The same film bit for bit, every channel.
bool identical(const Film& a, const Film& b) { return a.width() == b.width() && a.height() == b.height() && a.data() == b.data(); }

class BurnInTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { burnIn_ = new BurnIn(); }
  static void TearDownTestSuite() { delete burnIn_; }
  static BurnIn* burnIn_;
};
BurnIn* BurnInTest::burnIn_ = nullptr;

TEST(BurnInUtf8, DecodesValidTextAcrossAllLengths) {
  EXPECT_EQ(decodeUtf8("A\u00e9\u53f3\U0001F3C3"), (std::u32string{U'A', 0xE9, 0x53F3, 0x1F3C3}));
  EXPECT_EQ(decodeUtf8("\u0080\u07ff\u0800\ud7ff\ue000\uffff\U00010000\U0010FFFF"),
            (std::u32string{0x80, 0x7FF, 0x800, 0xD7FF, 0xE000, 0xFFFF, 0x10000, 0x10FFFF}));
  EXPECT_EQ(decodeUtf8(""), std::u32string{});
  EXPECT_EQ(decodeUtf8(std::string_view("a\0b", 3)), (std::u32string{U'a', 0, U'b'}));
}

TEST(BurnInUtf8, ReplacesEachMaximalInvalidSubpartWithOneReplacementCharacter) {
  const char32_t R = 0xFFFD;
  // Unicode 15, table 3-11: 61 F1 80 80 E1 80 C2 62 80 63 80 BF 64.
  EXPECT_EQ(decodeUtf8("\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64"), (std::u32string{U'a', R, R, R, U'b', R, U'c', R, R, U'd'}));
  // Tables 3-8 to 3-10: overlongs, surrogates and values above U+10FFFF are one U+FFFD per byte.
  EXPECT_EQ(decodeUtf8("\xC0\xAF\xE0\x80\xBF\xF0\x81\x82\x41"), (std::u32string{R, R, R, R, R, R, R, R, U'A'}));
  EXPECT_EQ(decodeUtf8("\xED\xA0\x80\xED\xBF\xBF"), (std::u32string{R, R, R, R, R, R}));
  EXPECT_EQ(decodeUtf8("\xF4\x90\x80\x80"), (std::u32string{R, R, R, R}));
  EXPECT_EQ(decodeUtf8("\xF5\xFF"), (std::u32string{R, R}));
  // A truncated sequence is one U+FFFD, at the end or before a new character.
  EXPECT_EQ(decodeUtf8("\xE5\x8F"), (std::u32string{R}));
  EXPECT_EQ(decodeUtf8("\xF0\x9F\x8F"
                       "x"),
            (std::u32string{R, U'x'}));
  EXPECT_EQ(decodeUtf8("\xE5\x8F\xE5\x8F\xB3"), (std::u32string{R, 0x53F3}));
}

TEST_F(BurnInTest, ChangesOnlyRgbInsideTheBox) {
  const std::vector<std::string> lines = {"右折 turn right, a line long enough to run past the right edge of the image"};
  const Film before = filmOf(320, 180, 1.0f);
  const Film after = drawn(*burnIn_, 320, 180, 1.0f, lines);
  const int box = burnIn_->boxHeight(180, 1);
  ASSERT_GT(box, 0);
  ASSERT_LT(box, 180 / 4);
  int changedInBox = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x)
      for (int c = 0; c < Film::kChannels; ++c) {
        const float was = before.pixel(x, y)[c], is = after.pixel(x, y)[c];
        if (y >= box || c > Film::kB)
          ASSERT_EQ(is, was) << "x " << x << " y " << y << " channel " << Film::kChannelNames[c];
        else
          changedInBox += is != was;
      }
  EXPECT_GT(changedInBox, 320 * box * 3 / 2);  // most of the band darkened
}

TEST_F(BurnInTest, TheBoxIsDarkAndTheGlyphsAreBright) {
  const int w = 640, h = 360;  // an em of 20 px: stroke cores fully covered
  const Film film = drawn(*burnIn_, w, h, 1.0f, {"右折"});
  const int box = burnIn_->boxHeight(h, 1);
  const float dark = 1.0f - burnIn_->style().boxOpacity;
  int background = 0, bright = 0;
  for (int y = 0; y < box; ++y)
    for (int x = 0; x < w; ++x) {
      const float* p = film.pixel(x, y);
      EXPECT_EQ(p[Film::kR], p[Film::kG]);  // white text on a neutral box stays neutral
      EXPECT_EQ(p[Film::kG], p[Film::kB]);
      EXPECT_GE(p[Film::kR], dark);
      EXPECT_LE(p[Film::kR], 1.0f);
      background += p[Film::kR] == dark;
      bright += p[Film::kR] > 0.9f;
    }
  EXPECT_GT(background, w * box * 9 / 10);  // away from the glyphs the box is dark
  EXPECT_GT(bright, 60);                    // the glyphs' cores are (nearly) white
  const Ink ink = inkOf(film, dark + 0.05f, box);
  const double em = h * burnIn_->style().textHeightFraction;
  EXPECT_LT(ink.x1, 3 * em);                               // two glyphs, left-aligned
  EXPECT_GT(ink.x0, 0.3 * burnIn_->style().padding * em);  // after the padding
  EXPECT_GT(ink.y0, 0);                                    // inside the box, not touching its edges
  EXPECT_LT(ink.y1, box - 1);
}

TEST_F(BurnInTest, StaysDarkOverRadianceAboveDisplayWhite) {
  const Film film = drawn(*burnIn_, 160, 90, 20.0f, {"右"});
  const float dark = burnIn_->style().textLevel * (1.0f - burnIn_->style().boxOpacity);
  EXPECT_EQ(film.pixel(159, 1)[Film::kR], dark);
  EXPECT_EQ(film.pixel(159, burnIn_->boxHeight(90, 1))[Film::kR], 20.0f);  // below the box
}

TEST_F(BurnInTest, DifferentTextGivesDifferentPixelsAndTheSameTextTheSameBits) {
  const Film a = drawn(*burnIn_, 320, 180, 0.5f, {"右折"});
  const Film b = drawn(*burnIn_, 320, 180, 0.5f, {"左折"});
  const Film again = drawn(*burnIn_, 320, 180, 0.5f, {"右折"});
  const Film fresh = drawn(BurnIn(), 320, 180, 0.5f, {"右折"});  // nothing hangs on the cache
  EXPECT_FALSE(sameRgb(a, b));
  EXPECT_TRUE(identical(a, again));
  EXPECT_TRUE(identical(a, fresh));
  // Changes of size (the glyph cache follows) change nothing either.
  EXPECT_TRUE(identical(drawn(*burnIn_, 640, 360, 0.5f, {"右折"}), drawn(BurnIn(), 640, 360, 0.5f, {"右折"})));
  EXPECT_TRUE(identical(a, drawn(*burnIn_, 320, 180, 0.5f, {"右折"})));
}

TEST_F(BurnInTest, InkAndBoxScaleWithTheImageHeight) {
  const Ink small = inkOf(drawn(*burnIn_, 160, 90, 0.0f, {"右折 045"}), 0.1f);
  const Ink large = inkOf(drawn(*burnIn_, 640, 360, 0.0f, {"右折 045"}), 0.1f);
  ASSERT_GT(small.pixels, 0);
  ASSERT_GT(large.pixels, 0);
  const double em = 90 * burnIn_->style().textHeightFraction;
  EXPECT_GT(small.height(), em * 0.6);  // glyphs about an em tall, not a stray pixel
  EXPECT_LT(small.height(), em * 1.5);
  EXPECT_NEAR(static_cast<double>(large.width()) / small.width(), 4.0, 0.4);
  EXPECT_NEAR(static_cast<double>(large.height()) / small.height(), 4.0, 0.8);  // ±1 px of ~5
  EXPECT_NEAR(static_cast<double>(large.x0) / small.x0, 4.0, 0.8);
  EXPECT_NEAR(large.coverage / small.coverage, 16.0, 1.6);  // ink area ∝ height²
  EXPECT_NEAR(static_cast<double>(burnIn_->boxHeight(360, 1)) / burnIn_->boxHeight(90, 1), 4.0, 0.4);
  EXPECT_NEAR(static_cast<double>(burnIn_->boxHeight(1080, 2)) / burnIn_->boxHeight(1080, 1), 2.0, 0.5);
}

TEST_F(BurnInTest, JapaneseRendersRealGlyphsNotBoxesOrLatin1) {
  const int w = 320, h = 180;
  const double em = h * burnIn_->style().textHeightFraction;
  const auto inkFor = [&](const std::string& text) { return inkOf(drawn(*burnIn_, w, h, 0.0f, {text}), 0.0f); };
  const Ink migi = inkFor("右");
  const Ink hidari = inkFor("左");
  const Ink notdef = inkFor("\U0010FFFD");  // private use: not in the font, drawn as .notdef
  const Ink latin1 = inkFor("\u00b3");      // what OIIO's render_text made of 右's first byte
  // About an em square of ink with a sizeable coverage.
  EXPECT_GT(migi.coverage, 0.12 * em * em);
  EXPECT_GT(migi.width(), 0.75 * em);
  EXPECT_GT(migi.height(), 0.75 * em);
  EXPECT_GT(notdef.pixels, 0);  // a missing glyph is still visible
  EXPECT_FALSE(sameRgb(drawn(*burnIn_, w, h, 0.0f, {"右"}), drawn(*burnIn_, w, h, 0.0f, {"左"})));
  EXPECT_GT(std::abs(migi.coverage - notdef.coverage), 0.05 * migi.coverage);
  EXPECT_GT(migi.coverage, 3.0 * latin1.coverage);
  EXPECT_NE(migi.pixels, hidari.pixels);
}

TEST_F(BurnInTest, InvalidUtf8DrawsLikeTheReplacementCharacter) {
  const Film invalid = drawn(*burnIn_, 320, 180, 0.0f,
                             {"a\xFF"
                              "b"});
  const Film replaced = drawn(*burnIn_, 320, 180, 0.0f, {"a\uFFFDb"});
  const Film without = drawn(*burnIn_, 320, 180, 0.0f, {"ab"});
  EXPECT_TRUE(identical(invalid, replaced));
  EXPECT_FALSE(sameRgb(invalid, without));  // something is drawn for it, and it takes space
}

// A truncated three-byte sequence inside a line is one U+FFFD, and the characters after it are still
// drawn (the lead of the next character is not swallowed).
TEST_F(BurnInTest, TruncatedSequenceInsideALineIsOneReplacementAndTheLineGoesOn) {
  const Film truncated = drawn(*burnIn_, 320, 180, 0.0f, {"右\xE5\x8F左 12"});
  EXPECT_TRUE(identical(truncated, drawn(*burnIn_, 320, 180, 0.0f, {"右\uFFFD左 12"})));
  EXPECT_FALSE(identical(truncated, drawn(*burnIn_, 320, 180, 0.0f, {"右\uFFFD\uFFFD左 12"})));
  EXPECT_FALSE(identical(truncated, drawn(*burnIn_, 320, 180, 0.0f, {"右\uFFFD"})));
}

TEST_F(BurnInTest, NewlinesSplitLinesAndTheBoxGrows) {
  EXPECT_TRUE(identical(drawn(*burnIn_, 320, 180, 0.3f, {"右\n左"}), drawn(*burnIn_, 320, 180, 0.3f, {"右", "左"})));
  const Film two = drawn(*burnIn_, 320, 180, 0.3f, {"右", "左"});
  const int one = burnIn_->boxHeight(180, 1);
  EXPECT_GT(burnIn_->boxHeight(180, 2), one);
  const Ink ink = inkOf(two, 0.5f);
  EXPECT_GT(ink.y1, one);  // the second line is below where a one-line box ends
  EXPECT_LT(ink.y1, burnIn_->boxHeight(180, 2));
  // Tabs and other controls are skipped.
  EXPECT_TRUE(identical(drawn(*burnIn_, 320, 180, 0.3f, {"右\t\r\x7f"}), drawn(*burnIn_, 320, 180, 0.3f, {"右"})));
}

TEST_F(BurnInTest, NoLinesLeaveTheFilmAloneAndTinyImagesWork) {
  EXPECT_TRUE(identical(drawn(*burnIn_, 64, 36, 0.5f, {}), filmOf(64, 36, 0.5f)));
  EXPECT_EQ(burnIn_->boxHeight(36, 0), 0);
  // Smaller than an em: the box is clamped to the image and nothing is written out of bounds.
  const Film tiny = drawn(*burnIn_, 1, 1, 1.0f, {"右折右折右折"});
  EXPECT_LE(tiny.pixel(0, 0)[Film::kR], 1.0f);
  EXPECT_EQ(burnIn_->boxHeight(1, 30), 1);
}

TEST_F(BurnInTest, ConcurrentDrawsOnOneBurnInAreSerialisedAndCorrect) {
  const Film want = drawn(*burnIn_, 640, 360, 0.5f, {"最新のコマンド: 045右折"});
  const Film wantSmall = drawn(*burnIn_, 160, 90, 0.5f, {"最新のコマンド: 045右折"});
  std::vector<Film> got(4, Film(1, 1));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] {  // two sizes, so the threads fight over the face's size too
      got[i] = drawn(*burnIn_, i % 2 ? 160 : 640, i % 2 ? 90 : 360, 0.5f, {"最新のコマンド: 045右折"});
    });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(identical(got[i], i % 2 ? wantSmall : want)) << i;
}

// DejaVu Sans spans 1.16 em from ascender to descender, so in lines 1 em apart with no padding its
// accents and descenders overhang the box: they are clipped to it.
TEST(BurnIn, GlyphsTallerThanTheirLineAreClippedToTheBox) {
  const std::string dejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";  // fonts-dejavu-core
  if (!fs::exists(dejaVu)) GTEST_SKIP() << dejaVu << " is not installed";
  const BurnIn tight(BurnInStyle{.fontPath = dejaVu, .lineSpacing = 1.0f, .padding = 0.0f});
  const Film before = filmOf(640, 360, 0.5f);
  const Film after = drawn(tight, 640, 360, 0.5f, {"ÅÇgjpqy|"});
  const int box = tight.boxHeight(360, 1);
  EXPECT_EQ(box, std::lround(360 * tight.style().textHeightFraction));
  for (int y = box; y < 360; ++y)
    for (int x = 0; x < 640; ++x) ASSERT_EQ(after.pixel(x, y)[Film::kR], before.pixel(x, y)[Film::kR]) << x << " " << y;
  EXPECT_GT(inkOf(after, 0.5f, box).y1, box - 3);  // the descenders reach the box's bottom rows
}

TEST(BurnIn, MissingFontIsAUserErrorNamingTheFile) {
  const std::string path = "/nonexistent/fonts/missing-font.ttf";
  try {
    BurnIn burnIn(BurnInStyle{.fontPath = path});
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": burn-in font not found");
  }
}

TEST(BurnIn, AFileThatIsNotAFontIsAUserErrorNamingTheFile) {
  const fs::path path = fs::temp_directory_path() / ("hashire-not-a-font-" + std::to_string(::getpid()) + ".ttf");
  std::ofstream(path) << "this is not a font\n";
  try {
    BurnIn burnIn(BurnInStyle{.fontPath = path.string()});
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": burn-in font is not a font FreeType can read");
  }
  fs::remove(path);
  EXPECT_THROW(BurnIn(BurnInStyle{.fontPath = fs::temp_directory_path().string()}), UserError);  // a folder
}

TEST(BurnIn, StyleOutOfRangeIsAUserErrorNamingTheField) {
  const auto messageFor = [](const BurnInStyle& style) {
    try {
      BurnIn burnIn(style);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(messageFor({.textHeightFraction = 0.0f}), "burn-in textHeightFraction: must be in (0, 1] (got 0)");
  EXPECT_EQ(messageFor({.textHeightFraction = std::nanf("")}).substr(0, 33), "burn-in textHeightFraction: must ");
  EXPECT_EQ(messageFor({.lineSpacing = 0.5f}), "burn-in lineSpacing: must be in [1, 4] ems (got 0.5)");
  EXPECT_EQ(messageFor({.padding = -1.0f}), "burn-in padding: must be in [0, 4] ems (got -1)");
  EXPECT_EQ(messageFor({.boxOpacity = 1.5f}), "burn-in boxOpacity: must be in [0, 1] (got 1.5)");
  EXPECT_EQ(messageFor({.textLevel = 0.0f}), "burn-in textLevel: must be a positive finite radiance (got 0)");
  EXPECT_EQ(messageFor({}), "no error");
}

TEST_F(BurnInTest, TextLevelAndOpacityAreHonoured) {
  BurnIn dim(BurnInStyle{.boxOpacity = 1.0f, .textLevel = 0.25f});
  const Film film = drawn(dim, 640, 360, 1.0f, {"右折"});
  float brightest = 0.0f;
  for (int y = 0; y < dim.boxHeight(360, 1); ++y)
    for (int x = 0; x < 640; ++x) brightest = std::max(brightest, film.pixel(x, y)[Film::kR]);
  EXPECT_EQ(film.pixel(639, 0)[Film::kR], 0.0f);  // an opaque box is black
  EXPECT_LE(brightest, 0.25f);
  EXPECT_GT(brightest, 0.24f);
}

// HASHIRE_BURN_IN_SAMPLE=/tmp/burn_in_sample.png writes a sample to look at.
TEST_F(BurnInTest, WritesASampleWhenAsked) {
  const char* path = std::getenv("HASHIRE_BURN_IN_SAMPLE");
  if (!path) GTEST_SKIP() << "set HASHIRE_BURN_IN_SAMPLE=FILE.png to write a sample";
  const Film film = drawn(*burnIn_, 640, 360, 0.2f, {"最新のコマンド: 045右折"});
  writeImage(film, path, {}, {});
  EXPECT_TRUE(fs::exists(path));
}

}  // namespace
}  // namespace hashire::render
