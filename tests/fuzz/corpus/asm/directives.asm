        .title  "directives"
        .global main, _ext
        .ref    _ext
        .def    table
N       .set    16
SCALE   .equ    N*2+1
        .data
table:  .word   1, -1, 0xFFFF, N, table, _ext
        .int    SCALE
        .long   0x12345678
        .float  1.0, -0.5, 3.14159
        .single 0.1
        .ldouble 3.14159265358979
        .string "hello", 0
        .ascii  "abc"
        .align  4
        .space  3
        .bss    buffer, 32, 8
samples .usect  "work", 64
        .sect   "vectors"
        .word   main
        .text
main:   ldp     table
        ldi     @table, r0
        .nolist
        nop
        .list
        br      main
        .end
