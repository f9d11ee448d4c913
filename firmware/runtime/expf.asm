* expf for c30cc programs (math.h; docs/c-subset.md, "Runtime library"),
* linked only when a program refers to it. c30cc convention: arguments on the
* stack (the first at SP-1 on entry), result in R0; changes only caller-saved
* registers (R0-R3, AR0-AR2, ST).
* Precision (all of math.h): ADDF keeps 32-bit mantissas but MPYF reads only the
* top 24 bits of each operand, truncating; so each result is an exact main term
* plus a small correction of products, operands MPYF must see whole are first
* rounded (RND), and the result leaves through RND (STF truncates). Standard
* branches cost 4 cycles: conditions use delayed branches or conditional loads.
        .global _expf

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

        .data
ex_1oln2: .float 1.4426950216293335
ex_l1:    .float 0.6931471824645996     ; ln2 = l1 + l2 + O(2^-56)
ex_l2:    .float -1.9046542121259336e-09
ex_q0:    .float 0.4999999403953552     ; (e^r - 1 - r)/r^2 ~ Q(r)
ex_q1:    .float 0.16666515171527863
ex_q2:    .float 0.04166845604777336
ex_q3:    .float 0.00836941134184599
ex_q4:    .float 0.001381315290927887
