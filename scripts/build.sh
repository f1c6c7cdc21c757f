#!/usr/bin/env bash
# Installs missing packages, then configures (once) and builds hashire in Release into build/.
# Incremental: a second run rebuilds only what changed. BUILD_DIR and CMAKE_ARGS may override.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${BUILD_DIR:-build}
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >/dev/null
fi
cmake --build "$build_dir" --parallel "$(nproc)"
