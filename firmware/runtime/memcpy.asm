* memcpy for c30cc programs (string.h), linked only when a program refers to it.
* Sizes count words: char is one 32-bit word on c30cc (sizeof(char) == 1).
* c30cc convention: arguments on the stack (the first at SP-1 on entry),
* result in R0; changes R0-R2, AR0-AR2, RC, RS, RE, ST only.
        .global _memcpy

* void *memcpy(void *dst, const void *src, size_t n): RPTS over a parallel
* LDI || STI, one word per cycle; the arguments are read before the ARs are
* written (an AR written just before it addresses memory stalls 2 cycles).
* Returns dst. Cycles: docs/performance.md.
_memcpy:
        ldi     SP,AR0
        ldi     *-AR0(3),R1             ; n
        ldi     *-AR0(2),R2             ; src
        ldi     *-AR0(1),R0             ; dst, the result
        ldi     R2,AR1
        subi    2,R1                    ; n - 2: the repeat count of the pairs
        bltd    memcpy_short
        ldi     R0,AR2
        nop
        ldi     *AR1++,R2               ; word 0 (harmless when n = 0)
        rpts    R1
        ldi     *AR1++,R2               ; loads word i + 1 while storing word i
||      sti     R2,*AR2++
        sti     R2,*AR2                 ; the last word
        rets
memcpy_short:
        cmpi    -1,R1                   ; n = 1?
        bne     memcpy_done
        sti     R2,*AR2
memcpy_done:
        rets
