* Support routines callable from C (firmware/include/c30.h), c30cc convention:
* arguments on the stack (the first at SP-1 on entry: no frame is made), result in R0.
        .global _c30_set_ie, _c30_get_ie, _c30_get_if, _c30_clear_if, __c30_unhandled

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

* The default handler of every vector no __interrupt(N) function claims.
__c30_unhandled:
        reti
