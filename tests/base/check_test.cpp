// The bug tier: a broken promise names its source line and condition, and is not a UserError (the
// command line exits 1 for it, 2 for a user's mistake).
#include "base/check.h"

#include <gtest/gtest.h>

#include "base/user_error.h"

namespace hashire {
namespace {

TEST(Check, ABrokenPromiseNamesItsLineAndCondition) {
  const int frames = 3;
  try {
    HASHIRE_CHECK(frames == 4, "expected {} frames", 4);
    FAIL() << "no throw";
  } catch (const UserError&) {
    FAIL() << "a bug must not look like a user's mistake";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("check_test.cpp:"), std::string::npos) << what;
    EXPECT_NE(what.find("check failed: frames == 4: expected 4 frames"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(HASHIRE_CHECK(frames == 3, "never"));
}

TEST(Check, DebugChecksRunWhereTheBuildAsksForThem) {
  int evaluated = 0;
  const auto broken = [&] { return ++evaluated < 0; };
#if !defined(NDEBUG) || defined(HASHIRE_DCHECKS)
  EXPECT_THROW(HASHIRE_DCHECK(broken(), "a debug check"), InternalError);
  EXPECT_EQ(evaluated, 1);
#else
  EXPECT_NO_THROW(HASHIRE_DCHECK(broken(), "a debug check"));
  EXPECT_EQ(evaluated, 0);  // compiled away: not even evaluated
#endif
}

}  // namespace
}  // namespace hashire
