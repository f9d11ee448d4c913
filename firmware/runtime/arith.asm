* Runtime arithmetic helpers called by c30cc-generated code.
* Convention (docs/c-subset.md): operands in R0 and R1, result in R0;
* they may change R0-R3, AR0 and ST (the caller-saved set), nothing else.
        .global __mpyi, __divu, __modu, __divi, __modi, __divf

* __mpyi: R0 = R0 * R1 (low 32 bits). MPYI multiplies 24-bit operands, so the
* product is built from 16-bit halves: al*bl + ((ah*bl + al*bh) << 16).
__mpyi:
        ldi     R0,R2
        and     0xFFFF,R2               ; al
        ldi     R1,R3
        and     0xFFFF,R3               ; bl
        lsh     -16,R0                  ; ah
        lsh     -16,R1                  ; bh
        mpyi    R3,R0                   ; ah*bl
        mpyi    R2,R1                   ; al*bh
        addi    R1,R0
        lsh     16,R0
        mpyi    R2,R3                   ; al*bl (16x16: exact in 24-bit MPYI)
        addi    R3,R0
        rets

* __c30_udiv: R0 = R0 / R1, R2 = R0 % R1 (unsigned, full 32-bit range), by SUBC.
* Align the divisor's top bit with the dividend's (k = msb(n) - msb(d), the msb
* read from FLOAT's exponent), then k + 1 SUBC steps leave the remainder above
* bit k and the quotient in bits k..0. SUBC must not shift a bit out, so the
* aligned divisor D stays below 2^31: for n >= 2^31 one step less is aligned and
* a first subtraction of 2D (quotient bit k + 1) runs by hand.
* Cost: 32 + k cycles (RPTS) plus the call; n < d: 8. Division by zero gives
* quotient 0xFFFFFFFF and remainder = the dividend. Changes R0-R3, AR0, RC, RS, RE, ST.
        .global __c30_udiv
__c30_udiv:
        ldi     R1,R1
        beq     __c30_udiv_by0          ; d = 0
        cmpi    R1,R0
        blo     __c30_udiv_small        ; n < d: q = 0
        ldi     R1,R1
        blt     __c30_udiv_one          ; d >= 2^31 and n >= d: q = 1
        float   R1,R2
        pushf   R2
        pop     R3
        ash     -24,R3                  ; msb(d), 0..30
        ldi     30,R2                   ; n >= 2^31: align one bit lower
        ldi     R0,R0
        blt     __c30_udiv_align
        float   R0,R2
        pushf   R2
        pop     R2
        ash     -24,R2                  ; msb(n)
__c30_udiv_align:
        subi    R3,R2                   ; k
        lsh     R2,R1                   ; D = d << k < 2^31
        ldi     R1,R3
        lsh     1,R3                    ; 2D
        ldi     0,AR0                   ; quotient bit k + 1
        cmpi    R3,R0
        blo     __c30_udiv_steps
        subi    R3,R0
        ldi     1,AR0
__c30_udiv_steps:
        rpts    R2
        subc    R1,R0                   ; k + 1 steps
        addi    1,R2                    ; s = k + 1
        negi    R2,R3
        lsh3    R3,R0,R3                ; remainder = R0 >> s
        subi3   AR0,R3,R1
        lsh     R2,R1                   ; (remainder - top) << s
        subi    R1,R0                   ; quotient = low s bits + top << s
        ldi     R3,R2
        rets
__c30_udiv_small:
        ldi     R0,R2
        ldi     0,R0
        rets
__c30_udiv_one:
        subi3   R1,R0,R2
        ldi     1,R0
        rets
__c30_udiv_by0:
        ldi     R0,R2
        ldi     -1,R0
        rets

__divu:
        br      __c30_udiv              ; its RETS returns to our caller
__modu:
        call    __c30_udiv
        ldi     R2,R0
        rets

* Signed: divide the magnitudes; the quotient is negative when the signs differ,
* the remainder has the sign of the dividend (C99 truncation).
__divi:
        ldi     R0,R3
        xor     R1,R3                   ; sign of the quotient in bit 31
        push    R3
        absi    R0
        absi    R1
        call    __c30_udiv
        pop     R3
        cmpi    0,R3
        bge     __divi_done
        negi    R0
__divi_done:
        rets
__modi:
        push    R0                      ; sign of the remainder = sign of the dividend
        absi    R0
        absi    R1
        call    __c30_udiv
        ldi     R2,R0
        pop     R3
        cmpi    0,R3
        bge     __modi_done
        negi    R0
__modi_done:
        rets

* __divf: R0 = R0 / R1 (float), within 1 ulp of single precision (nearly always
* correctly rounded) and exact when the quotient is a single (1/0.5 = 2).
* Both operands are brought to [1,2) by their exponents (a = a' 2^ea,
* |b| = m 2^eb), so no intermediate can overflow or underflow: y ~ 1/m from
* 24/17 - 8/17 m (within 1/17) and two Newton-Raphson steps y = y(2 - m y)
* (to ~1.2e-5); then q = rnd(a' y), the remainder a' - q m with m split into
* rnd(m) + rest (m may have 32 bits: a register operand), q + remainder * y,
* rounded to single by RND; times 2^(ea - eb) in two halves (MPYF saturates an
* overflow, flushes an underflow to 0). a / 0 saturates like an overflow: the
* largest single or -2^128, by a's sign; 0 / 0 = 0.
* 60 cycles (docs/performance.md).
__divf:
        ldf     R0,R0
        beqd    __divf_done             ; 0 / b = 0 (the slots keep R0)
        ldi     R0,R2
        xor     R1,R2                   ; bit 31: the sign of the quotient (of a when b = 0)
        absf    R0,R3                   ; |a|
        ldf     R1,R1
        beqd    __divf_by0
        absf    R1                      ; |b|
        pushf   R3
        pop     R0                      ; the word of |a|
        push    R2
        pushf   R1
        pop     R2
        ash     -24,R0
        ash     -24,R2
        subi    R2,R0
        push    R0                      ; k = ea - eb
        lde     1.0,R3                  ; a' in [1,2)
        lde     1.0,R1                  ; m in [1,2)
        rnd     R1,R0                   ; mh
        subf    R0,R1                   ; ml = m - mh (exact)
        pushf   R1                      ; MPYF reads 24 bits of it: a single keeps them
        ldf     @__divf_c1,R2
        mpyf    R0,R2
        subrf   @__divf_c0,R2           ; y0
        mpyf3   R2,R0,R1
        subrf   2.0,R1
        mpyf    R1,R2                   ; y1
        mpyf3   R2,R0,R1
        subrf   2.0,R1
        mpyf    R1,R2                   ; y2 ~ 1/m
        mpyf3   R2,R3,R1
        rnd     R1                      ; q
        mpyf    R1,R0
        subrf   R3,R0                   ; a' - q mh
        popf    R3
        mpyf    R1,R3
        subf    R3,R0                   ; - q ml
        mpyf    R2,R0
        addf    R0,R1
        rnd     R1,R0                   ; a'/m, rounded: in [0.5, 2]
        pop     R1                      ; k
        ldi     R1,R2
        ash     -1,R2                   ; k1 = floor(k/2)
        subi    R2,R1                   ; k2 = k - k1: both in [-127, 127]
        lsh     24,R1
        lsh     24,R2
        push    R1
        popf    R1
        push    R2
        popf    R2
        mpyf    R2,R0
        mpyf    R1,R0                   ; exact unless out of range
        negf    R0,R1
        pop     R2                      ; the sign word (POP sets N)
        ldflt   R1,R0
__divf_done:
        rets
__divf_by0:
        ldi     R2,R2                   ; the sign of a (a != 0 here)
        ldfu    @__divf_max,R0          ; LDFcond keeps the flags
        ldflt   @__divf_negmax,R0
        rets

        .data
__divf_c0:      .float 1.4117647409439087       ; 24/17
__divf_c1:      .float 0.47058823704719543      ; 8/17
__divf_max:     .word  07F7FFFFFh               ; the largest single
__divf_negmax:  .word  07F800000h               ; the most negative (-2^128), as overflow saturates
