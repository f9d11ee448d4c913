; every line has something wrong
        ldi     r0
        ldi     r1, r2, r3, r4
        addf3   *ar0, *ar1, *ar2
        sti     r0, 5
        stf     r0, r1
        ldi     65536, r0
        ldi     -32769, r0
        lsh     *ar8, r0
        ldi     *ar0++(300), r1
        mpyf3   r0, r1, r2 || addf3 r0, r1, r5
        ldf     *ar0, r1 || sti r1, *ar0
        bogus   r1, r2
        .word   undefined_symbol + 
        .space  later
later   .set    1
        .bss    x, -1
        .align  3
        .sect   
dup:    nop
dup:    nop
        .string "unterminated
        .float  1.0e400
        ldi     'a, r0
        ldp     0x809800
        br      @0x10
        .copy   "missing.asm"
        ||      nop
        trapu   32
        .int    1/0
