#!/usr/bin/env bash
# Quick start, first command: install what is missing, build, render the default demo (a short
# script that runs, speeds up, turns, jumps and stops) to a PNG sequence with the paper's command
# box burnt in, and an MP4 of it (ffmpeg comes with scripts/install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=out/demo
mkdir -p "$out"
./build/tools/hashire render scenes/demo.txt -o "$out/demo.####.png" --width 480 --height 270 --spp 8 --burn-in \
  --movie "$out/demo.mp4"
echo "demo: $(pwd)/$out/demo.mp4 and frames $out/demo.0000.png … (scenes/demo.txt; hashire render --help for EXR, size and samples)"
