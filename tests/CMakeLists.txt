# Catch2 unit tests (ctest) live beside the module they pin: tests/unit/<module>/.
# Python tests of the tools (pytest) live in tests/py and run from the Makefile.
find_package(Catch2 REQUIRED)
include(Catch)

# A Catch2 v2 main shared by every unit-test executable.
add_library(c30_catch_main STATIC unit/catch_main.cpp)
target_link_libraries(c30_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(unit/arith)
add_subdirectory(unit/coff)
add_subdirectory(unit/link)
add_subdirectory(unit/core)
add_subdirectory(unit/periph)
add_subdirectory(unit/sim)
add_subdirectory(unit/profile)
add_subdirectory(unit/host)
add_subdirectory(unit/trace)
if(TARGET c30_lab)
  add_subdirectory(unit/lab)
endif()
if(TARGET c30_cc)  # the compiler (firmware/) is built before the tests
  add_subdirectory(unit/cc)
endif()
add_subdirectory(unit/isa)

# libFuzzer targets; C30_FUZZ is declared (and its sanitizer flags set) in the
# top-level CMakeLists.txt. See docs/reliability.md.
if(C30_FUZZ)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/asm/CMakeLists.txt)
  add_subdirectory(unit/asm)
endif()
