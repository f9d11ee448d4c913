# bench_lab: the SCARA experiment's wall time (docs/performance.md); run by `make bench`.
add_executable(bench_lab bench_lab.cpp)
target_link_libraries(bench_lab PRIVATE c30_lab c30_warnings)
set_target_properties(bench_lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
if(TARGET bench)
  add_custom_target(bench_lab_run COMMAND bench_lab 3 DEPENDS bench_lab USES_TERMINAL)
  add_dependencies(bench bench_lab_run)
endif()
