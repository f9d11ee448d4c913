add_executable(test_coff test_coff.cpp test_lines.cpp)
target_link_libraries(test_coff PRIVATE c30_coff c30_catch_main c30_warnings)
catch_discover_tests(test_coff TEST_PREFIX "coff: ")
