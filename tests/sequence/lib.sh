# Shared by the sequence tests: a short render, and comparisons against a clean reference.
set -euo pipefail
HASHIRE=$1
SOURCE=$2
WORK=$3
CLEAN=${4:-}  # the clean render of the whole sequence (the sequence.reference fixture), to compare with
SCRIPT=$SOURCE/scenes/commands/stop.txt   # 145 frames: start, run, stop
COMMON=(--width 128 --height 72 --spp 4 -q)
rm -rf "$WORK"
mkdir -p "$WORK"

fail() { echo "FAIL: $*" >&2; exit 1; }

# reference DIR: the whole sequence, rendered once without interruption (EXR + PNG).
reference() {
  mkdir -p "$1"
  "$HASHIRE" render "$SCRIPT" -o "$1/f.####.exr" --png "${COMMON[@]}"
}

# same_frames A B: every frame file of A is in B with the same bytes, and the counts match.
same_frames() {
  local a=$1 b=$2 n=0
  for f in "$a"/f.[0-9]*.exr "$a"/f.[0-9]*.png; do
    cmp -s "$f" "$b/$(basename "$f")" || fail "$(basename "$f") differs from the clean render"
    n=$((n + 1))
  done
  local m
  m=$(find "$b" -maxdepth 1 -name 'f.[0-9]*' | wc -l)
  [ "$n" -eq "$m" ] || fail "$b has $m frame files, the clean render $n"
  echo "$n frame files identical"
}

# no_partial_frames DIR REFERENCE: every file under a frame's name is complete, i.e. byte-identical
# to the clean render's (a partial or empty file cannot be); temporaries are hidden
# (.f.NNNN.partial-PID.exr) and never take a frame's name.
no_partial_frames() {
  for f in "$1"/f.[0-9]*; do
    [ -e "$f" ] || continue
    cmp -s "$f" "$2/$(basename "$f")" || fail "$(basename "$f") is partial or wrong ($(stat -c %s "$f") bytes)"
  done
}

if [ -n "$CLEAN" ] && [ ! -f "$CLEAN/f.0144.png" ]; then
  fail "no clean render in $CLEAN: the sequence.reference test makes it"
fi
