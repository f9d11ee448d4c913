* math.h for c30cc programs (docs/c-subset.md, "Runtime library"): sqrtf,
* recipf, sinf, cosf, expf, atan2f, fabsf. Linked only when a program calls one.
* c30cc convention: arguments on the stack (the first at SP-1 on entry), the
* result in R0; R0-R3, AR0-AR2, ST, RC/RS/RE may change, R4-R7 are saved.
*
* Precision on the C30: ADDF/SUBF keep 32-bit mantissas but MPYF reads only
* the top 24 bits of each operand (truncating). So every function is built as an
* exactly computed main term plus a small correction: the MPYF errors then
* only touch the correction. Operands that MPYF must see whole are first
* rounded with RND (half the error of truncation, and unbiased). Results are
* rounded to single with RND, so storing them (STF truncates) keeps the value.
* A standard branch costs 4 cycles: tests use delayed branches (their 3 slots
* do work that is harmless on the other path) or conditional loads.
* Accuracy and cycles: docs/c-subset.md and docs/performance.md.
        .global _sqrtf, _recipf, _sinf, _cosf, _expf, _atan2f, _fabsf

* float fabsf(float x): ABSF is exact (|-2^128| saturates to the largest single).
_fabsf:
        ldi     SP,AR0
        absf    *-AR0(1),R0
        rets

* float sqrtf(float x). x = m * 2^(2k) with m in [1,4): y ~ 1/sqrt(m) from a
* quadratic (2.4% off), two Newton-Raphson steps y = y(1.5 - (m/2)y^2) (to
* ~1e-6), then s = rnd(m*y) and the residual correction s + (m - s^2) * y/2,
* computed to ~2^-29, rounded; times 2^k. sqrtf(x <= 0) = 0 (no NaN on the C30).
_sqrtf:
        ldi     SP,AR0
        ldf     *-AR0(1),R0
        bled    sqrt_le0
        pushf   R0
        pop     R1                      ; the single word: exponent e in bits 31-24
        ldi     R1,AR1
        ash     -25,AR1                 ; k = floor(e / 2)
        lsh     7,R1
        lsh     -7,R1                   ; exponent field = e & 1: m in [1,4)
        push    R1
        popf    R1                      ; m
        ldf     @sq_a2,R3
        mpyf    R1,R3
        addf    @sq_a1,R3
        mpyf    R1,R3
        addf    @sq_a0,R3               ; y0
        ldf     R1,R2
        mpyf    0.5,R2                  ; h = m/2 (exact)
        mpyf3   R3,R3,R0
        mpyf    R2,R0
        subrf   1.5,R0
        mpyf    R0,R3                   ; y1
        mpyf3   R3,R3,R0
        mpyf    R2,R0
        subrf   1.5,R0
        mpyf    R0,R3                   ; y2 ~ 1/sqrt(m)
        mpyf3   R3,R1,R0
        rnd     R0                      ; s
        mpyf3   R0,R0,R2
        subrf   R1,R2                   ; m - s^2 (exact to 2^-31)
        mpyf    0.5,R3
        mpyf    R3,R2
        addf    R2,R0
        rnd     R0                      ; sqrt(m), rounded
        ldi     AR1,R1
        lsh     24,R1
        push    R1
        popf    R1                      ; 2^k
        mpyf    R1,R0
        rets
sqrt_le0:
        ldf     0.0,R0
        rets

* float recipf(float x) = 1/x. |x| = m * 2^e, m in [1,2): y0 = 24/17 - 8/17 m
* (within 1/17), two Newton-Raphson steps y = y(2 - m y) (to ~1.2e-5), then
* q = rnd(y) and q + (1 - q m) y, rounded; times 2^-e. recipf(0) = the
* largest single (0x7F7FFFFF).
_recipf:
        ldi     SP,AR0
        ldf     *-AR0(1),R0
        beqd    recip_0
        absf    R0,R1
        pushf   R1
        pop     AR1
        lde     1.0,R1                  ; m
        ldf     @rc_c1,R2
        mpyf    R1,R2
        subrf   @rc_c0,R2               ; y0
        mpyf3   R2,R1,R3
        subrf   2.0,R3
        mpyf    R3,R2                   ; y1
        mpyf3   R2,R1,R3
        subrf   2.0,R3
        mpyf    R3,R2                   ; y2 ~ 1/m
        rnd     R2,R3                   ; q
        mpyf    R3,R1
        subrf   1.0,R1                  ; 1 - q m (exact to 2^-31)
        mpyf    R2,R1
        addf    R3,R1
        rnd     R1                      ; 1/m, rounded
        ldi     AR1,R2
        ash     -24,R2
        negi    R2
        lsh     24,R2
        push    R2
        popf    R2                      ; 2^-e (e = -128 cannot occur: x != 0)
        mpyf    R2,R1                   ; exact, or underflow to 0 for |x| > 2^127
        negf    R1,R2                   ; exact
        ldf     R0,R0
        ldfge   R1,R0
        ldflt   R2,R0
        rets
