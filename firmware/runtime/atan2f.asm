* atan2f for c30cc programs (math.h; docs/c-subset.md, "Runtime library"),
* linked only when a program refers to it. c30cc convention: arguments on the
* stack (the first at SP-1 on entry), result in R0; changes only caller-saved
* registers (R0-R3, AR0-AR2, ST); R4 and R5 are saved and restored.
* Precision (all of math.h): ADDF keeps 32-bit mantissas but MPYF reads only the
* top 24 bits of each operand, truncating; so each result is an exact main term
* plus a small correction of products, operands MPYF must see whole are first
* rounded (RND), and the result leaves through RND (STF truncates). Standard
* branches cost 4 cycles: conditions use delayed branches or conditional loads.
        .global _atan2f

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
        ldf     @at_r1,R2
        mpyf    R1,R2
        subrf   @at_r0,R2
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
at_r0:    .float 1.4117647409439087     ; 24/17
at_r1:    .float 0.47058823704719543    ; 8/17
