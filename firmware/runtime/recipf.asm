* recipf (1/x, a c30cc extension) for c30cc programs (math.h; docs/c-subset.md, "Runtime library"),
* linked only when a program refers to it. c30cc convention: arguments on the
* stack (the first at SP-1 on entry), result in R0; changes only caller-saved
* registers (R0-R3, AR0-AR2, ST).
* Precision (all of math.h): ADDF keeps 32-bit mantissas but MPYF reads only the
* top 24 bits of each operand, truncating; so each result is an exact main term
* plus a small correction of products, operands MPYF must see whole are first
* rounded (RND), and the result leaves through RND (STF truncates). Standard
* branches cost 4 cycles: conditions use delayed branches or conditional loads.
        .global _recipf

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

        .data
rc_c0:    .float 1.4117647409439087     ; 24/17
rc_c1:    .float 0.47058823704719543    ; 8/17
rc_max:   .word  07F7FFFFFh             ; the largest single
