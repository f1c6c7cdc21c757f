// SharedSeries: copies share chunks until one changes; a change is never seen by another copy.

#include <gtest/gtest.h>

#include "motion/timeline/shared_series.h"

namespace hashire::motion {
namespace {

SharedSeries<int, 4> counting(int n) {
  SharedSeries<int, 4> s;
  for (int i = 0; i < n; ++i) s.push_back(i);
  return s;
}

TEST(SharedSeries, KeepsValuesAcrossChunks) {
  const SharedSeries<int, 4> s = counting(10);
  ASSERT_EQ(s.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(s.back(), 9);
}

TEST(SharedSeries, ACopyChangedIsNotSeenByTheOriginal) {
  const SharedSeries<int, 4> original = counting(10);
  SharedSeries<int, 4> copy = original;
  copy.mutableAt(5) = -5;
  copy.push_back(10);
  EXPECT_EQ(original[5], 5);
  EXPECT_EQ(original.size(), 10u);
  EXPECT_EQ(copy[5], -5);
  EXPECT_EQ(copy[10], 10);
}

TEST(SharedSeries, TruncatingInsideASharedChunkThenGrowingLeavesTheOriginal) {
  const SharedSeries<int, 4> original = counting(10);
  SharedSeries<int, 4> copy = original;
  copy.truncate(6);  // inside the second chunk, which the original still holds whole
  copy.push_back(100);
  copy.push_back(101);
  EXPECT_EQ(copy.size(), 8u);
  EXPECT_EQ(copy[6], 100);
  EXPECT_EQ(copy[7], 101);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(original[static_cast<std::size_t>(i)], i);
}

TEST(SharedSeries, ResizeFillsAndTruncates) {
  SharedSeries<int, 4> s = counting(3);
  s.resize(9, 7);
  ASSERT_EQ(s.size(), 9u);
  EXPECT_EQ(s[2], 2);
  EXPECT_EQ(s[3], 7);
  EXPECT_EQ(s[8], 7);
  s.resize(2);
  EXPECT_EQ(s.size(), 2u);
  s.truncate(5);  // never grows
  EXPECT_EQ(s.size(), 2u);
  s.truncate(0);
  EXPECT_TRUE(s.empty());
  s.push_back(42);
  EXPECT_EQ(s[0], 42);
}

}  // namespace
}  // namespace hashire::motion
