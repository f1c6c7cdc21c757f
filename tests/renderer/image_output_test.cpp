#include "renderer/image_output.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire::render {
namespace {

namespace fs = std::filesystem;

class ImageOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hashire-image-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    for (int y = 0; y < film_.height(); ++y)
      for (int x = 0; x < film_.width(); ++x) {
        float* p = film_.pixel(x, y);
        for (int c = 0; c < Film::kChannels; ++c) p[c] = 0.01f * static_cast<float>(x + 10 * y + 100 * c);
        p[Film::kZ] = 12.345678f + static_cast<float>(x);  // needs 32 bits
        p[Film::kId] = static_cast<float>(x % 3) - 1.0f;
      }
    metadata_.strings = {{"Software", "hashire test"}};
    metadata_.ints = {{"hashire:spp", 4}};
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }

  fs::path dir_;
  Film film_{5, 3};
  ImageMetadata metadata_;
};

TEST_F(ImageOutput, ExrHasStandardChannelsValuesAndMetadata) {
  const std::string path = (dir_ / "frame.exr").string();
  writeImage(film_, path, {}, metadata_);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, 5);
  EXPECT_EQ(spec.height, 3);
  std::set<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
  for (const char* name : Film::kChannelNames) EXPECT_TRUE(names.count(name)) << name;
  EXPECT_EQ(spec.get_string_attribute("Software"), "hashire test");
  EXPECT_EQ(spec.get_int_attribute("hashire:spp"), 4);
  EXPECT_TRUE(spec.find_attribute("worldToCamera"));
  EXPECT_EQ(spec.channelformat(spec.channelindex("R")), OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.channelformat(spec.channelindex("Z")), OIIO::TypeDesc::FLOAT);
  std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < Film::kChannels; ++c) {
        const float got = pixels[(static_cast<std::size_t>(y) * 5 + x) * spec.nchannels + spec.channelindex(Film::kChannelNames[c])];
        const float want = film_.pixel(x, y)[c];
        if (c == Film::kZ || c == Film::kId)
          EXPECT_EQ(got, want) << Film::kChannelNames[c];  // 32-bit, exact
        else
          EXPECT_NEAR(got, want, std::abs(want) * 1e-3f + 1e-4f) << Film::kChannelNames[c];  // half
      }
  EXPECT_EQ(files(), std::vector<std::string>{"frame.exr"});  // no temporary left behind
}

