// checkImage decides what `render --resume` keeps: a complete image, and nothing else, whatever the
// point at which a write was cut short or a byte went bad. A broken PNG must also be judged quietly:
// handed to OIIO, libpng prints its own "libpng error: ..." line on stderr.

#include "renderer/image_check.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "renderer/film.h"
#include "renderer/image_output.h"

namespace hashire::render {
namespace {

namespace fs = std::filesystem;

class ImageCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hashire-image-check-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    Film film(24, 16);
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) {
        float* p = film.pixel(x, y);
        for (int c = 0; c < Film::kChannels; ++c) p[c] = 0.03f * static_cast<float>((x * 5 + y * 11 + c) % 30);
        p[Film::kA] = 1.0f;
      }
    ImageMetadata meta;
    meta.strings = {{"hashire:settings_hash", "0123456789abcdef"}};
    for (const char* name : {"frame.png", "frame.exr"}) writeImage(film, (dir_ / name).string(), {}, meta);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A copy of `name` cut to `bytes`.
  std::string cut(const std::string& name, std::uintmax_t bytes) const {
    const fs::path copy = dir_ / ("cut-" + name);
    fs::copy_file(dir_ / name, copy, fs::copy_options::overwrite_existing);
    fs::resize_file(copy, bytes);
    return copy.string();
  }

  fs::path dir_;
};

TEST_F(ImageCheckTest, ACompleteImageIsCompleteWithItsAttribute) {
  for (const char* name : {"frame.png", "frame.exr"}) {
    const ImageCheck check = checkImage((dir_ / name).string(), "hashire:settings_hash");
    EXPECT_TRUE(check.exists && check.complete) << name << ": " << check.problem;
    EXPECT_EQ(check.attribute, "0123456789abcdef") << name;
  }
}

TEST_F(ImageCheckTest, APngCutAnywhereIsIncompleteAndNothingIsPrinted) {
  const auto size = fs::file_size(dir_ / "frame.png");
  ASSERT_GT(size, 100u);
  for (std::uintmax_t bytes = 1; bytes < size; ++bytes) {
    ::testing::internal::CaptureStderr();
    const ImageCheck check = checkImage(cut("frame.png", bytes), "hashire:settings_hash");
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(check.complete) << "cut to " << bytes << " of " << size << " bytes";
    EXPECT_EQ(check.problem, "truncated or corrupt") << bytes;
    EXPECT_EQ(printed, "") << "cut to " << bytes << " bytes";
  }
}

TEST_F(ImageCheckTest, APngWithAnyByteChangedIsIncompleteAndNothingIsPrinted) {
  // A disk error or a careless edit inside the pixel data: every chunk's CRC catches it.
  const auto size = fs::file_size(dir_ / "frame.png");
  std::string bytes(size, '\0');
  std::ifstream(dir_ / "frame.png", std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
  for (std::size_t at = 0; at < size; at += 3) {
    std::string changed = bytes;
    changed[at] = static_cast<char>(changed[at] ^ 0x10);
    const fs::path path = dir_ / "changed.png";
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(changed.data(), static_cast<std::streamsize>(size));
    ::testing::internal::CaptureStderr();
    const ImageCheck check = checkImage(path.string(), "");
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(check.complete) << "byte " << at << " of " << size << " changed";
    EXPECT_EQ(printed, "") << "byte " << at << " changed";
  }
}

TEST_F(ImageCheckTest, AnExrCutAnywhereIsIncomplete) {
  const auto size = fs::file_size(dir_ / "frame.exr");
  for (std::uintmax_t bytes = 1; bytes < size; bytes += std::max<std::uintmax_t>(1, size / 97))  // 97 cuts
    EXPECT_FALSE(checkImage(cut("frame.exr", bytes), "").complete) << "cut to " << bytes << " of " << size << " bytes";
}

TEST_F(ImageCheckTest, AnEmptyFileIsAPlaceholderAndAMissingOneDoesNotExist) {
  EXPECT_EQ(checkImage(cut("frame.png", 0), "").problem, "empty (a placeholder)");
  const ImageCheck missing = checkImage((dir_ / "none.png").string(), "");
  EXPECT_FALSE(missing.exists || missing.complete);
}

}  // namespace
}  // namespace hashire::render
