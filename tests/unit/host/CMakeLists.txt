add_executable(test_host
  test_scara.cpp test_drive.cpp test_sensor.cpp test_integrators.cpp test_trajectory.cpp)
target_link_libraries(test_host PRIVATE c30_hostsim c30_plant c30_catch_main c30_warnings)
catch_discover_tests(test_host TEST_PREFIX "host: ")
