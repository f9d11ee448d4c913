add_executable(c30run main.cpp debugger.cpp profiler.cpp run_report.cpp)
target_link_libraries(c30run PRIVATE c30_sim CLI11::CLI11 c30_warnings)
