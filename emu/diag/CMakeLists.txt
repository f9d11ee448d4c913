# c30_diag: file:line:col diagnostics shared by the assembler, linker and compiler.
add_library(c30_diag STATIC diagnostic.cpp input_file.cpp)
target_include_directories(c30_diag PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_diag PRIVATE c30_warnings)
