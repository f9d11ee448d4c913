// What each word of a SCARA mailbox message means (firmware/include/scara_protocol.h),
// for replay reports and tolerance comparisons: a name and whether it is a C30 float.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/trace/trace.hpp"

namespace c30::trace {

enum class FieldKind : uint8_t { kUnsigned, kFloat, kBits };

struct Field {
  std::string name;  // e.g. "tau[1]", "q[0]", "status"; "word 7" when the protocol does not say
  FieldKind kind = FieldKind::kUnsigned;
};

// "SAMPLE", "TORQUE", ... or "type 0x33".
std::string message_type_name(Direction d, uint32_t type);
// The meaning of word `k` of a message (`words` lets CONFIG look at its kind word).
Field message_field(Direction d, uint32_t type, const std::vector<uint32_t>& words, size_t k);
// A word as text: decimal for unsigned, 0x.. for bits, "0x.. (value)" for C30 floats.
std::string format_field_value(FieldKind kind, uint32_t word);

}  // namespace c30::trace
