# Benchmarks (Google Benchmark). Not part of the test run: `cmake --build build --target bench`
# builds and runs them; figures are recorded in docs/performance.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: the bench target is disabled (apt install libbenchmark-dev)")
  return()
endif()
add_executable(bench_arith bench_arith.cpp)
target_link_libraries(bench_arith PRIVATE c30_arith benchmark::benchmark c30_warnings)
set_target_properties(bench_arith PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_executable(bench_emu bench_emu.cpp)
target_link_libraries(bench_emu PRIVATE c30_sim c30_asm c30_link benchmark::benchmark c30_warnings)
set_target_properties(bench_emu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_executable(bench_isa bench_isa.cpp)
target_link_libraries(bench_isa PRIVATE c30_asm c30_isa benchmark::benchmark c30_warnings)
add_executable(roundtrip_sweep roundtrip_sweep.cpp)
target_link_libraries(roundtrip_sweep PRIVATE c30_asm c30_isa c30_warnings)
set_target_properties(bench_isa roundtrip_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

set(C30_SWEEP_WORDS 100000000 CACHE STRING "random words in the bench target's round-trip sweep")
set(C30_BENCHES bench_arith bench_emu bench_isa roundtrip_sweep)
if(TARGET bench_isa)
  list(APPEND C30_BENCHES bench_isa)
endif()
add_custom_target(bench
  COMMAND bench_arith --benchmark_min_time=0.5
  COMMAND bench_emu --benchmark_min_time=1
  COMMAND bench_isa --benchmark_min_time=0.5
  COMMAND roundtrip_sweep ${C30_SWEEP_WORDS}
  DEPENDS ${C30_BENCHES}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Running benchmarks (figures: docs/performance.md)")
