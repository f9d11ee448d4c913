* crt0: start-up for c30cc programs (docs/c-subset.md, "Start-up and halt").
* Linked first: its .bss word is the first of .bss; crtend.asm's label is the last.
        .global _c_int00
        .global __c30_exit_code
        .global __c30_halt
        .global __c30_stack
        .ref    _main
        .ref    __c30_bss_end
        .bss    __c30_exit_code,1       ; main's return value (first word of .bss)
__c30_stack .usect ".stack",512         ; grows upward: *++SP
        .text
_c_int00:
        ldp     __c30_exit_code         ; DP = the data page for the whole program (small model)
        or      0800h,ST                ; CE: enable the instruction cache (code is usually in wait-stated memory)
        ldi     @__c30_k_stack,SP
        ldi     @__c30_k_bss,AR0        ; zero .bss
        ldi     @__c30_k_bss_end,R1
        ldi     0,R0
__c30_zero:
        cmpi    R1,AR0
        bhs     __c30_zeroed
        sti     R0,*AR0++
        b       __c30_zero
__c30_zeroed:
        call    _main
        sti     R0,@__c30_exit_code
        andn    0x2000,ST               ; GIE = 0: the branch to itself halts the emulator
__c30_halt:
        b       __c30_halt
        .data
__c30_k_stack:   .word __c30_stack
__c30_k_bss:     .word __c30_exit_code
__c30_k_bss_end: .word __c30_bss_end
