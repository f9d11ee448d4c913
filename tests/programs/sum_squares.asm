* Integer sum of squares 1..20 with RPTB and MPYI, then FLOAT and a divide
* by 4 through MPYF 0.25: 2870 -> 717.5.
        .global start
        .text
start:  ldi   0, r0
        ldi   1, r1
        ldi   19, rc
        rptb  body
        mpyi3 r1, r1, r2
        addi  r2, r0
body:   addi  1, r1
        float r0, r3
        mpyf  0.25, r3
        br    $
; expect R0 = 0x00000B36
; expect R3 = 09:33600000
