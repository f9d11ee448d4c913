* fabsf for c30cc programs (math.h; docs/c-subset.md, "Runtime library"),
* linked only when a program refers to it. c30cc convention: arguments on the
* stack (the first at SP-1 on entry), result in R0; changes only caller-saved
* registers (R0-R3, AR0-AR2, ST).
        .global _fabsf

* float fabsf(float x): ABSF is exact (|-2^128| saturates to the largest single).
_fabsf:
        ldi     SP,AR0
        absf    *-AR0(1),R0
        rets
