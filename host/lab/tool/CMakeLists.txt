find_package(CLI11 REQUIRED)
add_executable(c30lab main.cpp)
target_link_libraries(c30lab PRIVATE c30_lab CLI11::CLI11 c30_warnings)
