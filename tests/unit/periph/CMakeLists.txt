add_executable(test_periph
  test_timer.cpp
  test_serial.cpp
  test_dma.cpp
)
target_link_libraries(test_periph PRIVATE c30_periph c30_catch_main c30_warnings)
catch_discover_tests(test_periph TEST_PREFIX "periph: ")
