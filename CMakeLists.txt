cmake_minimum_required(VERSION 3.25)
project(c30lab VERSION 0.1.0 LANGUAGES CXX)

# c30lab: a cycle-level TMS320C30 DSP-in-the-loop lab. See docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(C30_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(C30_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The c30lab._emu Python extension (pyproject.toml sets it; docs/python.md): builds
# the libraries position-independent and adds host/python, without the tests.
option(C30_PYTHON "Build the c30lab._emu Python extension (for pip install .)" OFF)
if(C30_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Every tool lands in build/bin (or <build dir>/bin).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(c30_warnings INTERFACE)
target_compile_options(c30_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict errors inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(c30_warnings INTERFACE -Wno-restrict)
endif()
if(C30_WERROR)
  target_compile_options(c30_warnings INTERFACE -Werror)
endif()
if(C30_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers (false
  # reports inside libstdc++'s <regex> and <functional>); the Release build keeps it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(c30_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (tests/fuzz, docs/reliability.md): a separate clang build dir.
# Everything is compiled with ASan+UBSan and fuzzer coverage instrumentation;
# only the fuzz targets link libFuzzer itself (-fsanitize=fuzzer).
option(C30_FUZZ "Build libFuzzer targets (needs clang)" OFF)
if(C30_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "C30_FUZZ=ON needs clang: CC=clang CXX=clang++ cmake ... -DC30_FUZZ=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
add_subdirectory(emu)
add_subdirectory(firmware)
add_subdirectory(host)
if(C30_PYTHON)
  add_subdirectory(host/python)
else()
  add_subdirectory(tests)
endif()

# Link-time optimisation for the programs whose speed users see (the lab, the
# runners, the benchmarks, the Python module): it inlines the arithmetic
# library's small functions into the instruction handlers and the bus fast
# paths into the CPU (docs/performance.md). The libraries are compiled to fat
# LTO objects, so everything else (the tests) links them the ordinary way,
# without paying for link-time code generation.
option(C30_LTO "Release builds: link-time optimisation of the tools and benchmarks" ON)
if(C30_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT C30_SANITIZE AND NOT C30_FUZZ)
  foreach(lib c30_arith c30_isa c30_core c30_periph c30_sim c30_profile c30_coff c30_plant c30_hostsim
              c30_hostlink c30_trace_io c30_trace c30_lab)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -flto=auto -ffat-lto-objects)
    endif()
  endforeach()
  foreach(exe c30run c30lab c30replay bench_emu bench_lab _emu)
    if(TARGET ${exe})
      target_compile_options(${exe} PRIVATE -flto=auto)
      target_link_options(${exe} PRIVATE -flto=auto)
    endif()
  endforeach()
endif()
