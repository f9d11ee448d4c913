// Disassembler options and spelling rules beyond the golden words.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"

using namespace c30::isa;

TEST_CASE("a symbol hook names branch targets", "[disassembler]") {
  const std::map<uint32_t, std::string> symbols{{0x000000, "start"}, {0x123456, "far_away"}};
  DisassemblyOptions options;
  options.symbols = [&](uint32_t address) {
    const auto it = symbols.find(address);
    return it == symbols.end() ? std::string() : it->second;
  };
  options.address = 6;
  CHECK(disassemble(0x6A00FFF9, options) == "BU start");
  options.address = 0x22;
  CHECK(disassemble(0x6E40FFDD, options) == "DBU AR1,start");
  CHECK(disassemble(0x62123456, options) == "CALL far_away");
  CHECK(disassemble(0x60123457, options) == "BR 0x123457");  // no symbol: the address
}

TEST_CASE("parallel pairs come as two halves for two-line listings", "[disassembler]") {
  const auto parts = disassemble_parts(decode(0xC4502120));
  CHECK(parts.first == "LDF *AR0++,R1");
  CHECK(parts.second == "LDF *AR1++,R2");
  CHECK(parts.joined() == "LDF *AR0++,R1 || LDF *AR1++,R2");
  CHECK(disassemble_parts(decode(0x08000011)).second.empty());
}

TEST_CASE("float immediates print shortest or exact", "[disassembler]") {
  DisassemblyOptions exact;
  exact.floats = FloatStyle::kExact;
  CHECK(disassemble(0x01E077FE) == "ADDF 255.9,R0");
  CHECK(disassemble(0x01E077FE, exact) == "ADDF 255.875,R0");
  CHECK(disassemble(0x01E09000) == "ADDF 0.0078,R0");  // 0.0078 reads back as 2^-7, the least positive short
  CHECK(disassemble(0x01E09000, exact) == "ADDF 0.0078125,R0");
  CHECK(disassemble(0x01E08000) == "ADDF 0.0,R0");
  CHECK(disassemble(0x0760F800) == "LDF -1.0,R0");
}

TEST_CASE("spelling of operands", "[disassembler]") {
  CHECK(disassemble(0x0C800000) == "NOP");             // register R0 is the bare form (✔ nop)
  CHECK(disassemble(0x0C800005) == "NOP R5");
  CHECK(disassemble(0x08400000) == "LDI *+AR0(0),R0"); // d = 0 is printed
  CHECK(disassemble(0x084007FF) == "LDI *+AR7(255),R0");
  CHECK(disassemble(0x0840B700) == "LDI *AR7++(IR1)%,R0");
  CHECK(disassemble(0x0840BF00) == "LDI *AR7--(IR1)%,R0");
  CHECK(disassemble(0x1A60FFFF) == "TSTB 0xFFFF,R0");  // unsigned: hex from 10 up
  CHECK(disassemble(0x1A600009) == "TSTB 9,R0");
  CHECK(disassemble(0x08608000) == "LDI -32768,R0");   // signed: decimal
  CHECK(disassemble(0x0820FFFF) == "LDI @0xFFFF,R0");
  CHECK(disassemble(0x5A1B0000) == "LDIZUF R0,RC");
  CHECK(disassemble(0x6E3FFFFF) == ".word 0x6E3FFFFF");  // DBcondD with a reserved condition
}

TEST_CASE("later-silicon words disassemble or not according to the decode options", "[disassembler]") {
  DisassemblyOptions early;
  early.decode.silicon = Silicon::kAnyC30;
  CHECK(disassemble(0x10800001) == "LOPOWER");
  CHECK(disassemble(0x10800001, early) == ".word 0x10800001");
  CHECK(disassemble(0x06000001) == "IDLE2");
  CHECK(disassemble(0x10800000) == "MAXSPEED");
}
