#!/usr/bin/env bash
# Builds the libFuzzer targets in the clang sanitizer build (build-sanitize/, shared with
# scripts/test-sanitize.sh: AddressSanitizer + UndefinedBehaviorSanitizer) and runs each for SECONDS
# (default 20) on its committed seed corpus, with inputs up to 256 KiB. Fails if any input crashes, hangs or trips a sanitizer;
# the offending input is left in build-sanitize/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
bash scripts/configure-sanitize.sh
cmake --build build-sanitize --parallel "$(nproc)" --target fuzz_commands fuzz_script fuzz_bvh fuzz_json
mkdir -p build-sanitize/findings
for target in commands script bvh json; do
  work=$(mktemp -d)  # new inputs go here, not into the committed seeds
  echo "fuzz: $target for ${seconds}s"
  # -max_len: inputs up to 256 KiB, beyond libFuzzer's default of the largest seed (deep nesting,
  # long scripts, whole model files), which the seeds below include.
  ./build-sanitize/tests/fuzz/fuzz_$target -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=262144 \
    -artifact_prefix=build-sanitize/findings/$target- -print_final_stats=1 "$work" tests/fuzz/corpus/$target 2>&1 |
    grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
  rm -rf "$work"
  if ls build-sanitize/findings/$target-* >/dev/null 2>&1; then
    echo "fuzz: $target found a failing input: $(ls build-sanitize/findings/$target-*)" >&2
    exit 1
  fi
done
echo "fuzz: nothing found"
