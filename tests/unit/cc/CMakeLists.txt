# c30cc: unit tests per pass and the self-checking C programs of tests/cc/.
add_library(c30_cc_diffgen STATIC diffgen.cpp)
target_include_directories(c30_cc_diffgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c30_cc_diffgen PUBLIC c30_cc c30_sim c30_arith PRIVATE c30_warnings)

add_executable(test_cc
  test_lexer.cpp
  test_parser.cpp
  test_diagnostics.cpp
  test_codegen.cpp
  test_programs.cpp
  test_differential.cpp
  test_runtime.cpp
  test_mathlib.cpp
  test_opt.cpp
  test_loops.cpp
  test_dbcond.cpp
  test_schedule.cpp)
target_link_libraries(test_cc PRIVATE c30_cc c30_cc_diffgen c30_sim c30_catch_main c30_warnings)
target_compile_definitions(test_cc PRIVATE C30CC_TEST_PROGRAMS="${PROJECT_SOURCE_DIR}/tests/cc")
catch_discover_tests(test_cc TEST_PREFIX "cc: ")

# The long differential run (thousands of programs): `ninja -C build bench_cc`.
add_executable(cc_difftest difftest_main.cpp)
target_link_libraries(cc_difftest PRIVATE c30_cc_diffgen c30_warnings)
set_target_properties(cc_difftest PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
