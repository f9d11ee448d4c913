# c30cc: unit tests per pass and the self-checking C programs of tests/cc/.
add_executable(test_cc
  test_lexer.cpp
  test_parser.cpp
  test_diagnostics.cpp
  test_codegen.cpp
  test_programs.cpp)
target_link_libraries(test_cc PRIVATE c30_cc c30_sim c30_catch_main c30_warnings)
target_compile_definitions(test_cc PRIVATE C30CC_TEST_PROGRAMS="${PROJECT_SOURCE_DIR}/tests/cc")
catch_discover_tests(test_cc TEST_PREFIX "cc: ")
