* fir_demo.asm: a 16-tap FIR filter over 64 samples, the kind of kernel the
* 1996 controller ran every sample: circular addressing over the delay line,
* RPTS with the single-cycle MPYF3 || ADDF3 multiply-accumulate.
* Expected: y[n] = sum of h[k] * x[n-k]; with h = 1/16 and x = 1.0 from n = 0
* on, y ramps 1/16, 2/16, ... and settles at 1.0 from n = 15.
        .global start, fir, _out
        .text
start:  ldp   consts
        ldi   @pstk, sp
        ldi   @pdl, ar1          ; delay line (circular, 16 words, 16-aligned)
        ldi   @pout, ar4
        ldi   16, bk
        ldi   63, ar5            ; 64 samples
        ldf   0.0, r3
        rpts  15                 ; clear the delay line
        stf   r3, *ar1++%
next:   ldf   1.0, r4            ; input sample x[n]
        call  fir
        stf   r0, *ar4++         ; y[n]
        db    ar5, next
        br    $

* fir: R4 = new sample; returns R0 = y. Uses AR0 (taps), AR1 (delay line).
fir:    stf   r4, *ar1++%        ; newest sample in, oldest overwritten
        ldi   @ph, ar0
        ldf   0.0, r0
        ldf   0.0, r2
        rpts  15
        mpyf3 *ar0++, *ar1++%, r0
||      addf3 r0, r2, r2
        addf3 r0, r2, r0         ; the last product
        rets

consts:
pstk:   .word 0809f00h
pdl:    .word dline
pout:   .word _out
ph:     .word taps
taps:   .float 0.0625, 0.0625, 0.0625, 0.0625, 0.0625, 0.0625, 0.0625, 0.0625
        .float 0.0625, 0.0625, 0.0625, 0.0625, 0.0625, 0.0625, 0.0625, 0.0625

        .data
        .align 16
dline:  .space 16
_out:   .space 64

* Expectations checked by tests/unit/core/test_programs.cpp (both modes):
; expect _out = 0xFC000000
; expect _out+1 = 0xFD000000
; expect _out+2 = 0xFD400000
; expect _out+15 = 0x00000000
; expect _out+63 = 0x00000000
; expect AR5 = 0x00FFFFFF