recip_0:
        ldf     @rc_max,R0
        rets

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

* float expf(float x). x is clamped to [-100, 100] (beyond, the result has
* saturated or flushed to 0 anyway). k = nearest integer to x/ln2, r = x - k ln2
* (ln2 in 23 + 24 bits, k*L1 exact), |r| <= 0.347, exp r = 1 + (r + z Q(r)),
* z = r^2 as in sinf, Q a degree-4 fit of (e^r - 1 - r)/r^2 (relative error of
* e^r 2^-27.6). Rounded, then times 2^k1 and 2^k2 (k1 + k2 = k, each within
* the exponent range): MPYF saturates overflow to the largest single and
* flushes underflow to 0.
_expf:
        ldi     SP,AR0
        ldf     *-AR0(1),R0
        cmpf    100.0,R0
        ldfgt   100.0,R0
        cmpf    -100.0,R0
        ldflt   -100.0,R0
        ldf     @ex_1oln2,R1
        mpyf    R0,R1
        addf    0.5,R1
        fix     R1,R1                   ; k
        ldi     R1,AR1
        float   R1,R2
        ldf     @ex_l1,R3
        mpyf    R2,R3
        subf    R3,R0                   ; exact
        mpyf    @ex_l2,R2
        subf    R2,R0                   ; r
        rnd     R0,R1                   ; rh
        subf3   R1,R0,R2
        mpyf    R1,R2                   ; rh rl
        mpyf    R1,R1
        addf    R2,R1
        addf    R2,R1
        rnd     R1,R2                   ; z
        ldf     @ex_q4,R3
        mpyf    R0,R3
        addf    @ex_q3,R3
        mpyf    R0,R3
        addf    @ex_q2,R3
        mpyf    R0,R3
        addf    @ex_q1,R3
        mpyf    R0,R3
        addf    @ex_q0,R3
        rnd     R3
        mpyf    R2,R3                   ; z Q(r)
        addf    R3,R0
        addf    1.0,R0
        rnd     R0                      ; e^r
        ldi     AR1,R1
        ash     -1,R1                   ; k1
        subi3   R1,AR1,R2               ; k2 = k - k1
        lsh     24,R1
        lsh     24,R2
        push    R1
        popf    R1
        push    R2
        popf    R2
        mpyf    R1,R0
        mpyf    R2,R0
        rets

