* sinf and cosf for c30cc programs (math.h; docs/c-subset.md, "Runtime library"),
* linked only when a program refers to it. c30cc convention: arguments on the
* stack (the first at SP-1 on entry), result in R0; changes only caller-saved
* registers (R0-R3, AR0-AR2, ST).
* Precision (all of math.h): ADDF keeps 32-bit mantissas but MPYF reads only the
* top 24 bits of each operand, truncating; so each result is an exact main term
* plus a small correction of products, operands MPYF must see whole are first
* rounded (RND), and the result leaves through RND (STF truncates). Standard
* branches cost 4 cycles: conditions use delayed branches or conditional loads.
        .global _sinf, _cosf

* float sinf(float x), float cosf(float x). k = nearest integer to x * 2/pi,
* r = x - k pi/2 with pi/2 = p1 + p2 + p3 + p4 (12, 12, 12 and 24 significant
* bits, within 2e-21, Cody-Waite): k p1, k p2, k p3 and x - k p1 are exact for
* |k| < 2^19, i.e. |x| < 823550 (k p4 is too small for its truncation to show).
* For 2^19 <= |k| < 2^23 (|x| < 1.3e7) a slower path: x * 2/pi to 32 bits
* (2/pi in two pieces) so that k stays right, and pi/2 in 8+8+8+8+24-bit pieces
* (exact products for k < 2^23, within 8e-20: r to ~1e-12). For
* |x * 2/pi| >= 2^23 the result is 0: no Payne-Hanek reduction (floats there are
* 1 or more apart). Then on |r| <= pi/4, z = r^2:
*   sin r = r + r z S(z)        cos r = (1 - z/2) + z^2 C(z)
* S and C: degree-2 fits (relative error 2^-27 and 2^-32). r^2 is formed as
* rh^2 + 2 rh rl (rh = rnd(r), rl = r - rh) so that 1 - z/2 is exact to 2^-31.
* Quadrant (k, plus 1 for cosf) bit 0 picks cos r, bit 1 negates.
_cosf:
        ldi     SP,AR0
        bud     sc_x
        ldi     1,AR1                   ; cos x = sin(x + pi/2)
        ldf     *-AR0(1),R0
        ldf     @sc_2opi,R1
_sinf:
        ldi     SP,AR0
        ldi     0,AR1
        ldf     *-AR0(1),R0             ; x
        ldf     @sc_2opi,R1
sc_x:
        mpyf    R0,R1
        absf    R1,R2
        cmpf    @sc_lim,R2
        bged    sc_large                ; |k| >= 2^19
        addf    0.5,R1
        fix     R1,R1                   ; k (FIX floors)
        addi    R1,AR1                  ; quadrant
        float   R1,R1                   ; exact
        ldf     @sc_p1,R2
        mpyf    R1,R2
        subf    R2,R0                   ; exact
        ldf     @sc_p2,R2
        mpyf    R1,R2
        subf    R2,R0
        ldf     @sc_p3,R2
        mpyf    R1,R2
        subf    R2,R0
        mpyf    @sc_p4,R1
        subf    R1,R0                   ; r
sc_r:
        tstb    1,AR1
        bnzd    sc_cos
        rnd     R0,R1                   ; rh
        subf3   R1,R0,R2                ; rl (exact)
        mpyf    R1,R2                   ; w = rh rl
        mpyf3   R1,R1,R3
        addf    R2,R3
        addf    R2,R3
        rnd     R3,R2                   ; z
        ldf     @sc_s2,R3
        mpyf    R2,R3
        addf    @sc_s1,R3
        mpyf    R2,R3
        addf    @sc_s0,R3
        rnd     R3
        mpyf    R2,R3
        rnd     R3                      ; z S(z)
        mpyf    R1,R3
        addf    R3,R0                   ; r + rh z S(z)
        rnd     R0
        negf    R0,R1
        tstb    2,AR1
        ldfne   R1,R0
        rets
sc_cos:
        ldf     R1,R3
        mpyf    0.5,R3
        mpyf    R1,R3
        addf    R2,R3                   ; z/2 = rh^2/2 + rh rl
        ldf     1.0,R0
        subf    R3,R0                   ; 1 - z/2
        addf    R3,R3
        rnd     R3,R2                   ; z
        ldf     @sc_c2,R3
        mpyf    R2,R3
        addf    @sc_c1,R3
        mpyf    R2,R3
        addf    @sc_c0,R3
        mpyf    R2,R3
        mpyf    R2,R3                   ; z^2 C(z)
        addf    R3,R0
        rnd     R0
        negf    R0,R1
        tstb    2,AR1
        ldfne   R1,R0
        rets
sc_large:
        cmpf    @sc_big,R2
        bge     sc_huge
        subi    R1,AR1                  ; undo the quadrant of the delay slots
        ldf     @sc_2opi,R1
        mpyf    R0,R1
        ldf     @sc_2opil,R2
        mpyf    R0,R2
        addf    R2,R1                   ; x * 2/pi to ~2^-31
        addf    0.5,R1
        fix     R1,R1
        addi    R1,AR1
        float   R1,R1
        ldf     @sc_q1,R2
        mpyf    R1,R2
        subf    R2,R0
        ldf     @sc_q2,R2
        mpyf    R1,R2
        subf    R2,R0
        ldf     @sc_q3,R2
        mpyf    R1,R2
        subf    R2,R0
        ldf     @sc_q4,R2
        mpyf    R1,R2
        subf    R2,R0
        mpyf    @sc_q5,R1
        bud     sc_r
        subf    R1,R0                   ; r
        nop
        nop
sc_huge:
        ldf     0.0,R0
        rets

        .data
sc_2opi:  .float 0.6366197466850281     ; 2/pi
sc_lim:   .float 524288.0               ; 2^19
sc_big:   .float 8388608.0              ; 2^23
sc_2opil: .float 2.5682552973194106e-08 ; 2/pi - sc_2opi
sc_q1:    .float 1.5703125              ; pi/2 = q1 + ... + q5 + 8e-20 (8-bit q1..q4)
sc_q2:    .float 0.000484466552734375
sc_q3:    .float -6.407499313354492e-07
sc_q4:    .float 9.89530235528946e-10
sc_q5:    .float 2.5633440682570896e-12
sc_p1:    .float 1.57080078125          ; pi/2 = p1 + p2 + p3 + p4 + 2e-21
sc_p2:    .float -4.453584551811218e-06
sc_p3:    .float -8.706138032721356e-10
sc_p4:    .float 6.223371969669989e-14
sc_s0:    .float -0.16666653752326965   ; (sin r - r)/r^3 ~ S(r^2)
sc_s1:    .float 0.008332131430506706
sc_s2:    .float -0.0001951086742337793
sc_c0:    .float 0.04166664555668831    ; (cos r - 1 + r^2/2)/r^4 ~ C(r^2)
sc_c1:    .float -0.0013887305976822972
sc_c2:    .float 2.4431234123767354e-05
