#!/usr/bin/env bash
# `make demo`: the toolchain tour:
# the C30 arithmetic with c30float, then a 16-tap FIR filter assembled,
# linked and run on the cycle-level emulator with its cycle budget.
set -euo pipefail
bin=${1:-build/bin}
out=${2:-build/demo}
mkdir -p "$out"
say() { printf '\n$ %s\n' "$*"; "$@"; }
echo "c30lab demo: TMS320C30 arithmetic and toolchain (see README.md)"
say "$bin/c30float" encode 1.0 -1.0 0.1 3.14159265
say "$bin/c30float" eval MPYF 0.1 10.0
say "$bin/c30float" eval SUBF 1.0 1.0
say "$bin/c30as" -o "$out/fir_demo.out" tests/programs/fir_demo.asm
say "$bin/c30run" "$out/fir_demo.out" --stats --profile --dump _out:4 --dump 0x80984F \
    --chrome-trace "$out/fir_demo.trace.json" --folded "$out/fir_demo.folded"
echo
echo "Chrome/Perfetto trace: $out/fir_demo.trace.json   flame-graph stacks: $out/fir_demo.folded"
