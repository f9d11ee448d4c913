// Register names (c30-facts.md §1.1; GNU's spellings of the same numbers).
#include "isa/registers.hpp"

#include <array>

#include "isa/text_util.hpp"

namespace c30::isa {
namespace {

constexpr std::array<std::string_view, reg::kCount> kRegisterNames = {
    "R0",  "R1",  "R2",  "R3",  "R4",  "R5", "R6", "R7",   //
    "AR0", "AR1", "AR2", "AR3", "AR4", "AR5", "AR6", "AR7",  //
    "DP",  "IR0", "IR1", "BK",  "SP",  "ST", "IE", "IF",   //
    "IOF", "RS",  "RE",  "RC",
};

}  // namespace

std::string_view register_name(unsigned number) {
  return is_c30_register(number) ? kRegisterNames[number] : std::string_view("?");
}

std::optional<uint8_t> register_from_name(std::string_view name) {
  for (uint8_t n = 0; n < reg::kCount; ++n) {
    if (equals_ignoring_case(name, kRegisterNames[n])) return n;
  }
  // GNU as also spells the extended-precision registers F0-F7 (BU tic4x.h).
  if (name.size() == 2 && (name[0] == 'F' || name[0] == 'f') && name[1] >= '0' && name[1] <= '7') {
    return static_cast<uint8_t>(name[1] - '0');
  }
  return std::nullopt;
}

}  // namespace c30::isa
