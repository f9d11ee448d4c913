#!/usr/bin/env bash
# The default main job until the SCARA DSP-in-the-loop experiment exists:
# a short tour of the C30 number formats with c30float.
set -euo pipefail
bin=${1:-build/bin}
say() { printf '\n$ %s\n' "$*"; "$@"; }
echo "c30lab demo: TMS320C30 arithmetic, exact to TI's rules (c30float --help for more)"
say "$bin/c30float" encode 1.0 -1.0 0.1 3.14159265
say "$bin/c30float" encode --short 0.1 255.9
say "$bin/c30float" decode 0xFC4CCCCD 0x7F7FFFFF
say "$bin/c30float" decode --exact 0xFC4CCCCD
say "$bin/c30float" eval MPYF 0.1 10.0
say "$bin/c30float" eval SUBF 1.0 1.0
say "$bin/c30float" eval NORM 00:00001001
say "$bin/c30float" eval --st 0x80 ADDI 1 0x7fffffff
