#pragma once
// The whole hashire command line as a function, so that main() is one call and the bad-input corpus
// (tests/cli) can run hundreds of cases in one process instead of paying a process start for each
// (half a second while hashire linked OpenImageIO's 260 shared libraries, which it now loads only for
// its first image, renderer/image_library.h; still about 0.13 s of CPU under ASan).

namespace hashire::tools {

constexpr int kUserError = 2;      // a mistake in the input: one line on stderr
constexpr int kInternalError = 1;  // a bug or an environment failure

// Parses argv, runs the subcommand and returns the process exit code. Every error is one line on
// stderr; nothing is thrown.
int runCommandLine(int argc, char** argv);

}  // namespace hashire::tools
