#include "sequence/frame_claim.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "renderer/film.h"
#include "renderer/image_output.h"

namespace hashire::sequence {
namespace {

namespace fs = std::filesystem;

class FrameClaim : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hashire-frame-claim-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (int y = 0; y < film_.height(); ++y)
      for (int x = 0; x < film_.width(); ++x) {
        float* p = film_.pixel(x, y);
        for (int c = 0; c < render::Film::kChannels; ++c) p[c] = 0.02f * static_cast<float>((x * 7 + y * 13 + c) % 50);
        p[render::Film::kA] = 1.0f;
      }
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // A real frame as `render` writes it, stamped with `hash`.
  std::string writeFrame(const std::string& name, const std::string& hash) const {
    render::ImageMetadata meta;
    meta.strings = {{"Software", "hashire test"}, {kSettingsHashAttribute, hash}};
    render::writeImage(film_, path(name), {}, meta);
    return path(name);
  }
  std::string truncatedCopy(const std::string& from, const std::string& name) const {
    fs::copy_file(from, path(name));
    fs::resize_file(path(name), fs::file_size(from) / 2);
    return path(name);
  }
  std::string emptyFile(const std::string& name) const {
    std::ofstream(path(name)).flush();
    return path(name);
  }
  // frameIsDone, called with `stale` preset both ways, so that one that leaves it unset fails.
  static bool done(const std::vector<std::string>& paths, ExistingFrames policy, const std::string& hash, bool& stale) {
    bool staleA = true, staleB = false;
    const bool a = frameIsDone(paths, policy, hash, staleA);
    const bool b = frameIsDone(paths, policy, hash, staleB);
    EXPECT_EQ(a, b);
    EXPECT_EQ(staleA, staleB) << "stale depends on its value before the call";
    stale = staleA;
    return a;
  }

