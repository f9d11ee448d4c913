add_executable(test_core
  test_addressing.cpp
  test_execution.cpp
  test_control.cpp
  test_interrupts.cpp
  test_cycles.cpp
  test_handlers.cpp
  test_programs.cpp
  test_fast_path.cpp
  test_bus.cpp
  test_timing_memo.cpp
)
target_link_libraries(test_core PRIVATE c30_sim c30_asm c30_link c30_catch_main c30_warnings)
catch_discover_tests(test_core TEST_PREFIX "core: ")
target_compile_definitions(test_core PRIVATE C30_TEST_PROGRAMS="${PROJECT_SOURCE_DIR}/tests/programs")
