#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UndefinedBehaviorSanitizer) and runs
# each for SECONDS (default 20) on its committed seed corpus. Fails if any input crashes, hangs or
# trips a sanitizer; the offending input is left in build-fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
bash scripts/install-deps.sh
if [ ! -f build-fuzz/build.ninja ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHASHIRE_FUZZ=ON >/dev/null
fi
cmake --build build-fuzz --parallel "$(nproc)" --target fuzz_commands fuzz_script fuzz_bvh
mkdir -p build-fuzz/findings
for target in commands script bvh; do
  work=$(mktemp -d)  # new inputs go here, not into the committed seeds
  echo "fuzz: $target for ${seconds}s"
  ./build-fuzz/tests/fuzz/fuzz_$target -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
    -artifact_prefix=build-fuzz/findings/$target- -print_final_stats=1 "$work" tests/fuzz/corpus/$target 2>&1 |
    grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
  rm -rf "$work"
  if ls build-fuzz/findings/$target-* >/dev/null 2>&1; then
    echo "fuzz: $target found a failing input: $(ls build-fuzz/findings/$target-*)" >&2
    exit 1
  fi
done
echo "fuzz: nothing found"
