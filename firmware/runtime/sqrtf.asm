* sqrtf for c30cc programs (math.h; docs/c-subset.md, "Runtime library"),
* linked only when a program refers to it. c30cc convention: arguments on the
* stack (the first at SP-1 on entry), result in R0; changes only caller-saved
* registers (R0-R3, AR0-AR2, ST).
* Precision (all of math.h): ADDF keeps 32-bit mantissas but MPYF reads only the
* top 24 bits of each operand, truncating; so each result is an exact main term
* plus a small correction of products, operands MPYF must see whole are first
* rounded (RND), and the result leaves through RND (STF truncates). Standard
* branches cost 4 cycles: conditions use delayed branches or conditional loads.
        .global _sqrtf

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

        .data
sq_a0:    .float 1.3353995084762573     ; 1/sqrt(m) ~ a0 + a1 m + a2 m^2 on [1,4)
sq_a1:    .float -0.41065213084220886
sq_a2:    .float 0.05120179057121277
