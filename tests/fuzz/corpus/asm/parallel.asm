        .text
        mpyf3   *ar0, *ar1, r0
||      addf3   r4, r5, r2
        mpyf3   *ar0, r4, r0 || subf3 r5, *ar1, r2
        mpyi3   *ar0, *ar1, r1
||      subi3   r4, r5, r3
        absf    *ar0, r1
||      stf     r2, *ar1
        addf3   *ar0, r3, r1 || stf r2, *ar1
        ash3    r3, *ar0, r1 || sti r2, *ar1
        stf     r1, *ar0++ || stf r2, *ar1++
        ldf     *ar0++, r1 || ldf *ar1++, r2
        ldi     *ar0--(ir0), r1
||      ldi     *ar1++(1)%, r2
        ldf     *ar2, r3
||      stf     r4, *ar3++(ir1)
