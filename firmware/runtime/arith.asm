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

* __divf: R0 = R0 / R1 (float), within 1 ulp of single precision and exact
* when the quotient is a single (1/0.5 = 2). Newton-Raphson on x ~ 1/|b|:
* x0 = 1.5 * 2^(-e-1) for |b| = m * 2^e, then x = x * (2 - |b| * x) five
* times (MPYF reads 24-bit mantissas: x converges to ~2^-23). Then one
* correction with the remainder: q = rnd(a * x), r = a - q * |b|, q + r * x,
* rounded to single by RND. About 45 cycles (docs/performance.md).
__divf:
        push    R1                      ; bit 31 = the sign of b
        pushf   R0                      ; the dividend
        absf    R1,R2                   ; R2 = |b|
        pushf   R2
        pop     R3                      ; R3 = single-precision word of |b|
        ash     -24,R3                  ; exponent e
        negi    R3
        subi    1,R3                    ; -e-1
        ash     24,R3
        ldi     0x40,R0
        lsh     16,R0                   ; mantissa .5 (bit 22)
        or      R0,R3
        push    R3
        popf    R3                      ; x0
        ldi     4,AR0
__divf_loop:
        mpyf3   R3,R2,R0                ; |b| * x
        subrf   2.0,R0                  ; 2 - |b| * x
        mpyf    R0,R3                   ; x = x * (2 - |b| * x)
        db      AR0,__divf_loop
        popf    R0                      ; a
        mpyf3   R3,R0,R1                ; q = a * x
        rnd     R1                      ; q with a 24-bit mantissa: what MPYF reads of it
        mpyf    R1,R2                   ; q * |b|
        subrf   R0,R2                   ; r = a - q * |b|
        mpyf    R3,R2                   ; r * x
        addf    R2,R1                   ; q + r * x
        rnd     R1,R0                   ; to the nearest single
        pop     R1                      ; the sign word of b
        cmpi    0,R1
        bge     __divf_done
        negf    R0
__divf_done:
        rets
