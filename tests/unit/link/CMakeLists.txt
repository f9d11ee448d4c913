add_executable(test_link test_link.cpp test_multifile.cpp test_lines.cpp)
target_link_libraries(test_link PRIVATE c30_link c30_asm c30_catch_main c30_warnings)
catch_discover_tests(test_link TEST_PREFIX "link: ")
