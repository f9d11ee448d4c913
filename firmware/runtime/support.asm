* Support routines callable from C (firmware/include/c30.h), c30cc convention:
* arguments on the stack (the first at SP-1 on entry: no frame is made), result in R0.
        .global _c30_set_ie, _c30_get_ie, _c30_get_if, _c30_clear_if, __c30_unhandled
        .global _c30_xf_out, _c30_xf_in

* void c30_set_ie(unsigned mask): IE = mask
_c30_set_ie:
        ldi     SP,AR0
        ldi     *-AR0(1),IE
        rets
* unsigned c30_get_ie(void)
_c30_get_ie:
        ldi     IE,R0
        rets
* unsigned c30_get_if(void)
_c30_get_if:
        ldi     IF,R0
        rets
* void c30_clear_if(unsigned mask): IF &= ~mask
_c30_clear_if:
        ldi     SP,AR0
        ldi     *-AR0(1),R0
        andn    R0,IF
        rets

* void c30_xf_out(unsigned n, unsigned level): XFn (n = 0 or 1) an output
* driving level (0 or not 0). IOF (c30-facts §1.5): pin n's I/O bit is
* 1 + 4n (1 = output), its OUT bit 2 + 4n.
_c30_xf_out:
        ldi     SP,AR0
        ldi     *-AR0(1),R1
        and     1,R1
        lsh     2,R1              ; R1 = 4n: the pin's bits are 4n above XF0's
        ldi     IOF,R0
        ldi     6,R3
        lsh     R1,R3
        andn    R3,R0             ; the pin's I/O and OUT bits cleared
        ldi     2,R3
        lsh     R1,R3
        or      R3,R0             ; an output
        ldi     4,R3
        lsh     R1,R3
        ldi     *-AR0(2),R2
        ldieq   0,R3              ; level 0: OUT stays 0 (LDI set Z from the level)
        or      R3,R0
        ldi     R0,IOF
        rets
* unsigned c30_xf_in(unsigned n): XFn (n = 0 or 1) made an input; its level
* (IN bit 3 + 4n) as 0 or 1.
_c30_xf_in:
        ldi     SP,AR0
        ldi     *-AR0(1),R1
        and     1,R1
        lsh     2,R1
        ldi     2,R3
        lsh     R1,R3
        ldi     IOF,R0
        andn    R3,R0
        ldi     R0,IOF            ; an input
        addi    3,R1
        negi    R1
        ldi     IOF,R0            ; the level as the pin now reads it
        lsh     R1,R0             ; IN bit down to bit 0
        and     1,R0
        rets

* The default handler of every vector no __interrupt(N) function claims.
__c30_unhandled:
        reti
