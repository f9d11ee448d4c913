# Unit, golden and property tests of the assembler (emu/asm).
add_executable(test_asm
  test_lexer.cpp
  test_golden_words.cpp
  test_round_trip.cpp
  test_errors.cpp
  test_programs.cpp
  test_object.cpp
  test_lines.cpp
)
target_compile_definitions(test_asm PRIVATE C30_ASM_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/asm")
target_link_libraries(test_asm PRIVATE c30_asm c30_isa c30_coff c30_link c30_catch_main c30_warnings)
catch_discover_tests(test_asm TEST_PREFIX "asm: ")
