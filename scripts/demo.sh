#!/usr/bin/env bash
# Quick start, first command: install what is missing, build, render the default demo (a short
# script that runs, speeds up, turns, jumps and stops) to a PNG sequence.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=out/demo
mkdir -p "$out"
./build/tools/hashire render scenes/demo.txt -o "$out/demo.####.png" --width 480 --height 270 --spp 8
echo "demo frames: $(pwd)/$out/demo.0000.png … (scenes/demo.txt; hashire render --help for EXR, size and samples)"
