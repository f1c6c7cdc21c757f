#include "sequence/frame_pattern.h"

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire::sequence {
namespace {

TEST(FramePattern, HashesAreZeroPaddedDigits) {
  EXPECT_EQ(expandFramePattern("out/run.####.exr", 7), "out/run.0007.exr");
  EXPECT_EQ(expandFramePattern("out/run.####.exr", 0), "out/run.0000.exr");
  EXPECT_EQ(expandFramePattern("out/run.####.exr", 12345), "out/run.12345.exr");  // wider than the field: all digits
  EXPECT_EQ(expandFramePattern("run.#.png", 7), "run.7.png");
  EXPECT_EQ(expandFramePattern("run_######.png", 42), "run_000042.png");
  EXPECT_EQ(expandFramePattern("####.exr", 3), "0003.exr");
}

TEST(FramePattern, PrintfFields) {
  EXPECT_EQ(expandFramePattern("out/run.%04d.exr", 7), "out/run.0007.exr");
  EXPECT_EQ(expandFramePattern("out/run.%06d.png", 123), "out/run.000123.png");
  EXPECT_EQ(expandFramePattern("out/run.%d.png", 123), "out/run.123.png");
  EXPECT_EQ(expandFramePattern("out/run.%04d.exr", 12345), "out/run.12345.exr");
}

TEST(FramePattern, HashesAndPrintfGiveTheSameNames) {
  for (int f : {0, 1, 9, 10, 999, 1000, 86399}) EXPECT_EQ(expandFramePattern("a/b.####.exr", f), expandFramePattern("a/b.%04d.exr", f)) << f;
}

TEST(FramePattern, CheckAcceptsOneField) {
  EXPECT_NO_THROW(checkFramePattern("out/run.####.exr"));
  EXPECT_NO_THROW(checkFramePattern("out/run.%04d.exr"));
  EXPECT_NO_THROW(checkFramePattern("out/run.%d.png"));
  EXPECT_NO_THROW(checkFramePattern("#.png"));
}

TEST(FramePattern, CheckRefusesNoFieldOrTwoNamingThePattern) {
  for (const std::string pattern :
       {"out/run.exr", "out/run.####.####.exr", "out/run.####.%04d.exr", "out/run.%04d_%04d.exr", "out/run.#_#.exr", ""}) {
    try {
      checkFramePattern(pattern);
      ADD_FAILURE() << "accepted '" << pattern << "'";
    } catch (const UserError& e) {
      EXPECT_EQ(e.where().file, pattern);
      EXPECT_EQ(e.message(), "the output pattern needs exactly one frame number field, like run.####.exr or run.%04d.exr");
    }
  }
}

TEST(SequenceSidecar, ThePatternWithoutItsFrameField) {
  EXPECT_EQ(sequenceSidecar("out/run.####.exr", ".settings.json"), "out/run.settings.json");
  EXPECT_EQ(sequenceSidecar("out/run.%04d.png", ".settings.json"), "out/run.settings.json");
  EXPECT_EQ(sequenceSidecar("out/run_####.exr", ".settings.json"), "out/run.settings.json");
  EXPECT_EQ(sequenceSidecar("out/run-%d.exr", ".log"), "out/run.log");
  EXPECT_EQ(sequenceSidecar("run.####.exr", ".settings.json"), "run.settings.json");
}

TEST(SequenceSidecar, ADotInAFolderIsNotAnExtension) {
  EXPECT_EQ(sequenceSidecar("shots.v2/run.####.exr", ".settings.json"), "shots.v2/run.settings.json");
  EXPECT_EQ(sequenceSidecar("shots.v2/run####", ".settings.json"), "shots.v2/run.settings.json");
}

TEST(SequenceSidecar, OnlyTheFrameFieldIsRemoved) {
  // The separator before the field goes with it; the rest of the name stays.
  EXPECT_EQ(sequenceSidecar("out/take_2.run.####.exr", ".settings.json"), "out/take_2.run.settings.json");
  EXPECT_EQ(sequenceSidecar("out/a.####.b.exr", ".settings.json"), "out/a.b.settings.json");
}

}  // namespace
}  // namespace hashire::sequence
