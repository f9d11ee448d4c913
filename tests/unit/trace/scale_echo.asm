; A stand-in SCARA controller for the trace tests: every SAMPLE (0x10, 21 words)
; gets a TORQUE (0x20): word 0 = the sample index, tau_j = gain * q_j, status 0.
; Any other message gets an ACK (0x21): the type it answers, its first word, 0.
; Tests alter the gain (the ".float 2.0" line) to make a changed firmware.
        .sect ".vectors"
        .word start
        .word host_isr            ; INT0: the mailbox
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   @mbox, ar7
        ldi   1, ie               ; EINT0
        or    2000h, st           ; GIE
wait:   idle
        br    wait
host_isr:
        ldi   *+ar7(2), r1        ; IN_TYPE
        ldi   @inw, ar0
        ldi   @outw, ar1
        cmpi  10h, r1
        bne   other
        ldi   *ar0++, r0          ; sample index
        sti   r0, *ar1++
        ldf   @gain, r2
        ldi   3, rc               ; four joints
        rptb  tau
        ldf   *ar0++(5), r3       ; q_j (words 1, 6, 11, 16)
        mpyf  r2, r3
tau:    stf   r3, *ar1++
        ldi   0, r0
        sti   r0, *ar1            ; status
        ldi   20h, r0             ; TORQUE
        sti   r0, *+ar7(5)        ; OUT_TYPE
        sti   r0, *+ar7(4)        ; IN_ACK
        ldi   6, r0
        sti   r0, *+ar7(6)        ; DOORBELL: 6 words
        reti
other:  sti   r1, *ar1            ; the type it answers
        ldi   *ar0, r0
        sti   r0, *+ar1(1)        ; its first word (0 when it has none)
        ldi   0, r0
        sti   r0, *+ar1(2)
        ldi   21h, r0             ; ACK
        sti   r0, *+ar7(5)
        sti   r0, *+ar7(4)
        ldi   3, r0
        sti   r0, *+ar7(6)        ; DOORBELL: 3 words
        reti
stk:    .word 0809f00h
mbox:   .word 0804000h
inw:    .word 0804100h
outw:   .word 0804200h
gain:   .float 2.0
