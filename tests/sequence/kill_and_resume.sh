#!/usr/bin/env bash
# kill -9 at several moments leaves no partial frame; --resume then completes the sequence with
# files bit-identical to a clean render; a corrupted frame is rendered again.
source "$(dirname "$0")/lib.sh"
mkdir -p "$WORK/killed"
for delay in 0.3 0.9 1.7 2.6; do
  "$HASHIRE" render "$SCRIPT" -o "$WORK/killed/f.####.exr" --png "${COMMON[@]}" --resume &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  no_partial_frames "$WORK/killed" "$CLEAN"
  echo "killed after $delay s: $(find "$WORK/killed" -maxdepth 1 -name 'f.[0-9]*.exr' | wc -l) EXR frames complete"
done
# On a loaded machine the fixed delays may all fall before the first frame: kill once more when
# frames are being written, wherever the writer is.
"$HASHIRE" render "$SCRIPT" -o "$WORK/killed/f.####.exr" --png "${COMMON[@]}" --resume &
pid=$!
before=$(find "$WORK/killed" -maxdepth 1 -name 'f.[0-9]*.exr' | wc -l)
for _ in $(seq 1200); do
  [ "$(find "$WORK/killed" -maxdepth 1 -name 'f.[0-9]*.exr' | wc -l)" -ge $((before + 3)) ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
no_partial_frames "$WORK/killed" "$CLEAN"
echo "killed while writing: $(find "$WORK/killed" -maxdepth 1 -name 'f.[0-9]*.exr' | wc -l) EXR frames complete"
# A frame truncated behind our back (a disk error, a careless copy) is not "done".
# (sed reads all of sort's output: `head -1` may exit first, and with pipefail sort's SIGPIPE failed
# the script silently whenever the names outgrew one write, i.e. when every frame was done.)
victim=$(find "$WORK/killed" -maxdepth 1 -name 'f.[0-9]*.exr' | sort | sed -n 1p)
[ -n "$victim" ] || fail "no frame was written before the kills"
truncate -s 1000 "$victim"
out=$("$HASHIRE" render "$SCRIPT" -o "$WORK/killed/f.####.exr" --png --width 128 --height 72 --spp 4 --resume 2>&1) || fail "the resume failed: $out"
echo "$out"
grep -q "already done" <<<"$out" || fail "resume did not skip the finished frames"
rm -f "$WORK"/killed/.f.*.partial-*   # the temporaries the kills left (hidden, never a frame's name)
same_frames "$CLEAN" "$WORK/killed"
# Frames made with other settings are not done either: a resume at another spp redoes them all.
out=$("$HASHIRE" render "$SCRIPT" -o "$WORK/killed/f.####.exr" --frames 0-3 --width 128 --height 72 --spp 2 --resume)
grep -q "rendered 4 of frames 0-3.*4 redone" <<<"$out" || fail "resume kept frames of other settings: $out"
echo PASS
