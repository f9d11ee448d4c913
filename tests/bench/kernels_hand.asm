* tests/bench/kernels_hand.asm: the benchmark kernels of kernels.c written by hand
* (c30cc's calling convention: arguments at SP-1, SP-2 on entry, result in R0;
* R0-R3, AR0-AR2 may change, the rest is saved). Each computes the same
* operations in the same order as the C, so the results agree to the bit.
        .global _hand_dot, _hand_matvec, _hand_fir, _hand_iir, _hand_divloop
        .ref    _m, _v, _mv, _h, _x, _iir_c, _iir_s, _num, _den, _quo, __divf
        .data
hk_m:   .word   _m
hk_v:   .word   _v
hk_mv:  .word   _mv
hk_h:   .word   _h
hk_x:   .word   _x
hk_num: .word   _num
hk_den: .word   _den
hk_quo: .word   _quo
        .text

* float hand_dot(const float *p, const float *q): 64 products, pipelined MAC
_hand_dot:
        ldi     sp,ar0
        ldf     0.0,r2
        ldi     *-ar0(1),ar1
        ldi     *-ar0(2),ar2
        ldf     0.0,r2                  ; (fills the AR-write-then-address slot)
        mpyf3   *ar2++,*ar1++,r0
        rpts    62
        mpyf3   *ar2++,*ar1++,r0
||      addf3   r0,r2,r2
        addf3   r0,r2,r0
        rets

* void hand_matvec(void): mv = m v, rows unrolled, each a 4-term MAC
_hand_matvec:
        ldi     @hk_m,ar1
        ldi     @hk_mv,ar0
        ldi     @hk_v,ar2
        ldf     0.0,r2
        mpyf3   *ar1++,*ar2++,r0
        rpts    2
        mpyf3   *ar1++,*ar2++,r0
||      addf3   r0,r2,r2
        addf    r0,r2
        ldi     @hk_v,ar2
        stf     r2,*ar0++
        ldf     0.0,r2
        mpyf3   *ar1++,*ar2++,r0
        rpts    2
        mpyf3   *ar1++,*ar2++,r0
||      addf3   r0,r2,r2
        addf    r0,r2
        ldi     @hk_v,ar2
        stf     r2,*ar0++
        ldf     0.0,r2
        mpyf3   *ar1++,*ar2++,r0
        rpts    2
        mpyf3   *ar1++,*ar2++,r0
||      addf3   r0,r2,r2
        addf    r0,r2
        ldi     @hk_v,ar2
        stf     r2,*ar0++
        ldf     0.0,r2
        mpyf3   *ar1++,*ar2++,r0
        rpts    2
        mpyf3   *ar1++,*ar2++,r0
||      addf3   r0,r2,r2
        addf    r0,r2
        stf     r2,*ar0
        rets

* float hand_fir(void): 32 taps
_hand_fir:
        ldi     @hk_h,ar1
        ldi     @hk_x,ar2
        ldf     0.0,r2
        mpyf3   *ar1++,*ar2++,r0
        rpts    30
        mpyf3   *ar1++,*ar2++,r0
||      addf3   r0,r2,r2
        addf3   r0,r2,r0
        rets

* float hand_iir(float in): biquad, direct form II (c = b0 b1 b2 a1 a2, s = w1 w2)
_hand_iir:
        ldi     sp,ar0
        ldf     @_iir_s,r0
        mpyf    @_iir_c+3,r0            ; a1 w1
        ldf     *-ar0(1),r2             ; in
        subf    r0,r2
        ldf     @_iir_s+1,r1
        mpyf    @_iir_c+4,r1            ; a2 w2
        subf    r1,r2                   ; w
        ldf     @_iir_c,r0
        mpyf    r2,r0                   ; b0 w
        ldf     @_iir_c+1,r3
        mpyf    @_iir_s,r3              ; b1 w1
        addf    r3,r0
        ldf     @_iir_c+2,r3
        mpyf    @_iir_s+1,r3            ; b2 w2
        addf    r3,r0                   ; y
        ldf     @_iir_s,r3
        stf     r3,@_iir_s+1
        stf     r2,@_iir_s
        rets

* void hand_divloop(void): quo[i] = num[i] / den[i], 16 calls of the runtime's __divf
_hand_divloop:
        push    ar4
        push    ar5
        push    ar6
        push    ar7
        ldi     @hk_num,ar4
        ldi     @hk_den,ar5
        ldi     @hk_quo,ar6
        ldi     15,ar7
hk_div:
        ldf     *ar4++,r0
        ldf     *ar5++,r1
        call    __divf
        stf     r0,*ar6++
        db      ar7,hk_div
        pop     ar7
        pop     ar6
        pop     ar5
        pop     ar4
        rets
