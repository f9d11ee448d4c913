// libFuzzer target: the strict trace reader (host/trace/reader.hpp). Input:
// a candump log, optionally followed by a NUL byte and a sidecar's JSON.
// Properties: parse_trace either returns or throws TraceError (nothing else,
// no sanitizer report); what it returns is written back by the writer's
// formatter and reads back as the same messages.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "host/trace/reader.hpp"
#include "host/trace/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  const std::string log = input.substr(0, nul);
  const std::string sidecar = nul == std::string::npos ? std::string() : input.substr(nul + 1);
  c30::trace::Trace t;
  try {
    t = c30::trace::parse_trace(log, nul == std::string::npos ? nullptr : &sidecar, "fuzz.log", "fuzz.json");
  } catch (const c30::trace::TraceError& e) {
    FUZZ_CHECK(!e.message().empty(), "a TraceError without a message");
    return 0;
  }
  // Round trip through the writer's formatter (no sidecar: cycles from timestamps).
  std::string again;
  for (const auto& m : t.messages) append_log_lines(again, m, t.info.channel, t.info.clkin_hz);
  if (t.has_sidecar) return 0;  // the sidecar's clock may not give back the same timestamps
  c30::trace::Trace u;
  try {
    u = c30::trace::parse_trace(again, nullptr, "again.log", "");
  } catch (const c30::trace::TraceError& e) {
    FUZZ_CHECK(false, std::string("the writer's output does not parse: ") + e.what());
  }
  FUZZ_CHECK(u.messages == t.messages, "the messages differ after a round trip through the writer");
  return 0;
}
