#!/usr/bin/env bash
# Quick start, second command: install what is missing, build, run the whole test suite; then the
# same suite built with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test-sanitize.sh), and
# a bounded fuzz run of the parsers in that build (about a minute; scripts/fuzz.sh). SANITIZE=0
# skips the sanitizer build and the fuzzers, for a quicker local run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd "${BUILD_DIR:-build}" && ctest --output-on-failure --parallel "$(($(nproc) + 1))" --timeout 600)
if [ "${SANITIZE:-1}" != 0 ]; then
  bash scripts/test-sanitize.sh
  bash scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
fi
