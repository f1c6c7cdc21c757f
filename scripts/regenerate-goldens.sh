#!/usr/bin/env bash
# Re-renders every golden image into tests/golden/ after an intended change. Look at each one
# (and at `git diff --stat tests/golden`) before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cmake -S . -B build -DHASHIRE_REGENERATE_GOLDENS=ON >/dev/null
(cd build && ctest -R '^golden\.' --output-on-failure) || status=$?
cmake -S . -B build -DHASHIRE_REGENERATE_GOLDENS=OFF >/dev/null
exit "${status:-0}"