  fs::path dir_;
  render::Film film_{24, 16};
};

TEST_F(FrameClaim, ResumeKeepsACompleteImageOfTheSameSettings) {
  const std::string exr = writeFrame("f.0001.exr", "0123456789abcdef");
  bool stale = true;
  EXPECT_TRUE(done({exr}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
}

TEST_F(FrameClaim, ResumeChecksEveryFormatOfTheFrame) {
  const std::string exr = writeFrame("f.0001.exr", "0123456789abcdef");
  const std::string png = writeFrame("f.0001.png", "0123456789abcdef");
  bool stale = true;
  EXPECT_TRUE(done({exr, png}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
  // The PNG of the frame is missing: the frame is rendered again.
  EXPECT_FALSE(done({exr, path("f.0002.png")}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
  // The PNG is a truncated copy.
  const std::string broken = truncatedCopy(png, "g.0001.png");
  EXPECT_FALSE(done({exr, broken}, ExistingFrames::kResume, "0123456789abcdef", stale));
}

TEST_F(FrameClaim, ResumeRedoesAnImageOfOtherSettingsAndSaysSo) {
  const std::string exr = writeFrame("f.0001.exr", "0123456789abcdef");
  bool stale = false;
  EXPECT_FALSE(done({exr}, ExistingFrames::kResume, "fedcba9876543210", stale));
  EXPECT_TRUE(stale);
  // An image with no hash at all (not made by render) is stale too.
  render::writeImage(film_, path("plain.exr"), {}, {});
  EXPECT_FALSE(done({path("plain.exr")}, ExistingFrames::kResume, "fedcba9876543210", stale));
  EXPECT_TRUE(stale);
}

TEST_F(FrameClaim, ResumeRedoesATruncatedImage) {
  const std::string exr = writeFrame("f.0001.exr", "0123456789abcdef");
  const std::string cut = truncatedCopy(exr, "f.0002.exr");
  bool stale = true;
  EXPECT_FALSE(done({cut}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
}

TEST_F(FrameClaim, ResumeRedoesAnEmptyPlaceholderAMissingFileAndAForeignFile) {
  bool stale = true;
  EXPECT_FALSE(done({emptyFile("f.0001.exr")}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
  EXPECT_FALSE(done({path("f.0002.exr")}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
  std::ofstream(path("f.0003.exr")) << "not an image\n";
  EXPECT_FALSE(done({path("f.0003.exr")}, ExistingFrames::kResume, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
}

TEST_F(FrameClaim, KeepSkipsAnyExistingFileWhateverItHolds) {
  const std::string exr = writeFrame("f.0001.exr", "0123456789abcdef");
  bool stale = true;
  EXPECT_TRUE(done({exr}, ExistingFrames::kKeep, "fedcba9876543210", stale));
  EXPECT_FALSE(stale);
  EXPECT_TRUE(done({emptyFile("f.0002.exr")}, ExistingFrames::kKeep, "", stale));
  EXPECT_TRUE(done({truncatedCopy(exr, "f.0003.exr")}, ExistingFrames::kKeep, "", stale));
  EXPECT_FALSE(done({path("f.0004.exr")}, ExistingFrames::kKeep, "", stale));
  EXPECT_FALSE(stale);
}

TEST_F(FrameClaim, OverwriteRendersEveryFrame) {
  const std::string exr = writeFrame("f.0001.exr", "0123456789abcdef");
  bool stale = true;
  EXPECT_FALSE(done({exr}, ExistingFrames::kOverwrite, "0123456789abcdef", stale));
  EXPECT_FALSE(stale);
  EXPECT_FALSE(done({path("f.0002.exr")}, ExistingFrames::kOverwrite, "0123456789abcdef", stale));
}

TEST_F(FrameClaim, PlaceholderClaimsExclusivelyAndCleansUp) {
  const std::string frame = path("f.0001.exr");
  {
    Placeholder first;
    ASSERT_TRUE(first.claim(frame));
    ASSERT_TRUE(fs::exists(frame));
    EXPECT_EQ(fs::file_size(frame), 0u);
    Placeholder second;
    EXPECT_FALSE(second.claim(frame)) << "two processes claimed the same frame";
  }
  EXPECT_FALSE(fs::exists(frame)) << "the placeholder of a frame that was never written was left behind";
  // Free again: the next claim succeeds.
  Placeholder third;
  EXPECT_TRUE(third.claim(frame));
}

TEST_F(FrameClaim, AFailedClaimRemovesNothing) {
  const std::string frame = path("f.0001.exr");
  Placeholder owner;
  ASSERT_TRUE(owner.claim(frame));
  {
    Placeholder loser;
    EXPECT_FALSE(loser.claim(frame));
  }
  EXPECT_TRUE(fs::exists(frame)) << "the loser removed the owner's placeholder";
  // Nor an existing image that another process finished.
  const std::string other = writeFrame("f.0002.exr", "0123456789abcdef");
  {
    Placeholder late;
    EXPECT_FALSE(late.claim(other));
  }
  EXPECT_TRUE(fs::exists(other));
  EXPECT_GT(fs::file_size(other), 0u);
}

TEST_F(FrameClaim, PlaceholderReplacedByTheImageIsKept) {
  const std::string frame = path("f.0001.exr");
  {
    Placeholder claim;
    ASSERT_TRUE(claim.claim(frame));
    writeFrame("f.0001.exr", "0123456789abcdef");  // renamed over the placeholder
  }
  ASSERT_TRUE(fs::exists(frame)) << "the finished image was removed with its placeholder";
  bool stale = true;
  EXPECT_TRUE(done({frame}, ExistingFrames::kResume, "0123456789abcdef", stale));
}

TEST_F(FrameClaim, AMovedPlaceholderIsCleanedUpOnceByItsNewOwner) {
  const std::string frame = path("f.0001.exr");
  Placeholder other;
  {
    Placeholder original;
    ASSERT_TRUE(original.claim(frame));
    {
      Placeholder moved(std::move(original));
      EXPECT_TRUE(fs::exists(frame));
    }
    EXPECT_FALSE(fs::exists(frame)) << "the new owner did not clean up";
    // Another process claims the frame now; the moved-from original must not remove that claim.
    ASSERT_TRUE(other.claim(frame));
  }
  EXPECT_TRUE(fs::exists(frame)) << "the moved-from placeholder removed another's claim";
}

TEST_F(FrameClaim, AnUnclaimedPlaceholderDoesNothing) {
  const std::string frame = emptyFile("f.0001.exr");
  { Placeholder unused; }
  EXPECT_TRUE(fs::exists(frame));
}

}  // namespace
}  // namespace hashire::sequence
