// A libFuzzer-ready entry point: assembles arbitrary bytes as a source file
// (includes resolve to nothing), then writes the object and the listing. It
// must never crash, hang or read out of bounds, whatever the input.
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* d, size_t n) { return c30::as::fuzz_assemble(d, n); }
#pragma once

#include <cstddef>
#include <cstdint>

namespace c30::as {

int fuzz_assemble(const uint8_t* data, std::size_t size);

}  // namespace c30::as
