        .text
        .global start
start:  br      0x123456
        brd     start
        call    sub
        rptb    end
        bu      r0
loop:   bu      start
        bud     start
        beq     r1
        bned    loop
        db      ar1, start
        dbd     ar2, start
        dbne    ar3, r0
        calleq  r1
        callne  sub
        trapu   5
        trapeq  27
        swi
        retiu
        retsu
        retseq
        retine
sub:    ldi     $, r0
        b       $+2
end:    rets
        reti
        .end
