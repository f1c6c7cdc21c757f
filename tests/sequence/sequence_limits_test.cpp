#include "sequence/sequence_limits.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire::sequence {
namespace {

render::RenderSettings settings(int width, int height, int spp) {
  render::RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  return s;
}

TEST(SequenceEstimate, SamplesAreEveryCameraSample) {
  const SequenceEstimate e = estimateSequence(settings(1920, 1080, 64), 240, {"out/run.####.exr"});
  EXPECT_DOUBLE_EQ(e.samples, 1920.0 * 1080.0 * 64.0 * 240.0);
  EXPECT_DOUBLE_EQ(e.hours, e.samples / kNominalSamplesPerSecond / 3600.0);
}

TEST(SequenceEstimate, ScalesLinearlyWithFramesSamplesAndPixels) {
  const std::vector<std::string> exr = {"out/run.####.exr"};
  const SequenceEstimate base = estimateSequence(settings(640, 360, 16), 100, exr);
  ASSERT_GT(base.samples, 0.0);
  ASSERT_GT(base.diskBytes, 0.0);
  const SequenceEstimate frames = estimateSequence(settings(640, 360, 16), 300, exr);
  EXPECT_DOUBLE_EQ(frames.samples, 3.0 * base.samples);
  EXPECT_DOUBLE_EQ(frames.hours, 3.0 * base.hours);
  EXPECT_DOUBLE_EQ(frames.diskBytes, 3.0 * base.diskBytes);
  const SequenceEstimate spp = estimateSequence(settings(640, 360, 64), 100, exr);
  EXPECT_DOUBLE_EQ(spp.samples, 4.0 * base.samples);
  EXPECT_DOUBLE_EQ(spp.hours, 4.0 * base.hours);
  EXPECT_DOUBLE_EQ(spp.diskBytes, base.diskBytes) << "samples do not change the file size";
  const SequenceEstimate size = estimateSequence(settings(1280, 720, 16), 100, exr);
  EXPECT_DOUBLE_EQ(size.samples, 4.0 * base.samples);
  EXPECT_DOUBLE_EQ(size.diskBytes, 4.0 * base.diskBytes);
  const SequenceEstimate none = estimateSequence(settings(640, 360, 16), 0, exr);
  EXPECT_EQ(none.samples, 0.0);
  EXPECT_EQ(none.diskBytes, 0.0);
}

TEST(SequenceEstimate, EveryOutputFormatTakesDiskSpaceAndExrTheMost) {
  const auto s = settings(640, 360, 16);
  const SequenceEstimate exr = estimateSequence(s, 10, {"a.####.exr"});
  const SequenceEstimate png = estimateSequence(s, 10, {"a.####.png"});
  const SequenceEstimate both = estimateSequence(s, 10, {"a.####.exr", "a.####.png"});
  EXPECT_GT(png.diskBytes, 0.0);
  EXPECT_GT(exr.diskBytes, png.diskBytes);
  EXPECT_DOUBLE_EQ(both.diskBytes, exr.diskBytes + png.diskBytes);
  EXPECT_DOUBLE_EQ(both.samples, exr.samples) << "a second format is not traced again";
}

TEST(SequenceLimits, AnOrdinarySequencePasses) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(checkSequenceLimits(settings(160, 90, 4), 24, {folder + "/run.####.exr"}), "");
}

TEST(SequenceLimits, TheLimitItselfPasses) {
  // 1000 x 1000 x 1000 spp x 100000 frames is exactly 1e14 samples. The folder does not exist, so
  // there is no free-space warning either.
  EXPECT_EQ(checkSequenceLimits(settings(1000, 1000, 1000), 100000, {"no/such/folder/run.####.png"}), "");
  EXPECT_THROW(checkSequenceLimits(settings(1000, 1000, 1000), 100001, {"no/such/folder/run.####.png"}), UserError);
}

TEST(SequenceLimits, BeyondTheLimitThrowsWithTheEstimate) {
  // 1000 frames of 1080p at 65536 spp: 1.36e14 samples, 225 days at 7e6 samples/s.
  const auto s = settings(1920, 1080, 65536);
  try {
    checkSequenceLimits(s, 1000, {"out/run.####.exr"});
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(e.where().field, "sequence");
    EXPECT_EQ(std::string(e.what()),
              "sequence: 1000 frames at 1920x1080 and 65536 spp is 1.4e+14 samples, about 225 days on 2 cores and 16.6 GB of "
              "files; the limit is 1e+14 samples: lower --spp or the size, or render a --frames range");
  }
}

TEST(SequenceLimits, TheEstimateInTheMessageFollowsTheFrames) {
  const auto s = settings(1920, 1080, 65536);
  std::string twice;
  try {
    checkSequenceLimits(s, 2000, {"out/run.####.exr", "out/run.####.png"});
  } catch (const UserError& e) {
    twice = e.what();
  }
  EXPECT_NE(twice.find("2000 frames"), std::string::npos) << twice;
  EXPECT_NE(twice.find("2.7e+14 samples"), std::string::npos) << twice;
  EXPECT_NE(twice.find("about 449 days"), std::string::npos) << twice;
  EXPECT_NE(twice.find("37.3 GB of files"), std::string::npos) << twice;
}

TEST(SequenceLimits, WarnsWhenTheFilesDoNotFitTheFolder) {
  const std::filesystem::space_info small{1'000'000'000, 400'000, 300'000};  // capacity, free, available
  EXPECT_EQ(freeSpaceWarning(10, 1.2e6, "out", small), "the 10 frames need about 1 MB and 'out' has 300 kB free");
  EXPECT_EQ(freeSpaceWarning(10, 2.9e5, "out", small), "");  // fits the space available to us
}

TEST(SequenceLimits, APseudoFileSystemGetsNoWarning) {
  // /proc reports no capacity and no free space: a warning would only add a second, misleading line
  // before the probe of the folder refuses it (docs/bad-input.md, render.output_folder_proc).
  EXPECT_EQ(freeSpaceWarning(10, 1.2e6, "/proc", std::filesystem::space_info{0, 0, 0}), "");
  EXPECT_EQ(checkSequenceLimits(settings(160, 90, 1), 10, {"/proc/run.####.exr"}), "");
}

}  // namespace
}  // namespace hashire::sequence
