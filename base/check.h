#pragma once
// The two tiers of failure.
//  - UserError (base/user_error.h): a mistake in what the user gave us — a file, a field, an option.
//    Thrown at every load boundary (parsers, file readers, option checks) with where it is; the
//    command line prints it as one line and exits 2, whichever command met it.
//  - HASHIRE_CHECK: a promise inside hashire that was broken — a bug. It throws InternalError naming
//    the source line and the condition; the command line prints "internal error" and exits 1.
//    Library code checks its callers' contracts with it (a model built from inconsistent
//    parameters), never a user's input: validating that input is the loader's job.
//  - HASHIRE_DCHECK: the same, for checks too costly for inner loops. It is compiled in debug builds
//    and in the sanitized test build (HASHIRE_DCHECKS), and away in Release.

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace hashire {

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] inline void checkFailed(const char* file, int line, const char* condition, const std::string& why) {
  throw InternalError(fmt::format("{}:{}: check failed: {}: {}", file, line, condition, why));
}

}  // namespace hashire

// HASHIRE_CHECK(condition, "format {}", args...): the message says what the caller got wrong.
#define HASHIRE_CHECK(condition, ...)                                                     \
  do {                                                                                    \
    if (!(condition)) [[unlikely]]                                                        \
      ::hashire::checkFailed(__FILE__, __LINE__, #condition, ::fmt::format(__VA_ARGS__)); \
  } while (false)

#if !defined(NDEBUG) || defined(HASHIRE_DCHECKS)
#define HASHIRE_DCHECK(condition, ...) HASHIRE_CHECK(condition, __VA_ARGS__)
#else
#define HASHIRE_DCHECK(condition, ...) \
  do {                                 \
  } while (false && (condition))
#endif
