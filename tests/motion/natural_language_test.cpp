#include <gtest/gtest.h>
TEST(NaturalLanguage, Pending) { GTEST_SKIP() << "being written"; }
