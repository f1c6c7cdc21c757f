#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer (and LeakSanitizer) + UndefinedBehaviorSanitizer:
# clang, -DHASHIRE_SANITIZE=ON (-O1 -g1, any UB report is fatal) in build-sanitize/, which also
# holds the fuzzers (scripts/fuzz.sh). Every library, the hashire executable and every test binary
# are instrumented, so the cmake -P and bash tests that run hashire are too. ctest in
# build-sanitize/ sets ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS itself (CMakeLists.txt).
# Incremental like scripts/build.sh. CTEST_ARGS may add ctest options (e.g. "-R golden").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure-sanitize.sh
cmake --build build-sanitize --parallel "$(nproc)"
# One job more than cores: several tests wait on purpose (signals, kills, the Slurm scheduler).
ctest --test-dir build-sanitize --output-on-failure --parallel "$(($(nproc) + 1))" --timeout 900 ${CTEST_ARGS:-}
