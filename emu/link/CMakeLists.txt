# c30_link: the linker engine behind c30ld (and c30as's one-step mode).
add_library(c30_link STATIC command_file.cpp linker.cpp map_file.cpp)
target_include_directories(c30_link PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_link PUBLIC c30_coff c30_diag PRIVATE c30_warnings)
