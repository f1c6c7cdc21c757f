#!/usr/bin/env bash
# Quick start, second command: install what is missing, build, run the whole test suite, then a
# bounded fuzz run of the parsers (about a minute; scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd "${BUILD_DIR:-build}" && ctest --output-on-failure --parallel "$(nproc)" --timeout 600)
bash scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
