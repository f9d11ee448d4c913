// FUZZ_CHECK(cond, detail): the property checks of the fuzz targets. A failed
// check prints what was expected and aborts, so libFuzzer records the input as
// a crash (crash-<sha1>) and reports it like a sanitizer finding.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace c30::fuzz {

[[noreturn]] inline void check_failed(const char* condition, const char* file, int line, const std::string& detail) {
  std::fprintf(stderr, "\n==FUZZ_CHECK failed: %s\n  at %s:%d\n  %s\n", condition, file, line, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

inline std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", static_cast<unsigned>(v));
  return buf;
}

}  // namespace c30::fuzz

#define FUZZ_CHECK(cond, detail)                                              \
  do {                                                                        \
    if (!(cond)) ::c30::fuzz::check_failed(#cond, __FILE__, __LINE__, (detail)); \
  } while (0)
