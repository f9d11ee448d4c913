# Unit and property tests of the arithmetic library. The property tests compare
# the library with an independent exact oracle (oracle.cpp) over >= 1M random
# operands per operation (C30_PROPERTY_ITERATIONS overrides, e.g. under ASan).
add_executable(test_arith
  test_formats.cpp
  test_float_ops.cpp
  test_int_ops.cpp
  test_property.cpp
  test_branch_light.cpp
  oracle.cpp
)
target_link_libraries(test_arith PRIVATE c30_arith c30_catch_main c30_warnings)
catch_discover_tests(test_arith TEST_PREFIX "arith: ")
