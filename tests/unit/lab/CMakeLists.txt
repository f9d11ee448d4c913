add_executable(test_lab test_config.cpp test_gains.cpp test_link.cpp test_paper_cases.cpp)
target_link_libraries(test_lab PRIVATE c30_lab c30_catch_main c30_warnings)
catch_discover_tests(test_lab TEST_PREFIX "lab: ")
