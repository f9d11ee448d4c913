add_executable(c30dis main.cpp)
target_link_libraries(c30dis PRIVATE c30_isa c30_coff c30_arith CLI11::CLI11 c30_warnings)
