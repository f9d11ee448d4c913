; A stand-in SCARA firmware for the unexpected-reply test (test_link.cpp):
; every SAMPLE gets its TORQUE (index, four zero words, status 0), but
; sample 2 gets it twice, sample 3 also an ACK, and sample 4 a TORQUE
; numbered 9 (a sample not posted yet). Anything else gets an ACK (the type
; it answers, its first word, code 0).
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
        cmpi  10h, r1
        bne   other
        ldi   *ar0, r4            ; the sample index
        sti   r4, *+ar7(4)        ; IN_ACK
        cmpi  4, r4
        bne   normal
        ldi   9, r4               ; sample 4: numbered 9
normal: call  torque
        cmpi  2, r4
        calleq torque             ; sample 2: twice
        cmpi  3, r4
        bne   done
        ldi   10h, r1
        call  ack                 ; sample 3: an ACK too
done:   reti
torque: ldi   @outw, ar1
        sti   r4, *ar1++
        ldi   0, r0
        rpts  4
        sti   r0, *ar1++          ; tau0-3, status
        ldi   20h, r0             ; TORQUE
        sti   r0, *+ar7(5)        ; OUT_TYPE
        ldi   6, r0
        sti   r0, *+ar7(6)        ; DOORBELL: 6 words
        rets
other:  sti   r1, *+ar7(4)        ; IN_ACK (IN_TYPE is in r1)
        call  ack
        reti
ack:    ldi   @outw, ar1
        sti   r1, *ar1            ; the type it answers
        ldi   *ar0, r0
        sti   r0, *+ar1(1)        ; its first word
        ldi   0, r0
        sti   r0, *+ar1(2)        ; code 0: accepted
        ldi   21h, r0             ; ACK
        sti   r0, *+ar7(5)
        ldi   3, r0
        sti   r0, *+ar7(6)        ; DOORBELL: 3 words
        rets
stk:    .word 0809f00h
mbox:   .word 0804000h
inw:    .word 0804100h
outw:   .word 0804200h
