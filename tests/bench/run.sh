#!/bin/sh
# tests/bench/run.sh [BUILD]: builds the kernels at -O2 with their hand-written twins
# into one program (code and data in internal RAM) and prints each function's cycles
# (cycle mode; docs/performance.md, compiler section). main returns 0 when every
# compiled result equals the hand-written one to the bit.
set -e
here=$(dirname "$0")
bin=${1:-build}/bin
out=${TMPDIR:-/tmp}/c30_kernels.out
"$bin/c30cc" -O2 -T "$here/internal.cmd" "$here/kernels.c" "$here/kernels_hand.asm" -o "$out"
"$bin/c30run" --mode cycle --profile "$out"
