* crtend: linked last; marks the end of .bss for crt0's zeroing loop.
        .global __c30_bss_end
        .bss    __c30_bss_end,0
