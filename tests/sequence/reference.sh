#!/usr/bin/env bash
# The clean render every sequence test compares with: the whole sequence once, without interruption
# (a CTest fixture, so that the four tests do not each render it again).
source "$(dirname "$0")/lib.sh"
reference "$WORK"
[ -f "$WORK/f.0144.png" ] || fail "the clean render has no frame 144"
echo PASS
