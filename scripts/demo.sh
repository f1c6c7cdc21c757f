#!/usr/bin/env bash
# Quick start, first command: install what is missing, build, render the default demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=out/demo
mkdir -p "$out"
./build/tools/hashire render-geometry scenes/bench/pose.json -o "$out/pose.exr" -o "$out/pose.png"
echo "demo images: $(pwd)/$out/pose.png (display) and $(pwd)/$out/pose.exr (linear, with AOVs)"
