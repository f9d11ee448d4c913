# Unit and property tests of the arithmetic library.
add_executable(test_arith
  test_formats.cpp
  test_float_ops.cpp
  test_int_ops.cpp
)
foreach(f oracle.cpp test_property.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    target_sources(test_arith PRIVATE ${f})
  endif()
endforeach()
target_link_libraries(test_arith PRIVATE c30_arith c30_catch_main c30_warnings)
catch_discover_tests(test_arith TEST_PREFIX "arith: ")
