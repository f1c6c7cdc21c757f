#!/usr/bin/env bash
# SIGINT and SIGTERM: the render stops within moments, exits 128+signal, says how far it got,
# leaves no placeholder or partial file, and --resume finishes it bit-identically.
source "$(dirname "$0")/lib.sh"
for sig in INT TERM; do
  dir=$WORK/$sig
  mkdir -p "$dir"
  set +e
  "$HASHIRE" render "$SCRIPT" -o "$dir/f.####.exr" --png "${COMMON[@]}" --placeholders 2>"$dir.err" &
  pid=$!
  # Signal once the frame loop runs (its first placeholder exists): the handlers are installed by then.
  # A fixed delay raced a slow start (loaded machine, sanitizers): SIGTERM met the default action, and
  # SIGINT was lost, as a background job of a script inherits it ignored.
  for _ in $(seq 600); do
    [ -n "$(find "$dir" -maxdepth 1 -name 'f.[0-9]*')" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  sleep 0.5
  kill -s "$sig" "$pid"
  wait "$pid"
  code=$?
  set -e
  expected=$((128 + $(kill -l "$sig")))
  [ "$code" -eq "$expected" ] || fail "SIG$sig: exit code $code, expected $expected ($(cat "$dir.err"))"
  grep -q "^hashire: interrupted by SIG$sig: [0-9]* of frames 0-144 done" "$dir.err" || fail "SIG$sig message: $(cat "$dir.err")"
  [ "$(wc -l < "$dir.err")" -eq 1 ] || fail "SIG$sig: more than one line on stderr"
  [ -z "$(find "$dir" -maxdepth 1 -name '.f.*')" ] || fail "SIG$sig left temporaries: $(ls -a "$dir")"
  no_partial_frames "$dir" "$CLEAN"
  echo "SIG$sig: $(cat "$dir.err")"
  "$HASHIRE" render "$SCRIPT" -o "$dir/f.####.exr" --png "${COMMON[@]}" --resume
  same_frames "$CLEAN" "$dir"
done
echo PASS
