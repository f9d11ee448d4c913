; one of each instruction format
start   absf    r1, r2
        absi    *ar3++, r0
        addc    @0x1234, r5
        addf    1.0, r0
        addi    -1, r2
        and     0ffffh, r3
        ash     -3, r4
        cmpi    5, ar0
        fix     1.5, r2
        float   -5, r3
        ldf     *+ar0(5), r1
        ldi     *-ar1(ir0), ar7
        ldiu    0x80, dp
        ldfeq   r1, r2
        lsh     r1, r0
        mpyi    *ar1++(ir1)%, r3
        or      1, r7
        stf     r1, *ar0
        sti     r1, *-ar0(3)
        push    r5
        pop     r3
        rol     r1
        rpts    10
        addi3   *ar0, r2, r3
        subi3   r1, r2, r3
        cmpi3   r1, r2
        addi3   *ar1++(ir0)b, *ar2, r0
        ldfi    *ar1, r2
        stii    r1, *ar0
        sigi
        iack    @0x20
        idle2
        lopower
        maxspeed
        nop     *ar1++
        nop
