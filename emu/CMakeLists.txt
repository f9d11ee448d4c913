# emu/: the TMS320C30 itself: number formats and ALU (arith/), COFF files (coff/),
# the instruction table (isa/), and the command-line tools built on them (tools/).
add_subdirectory(arith)
add_subdirectory(diag)
add_subdirectory(coff)
add_subdirectory(link)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/isa/CMakeLists.txt)
  add_subdirectory(isa)
endif()
add_subdirectory(tools)
add_subdirectory(bench)
