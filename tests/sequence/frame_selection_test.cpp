#include "sequence/frame_selection.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire::sequence {
namespace {

// The error's field and whole text, or "(no error)".
template <typename F>
std::pair<std::string, std::string> errorOf(F f) {
  try {
    f();
  } catch (const UserError& e) {
    return {e.where().field, e.what()};
  }
  return {"", "(no error)"};
}

TEST(FrameRange, EmptyTextIsTheWholeScript) {
  const FrameRange r = parseFrameRange("", 47);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 47);
  EXPECT_EQ(r.count(), 48);
}

TEST(FrameRange, InclusiveRanges) {
  const FrameRange r = parseFrameRange("10-19", 47);
  EXPECT_EQ(r.first, 10);
  EXPECT_EQ(r.last, 19);
  EXPECT_EQ(r.count(), 10);
  const FrameRange one = parseFrameRange("5-5", 47);
  EXPECT_EQ(one.first, 5);
  EXPECT_EQ(one.count(), 1);
  const FrameRange last = parseFrameRange("0-47", 47);
  EXPECT_EQ(last.count(), 48);
}

TEST(FrameRange, CountOfAnEmptyRangeIsZero) {
  EXPECT_EQ((FrameRange{5, 4}).count(), 0);
  EXPECT_EQ((FrameRange{5, -10}).count(), 0);
}

TEST(FrameRange, BadTextsNameTheOption) {
  for (const std::string text : {"5-2", "x", "-1-3", "3-", "-3", "3-7x", " 3-7", "3 - 7", "3..7", "3-+7", "+3-7", "3-7-9", "99999999999-3"}) {
    const auto [field, what] = errorOf([&] { parseFrameRange(text, 47); });
    EXPECT_EQ(field, "--frames") << text;
    EXPECT_EQ(what, "--frames: expected A-B with 0 <= A <= B (got '" + text + "')") << text;
  }
}

TEST(FrameRange, BeyondTheScriptSaysHowManyFramesThereAre) {
  const auto [field, what] = errorOf([] { parseFrameRange("40-48", 47); });
  EXPECT_EQ(field, "--frames");
  EXPECT_EQ(what, "--frames: the script has frames 0-47 (got '40-48')");
}

TEST(Chunk, EmptyTextIsTheWhole) {
  const Chunk c = parseChunk("");
  EXPECT_EQ(c.index, 0);
  EXPECT_EQ(c.count, 1);
}

TEST(Chunk, IndexOverCount) {
  const Chunk c = parseChunk("3/16");
  EXPECT_EQ(c.index, 3);
  EXPECT_EQ(c.count, 16);
  EXPECT_EQ(parseChunk("0/1").count, 1);
  EXPECT_EQ(parseChunk("99999/100000").index, 99999);
}

TEST(Chunk, BadTextsNameTheOption) {
  for (const std::string text : {"4/4", "5/4", "1/0", "0/0", "x", "-1/4", "1/-4", "/4", "1/", "1/4 ", "1 /4", "1/4/2", "1:4", "0/100001", "1.5/4"}) {
    const auto [field, what] = errorOf([&] { parseChunk(text); });
    EXPECT_EQ(field, "--chunk") << text;
    EXPECT_EQ(what, "--chunk: expected I/N with 0 <= I < N <= 100000 (got '" + text + "')") << text;
  }
}

// Chunks 0..N-1 of a range, checked for being an exact, ordered, contiguous partition whose sizes
// differ by at most one, with empty chunks only (and exactly N - count of them) when N > count.
void expectPartition(const FrameRange& range, int n) {
  SCOPED_TRACE(testing::Message() << "frames " << range.first << "-" << range.last << " in " << n << " chunks");
  int next = range.first, total = 0, smallest = 1 << 30, largest = -1, empty = 0;
  for (int i = 0; i < n; ++i) {
    const FrameRange c = chunkOf(range, Chunk{i, n});
    ASSERT_EQ(c.first, next) << "chunk " << i << " does not start where the previous ended";
    ASSERT_GE(c.last, c.first - 1) << "chunk " << i;
    ASSERT_GE(c.first, range.first);
    ASSERT_LE(c.last, range.last);
    next = c.last + 1;
    total += c.count();
    smallest = std::min(smallest, c.count());
    largest = std::max(largest, c.count());
    empty += c.count() == 0 ? 1 : 0;
  }
  EXPECT_EQ(next, range.last + 1) << "the chunks do not reach the end";
  EXPECT_EQ(total, range.count());
  EXPECT_LE(largest - smallest, 1);
  EXPECT_EQ(empty, n > range.count() ? n - range.count() : 0);
}

TEST(ChunkOf, AnyNPartitionsAnyRange) {
  for (int first : {0, 1, 7, 1000})
    for (int count = 0; count <= 40; ++count)
      for (int n = 1; n <= 45; ++n) expectPartition(FrameRange{first, first + count - 1}, n);
}

TEST(ChunkOf, TheDocumentedFormula) {
  // README: frames first + ⌊I·count/N⌋ to first + ⌊(I+1)·count/N⌋ − 1.
  const FrameRange range{10, 34};  // 25 frames
  const int expected[4][2] = {{10, 15}, {16, 21}, {22, 27}, {28, 34}};
  for (int i = 0; i < 4; ++i) {
    const FrameRange c = chunkOf(range, Chunk{i, 4});
    EXPECT_EQ(c.first, expected[i][0]) << i;
    EXPECT_EQ(c.last, expected[i][1]) << i;
  }
}

TEST(ChunkOf, MoreChunksThanFramesGivesEmptyChunks) {
  const FrameRange range{0, 2};
  int empty = 0;
  for (int i = 0; i < 5; ++i) empty += chunkOf(range, Chunk{i, 5}).count() == 0 ? 1 : 0;
  EXPECT_EQ(empty, 2);
  EXPECT_EQ(chunkOf(FrameRange{0, -1}, Chunk{0, 1}).count(), 0);
}

TEST(ChunkOf, TheLongestScriptInTheMostChunksDoesNotOverflow) {
  // An hour at 240 fps (the script limits) in kMaxChunks parts: I·count reaches 8.6e10.
  expectPartition(FrameRange{0, 3600 * 240}, kMaxChunks);
  expectPartition(FrameRange{0, 3600 * 240}, 7);
}

TEST(ChunkOf, TheWholeIsOneChunk) {
  const FrameRange c = chunkOf(FrameRange{3, 9}, Chunk{});
  EXPECT_EQ(c.first, 3);
  EXPECT_EQ(c.last, 9);
}

}  // namespace
}  // namespace hashire::sequence
