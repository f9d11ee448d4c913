add_executable(c30as main.cpp)
target_link_libraries(c30as PRIVATE c30_asm c30_link c30_diag CLI11::CLI11 c30_warnings)
