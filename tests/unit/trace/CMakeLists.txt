find_package(ZLIB REQUIRED)  # the .log.gz test writes one
add_executable(test_trace test_format.cpp test_reader.cpp test_replay.cpp)
target_link_libraries(test_trace PRIVATE c30_trace ZLIB::ZLIB c30_asm c30_link c30_catch_main c30_warnings)
target_compile_definitions(test_trace PRIVATE C30_TRACE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
catch_discover_tests(test_trace TEST_PREFIX "trace: ")
