# libFuzzer targets (docs/reliability.md). Configured only with -DC30_FUZZ=ON in
# a clang build directory; the top-level CMakeLists.txt then compiles all code
# with -fsanitize=fuzzer-no-link,address,undefined, and the targets below add
# -fsanitize=fuzzer (libFuzzer's main) at link time. Binaries land in bin/.
#
#   CC=clang CXX=clang++ cmake -S . -B /tmp/fuzz-build -G Ninja -DC30_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build /tmp/fuzz-build --target fuzz      # or: tests/fuzz/run.sh
function(c30_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE c30_warnings)
endfunction()

# (1) COFF reader/writer.
c30_fuzz_target(fuzz_coff fuzz_coff.cpp)
target_link_libraries(fuzz_coff PRIVATE c30_coff)
set(c30_fuzz_targets fuzz_coff)

# (2) Instruction decoder/disassembler/encoder: by word, and by row + operands.
if(TARGET c30_isa)
  c30_fuzz_target(fuzz_decode fuzz_decode.cpp)
  target_link_libraries(fuzz_decode PRIVATE c30_isa)
  c30_fuzz_target(fuzz_encode fuzz_encode.cpp)
  target_link_libraries(fuzz_encode PRIVATE c30_isa)
  list(APPEND c30_fuzz_targets fuzz_decode fuzz_encode)

  # Regenerates the seed corpora (coff, decode, encode) from scratch.
  add_executable(c30_fuzz_seeds make_seeds.cpp)
  target_link_libraries(c30_fuzz_seeds PRIVATE c30_coff c30_isa c30_warnings)
endif()

# (3) The assembler: built only once emu/asm exists as a library and exposes its
# fuzz entry point (asm/fuzz.hpp); until then fuzz_asm.cpp is simply not built.
if(TARGET c30_asm AND EXISTS ${PROJECT_SOURCE_DIR}/emu/asm/fuzz.hpp)
  c30_fuzz_target(fuzz_asm fuzz_asm.cpp)
  target_link_libraries(fuzz_asm PRIVATE c30_asm)
  list(APPEND c30_fuzz_targets fuzz_asm)
else()
  message(STATUS "c30 fuzz: no c30_asm library with asm/fuzz.hpp yet; fuzz_asm is not built")
endif()

# (4) The strict trace reader (host/trace).
if(TARGET c30_trace_io)
  c30_fuzz_target(fuzz_trace fuzz_trace.cpp)
  target_link_libraries(fuzz_trace PRIVATE c30_trace_io)
  list(APPEND c30_fuzz_targets fuzz_trace)
endif()

add_custom_target(fuzz DEPENDS ${c30_fuzz_targets})
