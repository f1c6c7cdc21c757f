#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer (and LeakSanitizer) + UndefinedBehaviorSanitizer:
# g++, -DHASHIRE_SANITIZE=ON (-O1 -g, any UB report is fatal) in build-sanitize/. Every library, the
# hashire executable and every test binary are instrumented, so the cmake -P and bash tests that run
# hashire are too. ctest in build-sanitize/ sets ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS itself
# (CMakeLists.txt; LeakSanitizer suppressions for third-party libraries in scripts/sanitize/lsan.supp).
# Incremental like scripts/build.sh. CTEST_ARGS may add ctest options (e.g. "-R golden").
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=build-sanitize CMAKE_ARGS="-DHASHIRE_SANITIZE=ON ${CMAKE_ARGS:-}" bash scripts/build.sh
ctest --test-dir build-sanitize --output-on-failure --parallel "$(nproc)" --timeout 900 ${CTEST_ARGS:-}
