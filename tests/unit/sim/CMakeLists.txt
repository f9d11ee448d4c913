add_executable(test_sim test_mailbox.cpp test_batches.cpp test_dma_conflicts.cpp test_load.cpp)
target_link_libraries(test_sim PRIVATE c30_sim c30_asm c30_link c30_catch_main c30_warnings)
catch_discover_tests(test_sim TEST_PREFIX "sim: ")
