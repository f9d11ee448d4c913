A       .set    (1 << 4) | 3
B       .set    A * -2 + ~0 ^ 0x55 & 0x77
C       .set    B / 3 % 5 - (A >> 1)
D       .equ    1011b + 10h + 17q
        .data
words   .word   A, B, C, D, words + 1, words - words, $
        .float  -1e-10, 1.5e10, 0.0, -0.0
        .ldfloat 2.5
        .text
        ldi     A + B, r0
        addf    -1.0e2, r1
        ldi     @words + 2, r2
        ldi     *+ar0(A - 19), r3
