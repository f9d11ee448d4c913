// Words that are not C30 instructions are reported illegal, with the reason.
#include <catch2/catch.hpp>

#include <string>

#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"
#include "isa/foreign_encodings.hpp"

using namespace c30::isa;

namespace {

void check_illegal(uint32_t word, IllegalReason reason, FieldError field = FieldError::kNone) {
  INFO("word 0x" << std::hex << word);
  const DecodedInstruction d = decode(word);
  CHECK_FALSE(d.legal());
  CHECK(d.illegal == reason);
  CHECK(d.field_error == field);
  CHECK(!describe_illegal(d).empty());
}

}  // namespace

TEST_CASE("C4x-only encodings are illegal and named", "[illegal]") {
  struct Case {
    uint32_t word;
    const char* form;
  };
  const Case cases[] = {
      {0x30000000, "type-2"},          {0x3FFFFFFF, "type-2"},   // 3-operand with immediates (§4.5)
      {0x28800000, ""},                                          // T opcode 0x11: unassigned
      {0xF0000000, "TOIEEE || STF"},   {0xF2C2C1C0, "FRIEEE || STF"},
      {0xF4000000, ""},                {0xFE000000, ""},         // op||store 11010-11111
      {0x1E880001, "LDA"},             {0x1D000001, "RCPF"},     {0x1B800000, "TOIEEE"},
      {0x1C000000, "FRIEEE"},          {0x1C800000, "RSQRF"},
      {0xB0000000, "byte"},            {0x90000000, ""},         // MPY||ADD op 0100: unassigned
      {0x63000010, "LAJ"},             {0x65000010, "RPTBD"},    {0x70200001, "LAJcond"},
      {0x74800000, "LATcond"},         {0x78200000, "RETIcondD"}, {0x79000000, "register"},
      {0x68600000, "BcondAT"},         {0x6AA00005, "BcondAF"},  {0x76000000, "LDEP"},
  };
  for (const auto& c : cases) {
    INFO("word 0x" << std::hex << c.word);
    const DecodedInstruction d = decode(c.word);
    CHECK_FALSE(d.legal());
    CHECK(d.illegal == IllegalReason::kNoSuchInstruction);
    CHECK(std::string(foreign_form(c.word)).find(c.form) != std::string::npos);
    CHECK(disassemble(d) == disassemble(c.word));
  }
  // STI with an immediate source is the C4x STIK; on the C30 it is STI with a forbidden mode.
  const DecodedInstruction stik = decode(0x15600005);
  CHECK(stik.illegal == IllegalReason::kBadOperand);
  CHECK(stik.field_error == FieldError::kModeNotAllowed);
  REQUIRE(stik.resembles != nullptr);
  CHECK(stik.resembles->mnemonic == "STI");
  CHECK(describe_illegal(stik) == "STI: operand 2: addressing mode not allowed in this operand (C4x STIK (STI with an immediate))");
}

TEST_CASE("reserved register numbers 0x1C-0x1F are illegal", "[illegal]") {
  for (uint32_t r = 0x1C; r <= 0x1F; ++r) {
    check_illegal(0x08000000 | r, IllegalReason::kBadOperand, FieldError::kReservedRegister);        // LDI src
    check_illegal(0x08000000 | r << 16, IllegalReason::kBadOperand, FieldError::kReservedRegister);  // LDI dst
    check_illegal(0x21000000 | r, IllegalReason::kBadOperand, FieldError::kReservedRegister);        // ADDI3 src2
    check_illegal(0x21000000 | r << 8, IllegalReason::kBadOperand, FieldError::kReservedRegister);   // ADDI3 src1
    check_illegal(0x68000000 | r, IllegalReason::kBadOperand, FieldError::kReservedRegister);        // BU reg
    check_illegal(0x0F200000 | r << 16, IllegalReason::kBadOperand, FieldError::kReservedRegister);  // PUSH
    check_illegal(0x15200000 | r << 16, IllegalReason::kBadOperand, FieldError::kReservedRegister);  // STI src
  }
}

TEST_CASE("floating-point register fields outside R0-R7 are illegal where the field has 5 bits", "[illegal]") {
  const auto not_allowed = [](uint32_t word) {
    check_illegal(word, IllegalReason::kBadOperand, FieldError::kRegisterNotAllowed);
  };
  not_allowed(0x01800008);  // ADDF AR0,R0
  not_allowed(0x01880000);  // ADDF R0,AR0
  not_allowed(0x07100000);  // LDF R0,DP
  not_allowed(0x20800008);  // ADDF3 AR0,R0,R0
  not_allowed(0x20800800);  // ADDF3 R0,AR0,R0
  not_allowed(0x20880000);  // ADDF3 R0,R0,AR0
  not_allowed(0x23000013);  // CMPF3 BK,R0
  not_allowed(0x14280000);  // STF AR0,@0
  not_allowed(0x0FA80000);  // PUSHF AR0
  not_allowed(0x0EAF0000);  // POPF AR7
  not_allowed(0x40080000);  // LDFU R0,AR0
  not_allowed(0x05800000 | 0x08 << 16);  // FLOAT R0,AR0
  not_allowed(0x05000008);  // FIX AR0,R0 (the float source)
  // Integer destinations of float-to-integer ops may be any register: FIX R0,AR0 is legal.
  CHECK(decode(0x05080000).legal());
}

