# Unit and property tests of the instruction table, decoder, encoder and disassembler.
add_executable(test_isa
  test_table_structure.cpp
  test_golden_words.cpp
  test_round_trip.cpp
  test_illegal_words.cpp
  test_encoder.cpp
  test_operand_tables.cpp
  test_disassembler.cpp
  test_docs.cpp
  coverage_table.cpp
  allocation_counter.cpp
)
target_link_libraries(test_isa PRIVATE c30_isa c30_arith c30_catch_main c30_warnings)
target_compile_definitions(test_isa PRIVATE C30_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_isa TEST_PREFIX "isa: ")
