#!/usr/bin/env bash
# Two uncoordinated processes with --no-overwrite --placeholders share one folder (Blender's farm
# idiom): together they render every frame exactly once, bit-identical to a clean render.
source "$(dirname "$0")/lib.sh"
mkdir -p "$WORK/shared"
run() { "$HASHIRE" render "$SCRIPT" -o "$WORK/shared/f.####.exr" --png --width 128 --height 72 --spp 4 --no-overwrite --placeholders; }
run > "$WORK/a.log" & a=$!
run > "$WORK/b.log" & b=$!
wait $a
wait $b
ra=$(sed -n 's/^rendered \([0-9]*\) of.*/\1/p' "$WORK/a.log")
rb=$(sed -n 's/^rendered \([0-9]*\) of.*/\1/p' "$WORK/b.log")
echo "worker a rendered $ra frames, worker b $rb"
[ $((ra + rb)) -eq 145 ] || fail "the workers rendered $ra + $rb frames, not 145 once each"
same_frames "$CLEAN" "$WORK/shared"
echo PASS
