find_package(CLI11 REQUIRED)
add_executable(c30replay main.cpp)
target_link_libraries(c30replay PRIVATE c30_trace c30_coff CLI11::CLI11 c30_warnings)
