add_executable(c30ld main.cpp)
target_link_libraries(c30ld PRIVATE c30_link c30_diag CLI11::CLI11 c30_warnings)