TEST_CASE("indirect modification codes 0x1A-0x1F are illegal in every format", "[illegal]") {
  for (uint32_t mod = 0x1A; mod <= 0x1F; ++mod) {
    const auto reserved = [](uint32_t word) {
      check_illegal(word, IllegalReason::kBadOperand, FieldError::kReservedIndirectMode);
    };
    reserved(0x08400000 | mod << 11);            // LDI *..., R0 (G format)
    reserved(0x14400000 | mod << 11);            // STF R0, *...
    reserved(0x21400000 | mod << 3);             // ADDI3 src2 indirect (T = 10)
    reserved(0x21200000 | mod << 11);            // ADDI3 src1 indirect (T = 01)
    reserved(0xC4000000 | mod << 3);             // LDF||LDF, first load
    reserved(0xC4000000 | mod << 11);            // LDF||LDF, second load
    reserved(0x80000000 | mod << 3 | 0xC000);    // MPYF3||ADDF3 src4
  }
}

TEST_CASE("reserved condition codes 0x0B and 0x15-0x1F are illegal", "[illegal]") {
  std::vector<uint32_t> reserved{0x0B};
  for (uint32_t c = 0x15; c <= 0x1F; ++c) reserved.push_back(c);
  for (uint32_t c : reserved) {
    check_illegal(0x68000000 | c << 16, IllegalReason::kReservedCondition);  // Bcond reg
    check_illegal(0x6A200000 | c << 16, IllegalReason::kReservedCondition);  // BcondD rel
    check_illegal(0x6E000000 | c << 16, IllegalReason::kReservedCondition);  // DBcond
    check_illegal(0x72000000 | c << 16, IllegalReason::kReservedCondition);  // CALLcond
    check_illegal(0x74000020 | c << 16, IllegalReason::kReservedCondition);  // TRAPcond
    check_illegal(0x78800000 | c << 16, IllegalReason::kReservedCondition);  // RETScond
    check_illegal(0x50000000 | c << 23, IllegalReason::kReservedCondition);  // LDIcond
    check_illegal(0x40000000 | c << 23, IllegalReason::kReservedCondition);  // LDFcond
  }
  // every defined code is accepted
  for (uint32_t c : {0x00u, 0x0Au, 0x0Cu, 0x14u}) CHECK(decode(0x68000000 | c << 16).legal());
}

TEST_CASE("addressing modes an instruction does not allow are illegal", "[illegal]") {
  const auto mode = [](uint32_t word) { check_illegal(word, IllegalReason::kBadOperand, FieldError::kModeNotAllowed); };
  mode(0x14000000);  // STF register destination
  mode(0x14600000);  // STF immediate destination
  mode(0x15000001);  // STI register destination
  mode(0x07800000);  // LDFI register source
  mode(0x07E00000);  // LDFI immediate source
  mode(0x08800001);  // LDII register source
  mode(0x1B000000);  // IACK register
  mode(0x1B600000);  // IACK immediate
  mode(0x0CA00000);  // NOP direct (MAME: illegal; TI: register or indirect)
  mode(0x0CE00000);  // NOP immediate
}

TEST_CASE("bits TI shows as zero must be zero", "[illegal]") {
  const auto unused = [](uint32_t word) {
    check_illegal(word, IllegalReason::kBadOperand, FieldError::kNonZeroUnusedBits);
  };
  unused(0x08000020);  // LDI register source with bit 5 set
  unused(0x0800FFE0);  // ... bits 15-5 all set
  unused(0x21000020);  // ADDI3 register byte with bit 5 set
  unused(0x08404001);  // LDI *+AR0(IR0) with a displacement
  unused(0x0840C001);  // LDI *AR0 with a displacement
  // Fixed bits are part of the row's mask: no row at all.
  check_illegal(0x06000002, IllegalReason::kNoSuchInstruction);  // IDLE with stray bits
  check_illegal(0x0F250001, IllegalReason::kNoSuchInstruction);  // PUSH with bits 15-0 != 0
  check_illegal(0x23810201, IllegalReason::kNoSuchInstruction);  // CMPI3 with a destination
  check_illegal(0x139A0000, IllegalReason::kNoSuchInstruction);  // RPTS with dst != RC
  check_illegal(0x11E10002, IllegalReason::kNoSuchInstruction);  // ROL with a count other than 1
  check_illegal(0xC4010000, IllegalReason::kNoSuchInstruction);  // LDF||LDF with bits 18-16 set
  check_illegal(0xC0080000, IllegalReason::kNoSuchInstruction);  // STF||STF with bits 21-19 set
  check_illegal(0x68000020, IllegalReason::kNoSuchInstruction);  // Bcond reg with bits 15-5 set
  check_illegal(0x74000000, IllegalReason::kNoSuchInstruction);  // TRAPcond without bit 5
}

TEST_CASE("IDLE2, LOPOWER and MAXSPEED need silicon revision 7", "[illegal]") {
  for (uint32_t word : {0x06000001u, 0x10800001u, 0x10800000u}) {
    INFO("word 0x" << std::hex << word);
    CHECK(decode(word).legal());
    const DecodedInstruction early = decode(word, DecodeOptions{Silicon::kAnyC30});
    CHECK_FALSE(early.legal());
    CHECK(early.illegal == IllegalReason::kLaterSilicon);
  }
  CHECK(decode(0x06000000, DecodeOptions{Silicon::kAnyC30}).legal());  // IDLE exists everywhere
}

TEST_CASE("unassigned G-format opcodes 0x37-0x3F are illegal", "[illegal]") {
  for (uint32_t op = 0x37; op <= 0x3F; ++op) check_illegal(op << 23, IllegalReason::kNoSuchInstruction);
}
