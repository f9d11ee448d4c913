; includes of a name containing "fuzz" see this file again (cycle detection)
        .text
here:   ldi     1, r0
        .copy   "fuzz.asm"
        .include "other_fuzz.inc"
        .end