// exr_channels = rgba: the beauty image and its coverage alone, the same values, in half or float, and
// the same metadata; taller than one write's 16 rows, so that the film's stride is crossed.
TEST_F(ImageOutput, RgbaExrHasTheBeautyChannelsAlone) {
  Film tall(6, 35);
  for (int y = 0; y < tall.height(); ++y)
    for (int x = 0; x < tall.width(); ++x)
      for (int c = 0; c < Film::kChannels; ++c) tall.pixel(x, y)[c] = 0.01f * static_cast<float>(x + 7 * y + 300 * c) + 0.001f;
  for (const bool floatExr : {false, true}) {
    OutputOptions options;
    options.exrChannels = "rgba";
    options.floatExr = floatExr;
    const std::string path = (dir_ / (floatExr ? "float.exr" : "half.exr")).string();
    writeImage(tall, path, options, metadata_);
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(spec.channelformat(0), floatExr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
    EXPECT_EQ(spec.alpha_channel, 3);
    EXPECT_EQ(spec.get_int_attribute("hashire:spp"), 4);
    EXPECT_TRUE(spec.find_attribute("worldToCamera"));
    std::vector<float> pixels(spec.image_pixels() * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
    for (int y = 0; y < tall.height(); ++y)
      for (int x = 0; x < tall.width(); ++x)
        for (int c = 0; c < 4; ++c) {
          const float got = pixels[(static_cast<std::size_t>(y) * tall.width() + x) * 4 + c], want = tall.pixel(x, y)[c];
          if (floatExr)
            ASSERT_EQ(got, want) << x << ", " << y << " channel " << c;
          else
            ASSERT_NEAR(got, want, std::abs(want) * 1e-3f) << x << ", " << y << " channel " << c;
        }
  }
  OutputOptions wrong;
  wrong.exrChannels = "rgb";
  EXPECT_THROW(validate(wrong), UserError);
}

// The lossless codecs give back exactly what the default one does; the file says which was used.
TEST_F(ImageOutput, LosslessExrCodecsGiveTheSamePixels) {
  auto read = [](const std::string& path, std::string& compression) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in);
    if (!in) return std::vector<float>{};
    compression = in->spec().get_string_attribute("compression");
    std::vector<float> pixels(in->spec().image_pixels() * static_cast<std::size_t>(in->spec().nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
    return pixels;
  };
  // Taller than one 16-row zip block and not a multiple of it, so that rows are written in pieces.
  Film tall(7, 37);
  for (int y = 0; y < tall.height(); ++y)
    for (int x = 0; x < tall.width(); ++x)
      for (int c = 0; c < Film::kChannels; ++c)
        tall.pixel(x, y)[c] = 0.37f * static_cast<float>(x * x + 3 * y + c) + 1e-3f * static_cast<float>(y * c);
  const std::string reference = (dir_ / "default.exr").string();
  writeImage(tall, reference, {}, metadata_);
  std::string defaultCodec;
  const std::vector<float> want = read(reference, defaultCodec);
  EXPECT_EQ(defaultCodec, OutputOptions{}.exrCompression.substr(0, OutputOptions{}.exrCompression.find(':')));
  for (const char* codec : {"none", "rle", "zip", "zip:9", "zips", "zips:1", "piz"}) {
    std::string name = codec;
    std::replace(name.begin(), name.end(), ':', '_');
    const std::string path = (dir_ / (name + ".exr")).string();
    OutputOptions options;
    options.exrCompression = codec;
    validate(options);
    writeImage(tall, path, options, metadata_);
    std::string got;
    EXPECT_EQ(read(path, got), want) << codec;
    EXPECT_EQ(got, std::string(codec).substr(0, std::string(codec).find(':'))) << codec;
  }
  for (const char* bad : {"zip:0", "zip:10", "zips:", "piz:1", "dwab:0", "dwaa:1001", "ZIP", "zip1", ""}) {
    OutputOptions options;
    options.exrCompression = bad;
    EXPECT_THROW(validate(options), UserError) << bad;
  }
  OutputOptions lossy;
  lossy.exrCompression = "dwaa:45";
  EXPECT_NO_THROW(validate(lossy));
}

TEST_F(ImageOutput, FloatExrKeepsFullPrecision) {
  const std::string path = (dir_ / "f.exr").string();
  writeImage(film_, path, OutputOptions{.floatExr = true}, metadata_);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  const int g = in->spec().channelindex("G");
  std::vector<float> green(5 * 3);
  ASSERT_TRUE(in->read_image(0, 0, g, g + 1, OIIO::TypeDesc::FLOAT, green.data()));
  for (int i = 0; i < 15; ++i) EXPECT_EQ(green[i], film_.pixel(i % 5, i / 5)[Film::kG]);
}

TEST_F(ImageOutput, DisplayTransferIsClampedSrgb) {
  EXPECT_EQ(encodeDisplay(0.0f, 1.0f), 0);
  EXPECT_EQ(encodeDisplay(1.0f, 1.0f), 255);
  EXPECT_EQ(encodeDisplay(7.0f, 1.0f), 255);
  EXPECT_EQ(encodeDisplay(-1.0f, 1.0f), 0);
  EXPECT_EQ(encodeDisplay(0.5f, 1.0f), 188);   // sRGB(0.5) = 0.7354
  EXPECT_EQ(encodeDisplay(0.25f, 2.0f), 188);  // one stop up
  EXPECT_EQ(encodeDisplay(0.002f, 1.0f), 7);   // linear toe: 12.92 · 0.002 · 255 = 6.6
}

// The table gives exactly what the formula gives: across [0, 2] at a stride of 4099 floats, within
// 64 floats either side of every step (located from the inverse sRGB curve), and outside [0, 1].
TEST(DisplayEncoder, MatchesEncodeDisplayExactly) {
  auto bitsOf = [](float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  auto floatOf = [](std::uint32_t b) {
    float v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  };
  for (const float ev : {0.0f, 1.0f, -1.0f, 3.7f, -12.0f, 20.0f, -20.0f}) {
    const float scale = std::exp2(ev);
    const DisplayEncoder table(scale);
    std::vector<float> probes = {-1.0f, -0.0f, 0.0f, 1e-30f, 1e30f, std::numeric_limits<float>::max()};
    for (std::uint32_t b = 0; b <= bitsOf(2.0f); b += 4099) probes.push_back(floatOf(b));
    for (int k = 0; k < 255; ++k) {
      const double e = (k + 0.5) / 255.0;
      const double linear = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
      const std::uint32_t centre = bitsOf(static_cast<float>(linear / scale));
      for (std::uint32_t b = centre - 64; b <= centre + 64; ++b) probes.push_back(floatOf(b));
    }
    int checked = 0;
    for (const float v : probes) {
      ASSERT_EQ(table(v), encodeDisplay(v, scale)) << "at " << v << " (bits " << bitsOf(v) << "), exposure " << ev;
      ++checked;
    }
    EXPECT_GT(checked, 290000);
  }
}

TEST_F(ImageOutput, PngIsEightBitDisplayRgb) {
  const std::string path = (dir_ / "frame.png").string();
  writeImage(film_, path, {}, metadata_);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  ASSERT_EQ(in->spec().nchannels, 3);
  ASSERT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> px(5 * 3 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(px[(y * 5 + x) * 3 + c], encodeDisplay(film_.pixel(x, y)[c], 1.0f));
}

TEST_F(ImageOutput, RefusesBadPathsBeforeWritingAnything) {
  EXPECT_THROW(checkOutputPath((dir_ / "a.nosuchformat").string()), UserError);
  EXPECT_THROW(checkOutputPath((dir_ / "noextension").string()), UserError);
  EXPECT_THROW(checkOutputPath(dir_.string() + "/"), UserError);
  EXPECT_THROW(writeImage(film_, (dir_ / "a.nosuchformat").string(), {}, metadata_), UserError);
  EXPECT_TRUE(files().empty());
}

// A folder that does not exist yet is made, with those above it (as Blender does).
TEST_F(ImageOutput, MakesAMissingFolder) {
  const std::string path = (dir_ / "new" / "deeper" / "a.exr").string();
  checkOutputPath(path);
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "new" / "deeper"));
  writeImage(film_, path, {}, metadata_);
  EXPECT_TRUE(std::filesystem::is_regular_file(path));
}

TEST_F(ImageOutput, ReplacesAnExistingFileWhole) {
  const std::string path = (dir_ / "frame.png").string();
  writeImage(film_, path, {}, metadata_);
  film_.pixel(0, 0)[0] = 1.0f;
  writeImage(film_, path, {}, metadata_);
  auto in = OIIO::ImageInput::open(path);
  unsigned char rgb[5 * 3];
  ASSERT_TRUE(in->read_scanline(0, 0, OIIO::TypeDesc::UINT8, rgb));
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(files(), std::vector<std::string>{"frame.png"});
}

}  // namespace
}  // namespace hashire::render
