* memset for c30cc programs (string.h), linked only when a program refers to it.
* Sizes count words: char is one 32-bit word on c30cc (sizeof(char) == 1).
* c30cc convention: arguments on the stack (the first at SP-1 on entry),
* result in R0; changes R0-R2, AR0-AR2, RC, RS, RE, ST only.
        .global _memset

* void *memset(void *dst, int c, size_t n): the whole word c into n words
* (unsigned char is 32 bits here). Returns dst.
_memset:
        ldi     SP,AR0
        ldi     *-AR0(3),R2             ; n
        ldi     *-AR0(2),R1             ; c
        ldi     *-AR0(1),R0             ; dst, the result
        subi    1,R2                    ; n - 1
        bltd    memset_done             ; n = 0
        ldi     R0,AR1
        nop
        nop
        rpts    R2
        sti     R1,*AR1++
memset_done:
        rets
