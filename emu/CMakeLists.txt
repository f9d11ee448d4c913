# emu/: the TMS320C30 itself: number formats and ALU (arith/), COFF files (coff/),
# the instruction table (isa/), the CPU (core/), the whole machine (sim/), cycle attribution (profile/), and the command-line tools (tools/).
add_subdirectory(arith)
add_subdirectory(diag)
add_subdirectory(coff)
add_subdirectory(asm)
add_subdirectory(link)
add_subdirectory(isa)
add_subdirectory(core)
add_subdirectory(periph)
add_subdirectory(sim)
add_subdirectory(profile)
add_subdirectory(tools)
add_subdirectory(bench)
