* DSP kernels: an FIR filter (circular addressing, RPTS, MPYF3 || ADDF3),
* an FFT bit-reversal copy (RPTB, bit-reversed addressing) and a radix-2
* butterfly, a parallel dot product, and references between sections and to
* an external routine. dsp_kernels.words lists every word, derived by hand
* from the encodings in c30-facts.md §4 (not by running c30as).
        .global fir, bitrev, butterfly, dot
        .ref    ext_routine
TAPS    .set    16
        .text
fir:    ldi     TAPS,bk                 ; circular buffer of TAPS words
        ldi     @0x9800,ar0             ; samples
        ldi     @0x9810,ar1             ; coefficients
        ldf     0.0,r2
        mpyf3   *ar0++(1)%,*ar1++(1)%,r0
        rpts    TAPS-2
        mpyf3   *ar0++(1)%,*ar1++(1)%,r0
||      addf3   r0,r2,r2
        addf    r0,r2
        rets

bitrev: ldi     8,ir0                   ; N/2 for a 16-point FFT
        ldi     @0x9900,ar2
        ldi     @0x9A00,ar3
        ldi     15,rc
        rptb    copy_end
        ldf     *ar2++,r0
copy_end:
        stf     r0,*ar3++(ir0)B
        rets

butterfly:
        ldf     *ar0,r0
        addf3   *ar1,r0,r1              ; r1 = r0 + *ar1
        subf3   *ar1,r0,r2              ; r2 = r0 - *ar1
        stf     r1,*ar0++(ir0)
        stf     r2,*ar1++(ir0)
        mpyf3   *ar0++,r4,r1
||      stf     r2,*ar3++
        bu      butterfly

dot:    ldi     @0x9800,ar0
        ldi     @0x9810,ar1
        ldf     0.0,r0
        ldf     0.0,r2
        rpts    31
        mpyf3   *ar0++,*ar1++,r0
||      addf3   r0,r2,r2
        addf    r0,r2
        mpyf3   r4,r5,r1 || addf3 *ar2,*ar3,r3
        ldf     *ar0++,r1
||      ldf     *ar1++,r3
        db      ar7,dot
        bud     fir
        nop
        nop
        nop
setup:  ldp     coef
        ldi     @coef,ar4
        ldi     table,ar5               ; a bare label is a direct operand
        call    ext_routine
        b       ext_routine

        .data
coef:   .float  1.0, 0.5, -0.25
table:  .word   fir, dot+1, TAPS
        .bss    state,TAPS
