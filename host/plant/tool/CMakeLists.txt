find_package(CLI11 REQUIRED)
add_executable(scara_dynamics main.cpp)
target_link_libraries(scara_dynamics PRIVATE c30_plant CLI11::CLI11 c30_warnings)
