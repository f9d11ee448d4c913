add_executable(test_lab test_config.cpp test_gains.cpp test_link.cpp test_paper_cases.cpp)
target_link_libraries(test_lab PRIVATE c30_lab c30_asm c30_link c30_catch_main c30_warnings)
target_compile_definitions(test_lab PRIVATE C30_LAB_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
catch_discover_tests(test_lab TEST_PREFIX "lab: ")