* float atan2f(float y, float x). a = |y|, b = |x|, both scaled by 2^-E so that
* max(a, b) is in [1, 2) (exact; keeps the division in range). Then
*   a <= b tan(pi/8):   t = atan(a/b)
*   a <= b tan(3pi/8):  t = pi/4 + atan((a-b)/(a+b))
*   else:               t = pi/2 - atan(b/a)
* with the quotient u = n/d kept unrounded (Newton-Raphson as in recipf, the
* remainder n - q d with d split in rnd(d) + rest: ~2^-29), and on |u| <= 0.4143
* atan u = u + uh z P(z), P a degree-4 fit (2^-29.7). x < 0: t = pi - t;
* y < 0: -t. atan2f(0, x) = 0 for x >= 0, pi for x < 0 (no signed zero).
_atan2f:
        ldi     SP,AR0
        push    R4
        pushf   R4
        push    R5
        absf    *-AR0(1),R0             ; a
        bzd     at_axis
        pushf   R5
        absf    *-AR0(2),R1             ; b
        ldf     R0,R2
        cmpf    R1,R2
        ldflt   R1,R2                   ; max(a, b)
        pushf   R2
        pop     R3
        ash     -24,R3
        negi    R3
        lsh     24,R3
        push    R3
        popf    R3                      ; 2^-E
        mpyf    R3,R0
        mpyf    R3,R1
        subf3   R1,R0,R2                ; n = a - b (exact)
        addf3   R1,R0,R3                ; d = a + b (exact)
        ldi     1,AR1                   ; the middle octant unless:
        ldf     @at_t8,R4
        mpyf    R1,R4
        cmpf    R4,R0
        ldfle   R0,R2                   ; n = a, d = b
        ldfle   R1,R3
        ldile   0,AR1
        ldf     @at_t38,R4
        mpyf    R1,R4
        cmpf    R4,R0
        ldfgt   R1,R2                   ; n = b, d = a
        ldfgt   R0,R3
        ldigt   2,AR1
        ldf     R2,R0                   ; n
        rnd     R3,R4                   ; dh
        subf3   R4,R3,R5                ; dl = d - dh (exact)
        ldf     R4,R1
        lde     1.0,R1                  ; m
        ldf     @rc_c1,R2
        mpyf    R1,R2
        subrf   @rc_c0,R2
        mpyf3   R2,R1,R3
        subrf   2.0,R3
        mpyf    R3,R2
        mpyf3   R2,R1,R3
        subrf   2.0,R3
        mpyf    R3,R2                   ; ~1/m
        pushf   R4
        pop     R3
        ash     -24,R3
        negi    R3
        lsh     24,R3
        push    R3
        popf    R3
        mpyf    R3,R2                   ; y ~ 1/dh
        mpyf3   R2,R0,R1
        rnd     R1                      ; q
        mpyf3   R1,R4,R3
        subrf   R0,R3                   ; n - q dh
        mpyf    R1,R5
        subf    R5,R3                   ; - q dl
        mpyf    R2,R3
        addf3   R3,R1,R0                ; u = q + (n - q d) y
        rnd     R0,R1                   ; uh
        subf3   R1,R0,R2
        mpyf    R1,R2
        mpyf3   R1,R1,R3
        addf    R2,R3
        addf    R2,R3
        rnd     R3,R2                   ; z = u^2
        ldf     @at_a4,R3
        mpyf    R2,R3
        addf    @at_a3,R3
        mpyf    R2,R3
        addf    @at_a2,R3
        mpyf    R2,R3
        addf    @at_a1,R3
        mpyf    R2,R3
        addf    @at_a0,R3
        rnd     R3
        mpyf    R2,R3
        rnd     R3
        mpyf    R1,R3
        addf    R3,R0                   ; atan u
        negf    R0,R3
        cmpi    1,AR1                   ; LT: t = atan u; EQ: pi/4 + atan u; GT: pi/2 - atan u
        ldfgt   R3,R0
        ldfu    0.0,R1
        ldfu    0.0,R2
        ldfeq   @at_pi4l,R1
        ldfeq   @at_pi4h,R2
        ldfgt   @at_pi2l,R1
        ldfgt   @at_pi2h,R2
        addf    R1,R0
        addf    R2,R0
at_quad:
        negf    R0,R1
        addf    @at_pil,R1
        addf    @at_pih,R1              ; pi - t
        ldf     *-AR0(2),R2
        ldflt   R1,R0                   ; x < 0
        rnd     R0
        negf    R0,R1
        ldf     *-AR0(1),R2
        ldflt   R1,R0                   ; y < 0
        popf    R5
        pop     R5
        popf    R4
        pop     R4
        rets
at_axis:
        bud     at_quad                 ; y = 0: t = 0 (the slots of BZD pushed R5)
        ldf     0.0,R0
        nop
        nop
        .data
* Every constant below is exactly the single written (24 significant bits).
sq_a0:    .float 1.3353995084762573     ; 1/sqrt(m) ~ a0 + a1 m + a2 m^2 on [1,4)
sq_a1:    .float -0.41065213084220886
sq_a2:    .float 0.05120179057121277
rc_c0:    .float 1.4117647409439087     ; 24/17
rc_c1:    .float 0.47058823704719543    ; 8/17
rc_max:   .word  07F7FFFFFh             ; the largest single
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
ex_1oln2: .float 1.4426950216293335
ex_l1:    .float 0.6931471824645996     ; ln2 = l1 + l2 + O(2^-56)
ex_l2:    .float -1.9046542121259336e-09
ex_q0:    .float 0.4999999403953552     ; (e^r - 1 - r)/r^2 ~ Q(r)
ex_q1:    .float 0.16666515171527863
ex_q2:    .float 0.04166845604777336
ex_q3:    .float 0.00836941134184599
ex_q4:    .float 0.001381315290927887
at_t8:    .float 0.4142135679721832     ; tan(pi/8)
at_t38:   .float 2.4142136573791504     ; tan(3pi/8)
at_a0:    .float -0.3333331346511841    ; (atan u - u)/u^3 ~ P(u^2)
at_a1:    .float 0.19998377561569214
at_a2:    .float -0.14241616427898407
at_a3:    .float 0.10578671842813492
at_a4:    .float -0.06037690490484238
at_pi4h:  .float 0.7853981852531433     ; pi/4 = hi + lo + O(2^-50)
at_pi4l:  .float -2.1855694143368964e-08
at_pi2h:  .float 1.5707963705062866
at_pi2l:  .float -4.371138828673793e-08
at_pih:   .float 3.1415927410125732
at_pil:   .float -8.742277657347586e-08
