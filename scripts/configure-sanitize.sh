#!/usr/bin/env bash
# Configures build-sanitize/ (once): clang with -DHASHIRE_SANITIZE=ON, the suite and the fuzzers
# under AddressSanitizer + UndefinedBehaviorSanitizer. A folder configured with another compiler
# (CMake cannot switch one) is made again.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
if [ -f build-sanitize/CMakeCache.txt ] && ! grep -q "^CMAKE_CXX_COMPILER:.*clang++" build-sanitize/CMakeCache.txt; then
  rm -rf build-sanitize
fi
if [ ! -f build-sanitize/build.ninja ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DHASHIRE_SANITIZE=ON ${CMAKE_ARGS:-} >/dev/null
fi
