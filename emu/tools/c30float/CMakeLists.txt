add_executable(c30float main.cpp calculator.cpp eval_ops.cpp)
target_link_libraries(c30float PRIVATE c30_arith CLI11::CLI11 c30_warnings)
