#include "sequence/report/contact_sheet.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include "base/user_error.h"
#include "renderer/film.h"
#include "renderer/image_output.h"

namespace hashire::sequence {
namespace {

namespace fs = std::filesystem;
using Rgb = std::array<int, 3>;

// Three 64 × 36 variants on a two-column sheet: a linear EXR, a PNG and a failed one. The cells are
// 64 × 36 (the first image's size), 4 pixels apart; the fourth cell stays empty.
class ContactSheet : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hashire-contact-sheet-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    writeConstant(path("a.exr"), {0.2f, 0.4f, 0.8f});
    writeConstant(path("b.png"), {0.6f, 0.1f, 0.03f});
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static void writeConstant(const std::string& file, std::array<float, 3> rgb) {
    render::Film film(64, 36);
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) std::copy(rgb.begin(), rgb.end(), film.pixel(x, y) + render::Film::kR);
    render::writeImage(film, file, {}, {});
  }
  static Rgb display(std::array<float, 3> linear) {
    return {render::encodeDisplay(linear[0], 1.0f), render::encodeDisplay(linear[1], 1.0f), render::encodeDisplay(linear[2], 1.0f)};
  }

  // The sheet's 8-bit pixels.
  struct Sheet {
    OIIO::ImageBuf image;
    Rgb at(int x, int y) const {
      std::array<float, 3> v{};
      image.getpixel(x, y, v.data(), 3);
      return {static_cast<int>(std::lround(v[0] * 255)), static_cast<int>(std::lround(v[1] * 255)), static_cast<int>(std::lround(v[2] * 255))};
    }
    int brightest(int x0, int x1, int y0, int y1) const {
      int m = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) m = std::max(m, at(x, y)[0]);
      return m;
    }
  };
  Sheet written() const {
    const std::vector<SheetTile> tiles = {{"12.0 km/h", path("a.exr"), ""}, {"14.0 km/h", path("b.png"), ""}, {"6.0 km/h", std::nullopt, "failed"}};
    writeContactSheet(path("sheet.png"), tiles, 2);
    Sheet s{OIIO::ImageBuf(path("sheet.png"))};
    EXPECT_TRUE(s.image.read(0, 0, true, OIIO::TypeDesc::UINT8)) << s.image.geterror();
    return s;
  }

  fs::path dir_;
};

void expectNear(Rgb got, Rgb want, int tolerance, const char* where) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << where << " channel " << c;
}

TEST_F(ContactSheet, PlacesEachFrameInItsCellWithGapsAndAFailedTile) {
  const Sheet s = written();
  ASSERT_EQ(s.image.spec().width, 2 * 64 + 4);
  ASSERT_EQ(s.image.spec().height, 2 * 36 + 4);
  // Below the label bands: the frames' own colours (a PNG read back through sRGB and written again).
  expectNear(s.at(32, 30), display({0.2f, 0.4f, 0.8f}), 1, "EXR tile");
  expectNear(s.at(68 + 32, 30), display({0.6f, 0.1f, 0.03f}), 1, "PNG tile");
  expectNear(s.at(0, 35), display({0.2f, 0.4f, 0.8f}), 1, "EXR tile's corner");
  expectNear(s.at(68 + 63, 35), display({0.6f, 0.1f, 0.03f}), 1, "PNG tile's corner");
  expectNear(s.at(32, 40 + 34), display({0.02f, 0.02f, 0.02f}), 0, "failed tile");
  for (const int x : {64, 65, 66, 67}) expectNear(s.at(x, 20), {0, 0, 0}, 0, "gap between columns");
  for (const int y : {36, 37, 38, 39}) expectNear(s.at(20, y), {0, 0, 0}, 0, "gap between rows");
  expectNear(s.at(68 + 32, 40 + 20), {0, 0, 0}, 0, "empty cell");
}

TEST_F(ContactSheet, LabelsSitInADarkBandAcrossTheTop) {
  const Sheet s = written();
  // 36-pixel tiles: the em is the 9-pixel minimum, a band of 0.4 + 1.3 + 0.4 em = 19 rows for one
  // line, 31 for the failed tile's two.
  expectNear(s.at(63, 18), display({0.08f, 0.16f, 0.32f}), 1, "band over the EXR tile, right of the text");
  expectNear(s.at(63, 19), display({0.2f, 0.4f, 0.8f}), 1, "first row under the band");
  expectNear(s.at(63, 40 + 30), display({0.008f, 0.008f, 0.008f}), 0, "band over the failed tile");
  expectNear(s.at(63, 40 + 31), display({0.02f, 0.02f, 0.02f}), 0, "under the failed tile's band");
  // The text is white, inside its band: both lines of the failed tile.
  EXPECT_GE(s.brightest(0, 64, 0, 19), 250);
  EXPECT_GE(s.brightest(68, 132, 0, 19), 250);
  EXPECT_GE(s.brightest(0, 64, 40, 40 + 14), 250) << "first line of the failed tile";
  EXPECT_GE(s.brightest(0, 64, 40 + 14, 40 + 31), 250) << "second line of the failed tile";
  EXPECT_LT(s.brightest(0, 64, 19, 36), display({0.2f, 0.4f, 0.8f})[0] + 2) << "no text below the band";
}

TEST_F(ContactSheet, AnUnreadableFrameIsAUserErrorNamingIt) {
  fs::create_directories(dir_ / "not_an_image.png");
  try {
    writeContactSheet(path("sheet.png"), {{"12.0 km/h", path("not_an_image.png"), ""}}, 1, 64);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(e.where().file, path("not_an_image.png"));
    EXPECT_NE(std::string(e.what()).find("cannot read the frame for the contact sheet"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("sheet.png")));
}

}  // namespace
}  // namespace hashire::sequence
