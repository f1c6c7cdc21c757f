#include "motion/bvh/bvh.h"

#include <gtest/gtest.h>

TEST(Bvh, Placeholder) { GTEST_SKIP() << "being written"; }
