#!/usr/bin/env bash
# A disk that fills up mid-sequence: one clear line naming the frame, exit 2, every frame under its
# name complete (byte-identical to a clean render) and no temporary left; a read-only folder is
# refused before any work. Needs root to mount small tmpfs folders; skipped (77) otherwise.
source "$(dirname "$0")/lib.sh"
if [ "$(id -u)" -ne 0 ]; then echo "SKIP: needs root to mount a small tmpfs"; exit 77; fi
full=$WORK/full readonly_dir=$WORK/readonly
mkdir -p "$full" "$readonly_dir"
mount -t tmpfs -o size=256k tmpfs "$full" 2>/dev/null || { echo "SKIP: cannot mount tmpfs here"; exit 77; }
mount -t tmpfs -o ro,size=64k tmpfs "$readonly_dir" || { umount "$full"; echo "SKIP: cannot mount tmpfs here"; exit 77; }
trap 'umount "$full" "$readonly_dir" 2>/dev/null || true' EXIT

set +e
"$HASHIRE" render "$SCRIPT" -o "$full/f.####.exr" --png "${COMMON[@]}" 2>"$WORK/full.err"
code=$?
set -e
cat "$WORK/full.err"
[ "$code" -eq 2 ] || fail "disk full: exit code $code, expected 2"
grep -q "^hashire: warning: the 145 frames need about .* free" "$WORK/full.err" || fail "no warning about the free space"
[ "$(grep -c '^hashire: error' "$WORK/full.err")" -eq 1 ] || fail "disk full: not exactly one error line"
grep -Eq "^hashire: error: $full/f\.[0-9]{4}\.(exr|png): cannot write image: .*(space|No space|write)" "$WORK/full.err" \
  || fail "disk full: unexpected message"
[ -z "$(find "$full" -maxdepth 1 -name '.*partial*')" ] || fail "disk full left temporaries: $(ls -a "$full")"
n=$(find "$full" -maxdepth 1 -name 'f.[0-9]*' | wc -l)
[ "$n" -gt 0 ] || fail "the disk filled before the first frame: make the tmpfs larger"
no_partial_frames "$full" "$CLEAN"
echo "disk full after $n complete frame files"

set +e
err=$("$HASHIRE" render "$SCRIPT" -o "$readonly_dir/f.####.exr" "${COMMON[@]}" 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] || fail "read-only folder: exit code $code"
[ "$err" = "hashire: error: $readonly_dir/f.0000.exr: output folder '$readonly_dir' is not writable: Read-only file system" ] || fail "read-only folder: '$err'"
echo PASS
