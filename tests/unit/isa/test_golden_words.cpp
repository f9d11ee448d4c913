// Every word marked ✔ in c30-facts.md §1 and §4 (produced by GNU as -m30):
// it decodes to the right row, disassembles to the expected TI text, and
// encodes back to itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <string>

#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"
#include "isa/encoder.hpp"
#include "isa/instruction_table.hpp"

using namespace c30::isa;
using S = Semantics;

namespace {

struct Golden {
  uint32_t word;
  uint32_t address;          // where it was assembled (PC-relative forms)
  Semantics semantics;
  const char* text;          // our canonical disassembly
  const char* source;        // what was assembled (c30-facts.md)
};

// clang-format off
const Golden kGolden[] = {
  // §1.1 register numbers
  {0x08000011, 0, S::kLdI,      "LDI IR0,R0",          "ldi ir0,r0"},
  {0x0800001B, 0, S::kLdI,      "LDI RC,R0",           "ldi rc,r0"},
  {0x08000010, 0, S::kLdI,      "LDI DP,R0",           "ldi dp,r0"},
  // §4.4 general 2-operand
  {0x00020001, 0, S::kAbsF,     "ABSF R1,R2",          "absf r1,r2"},
  {0x00C02301, 0, S::kAbsI,     "ABSI *AR3++,R0",      "absi *ar3++,r0"},
  {0x01251234, 0, S::kAddC,     "ADDC @0x1234,R5",     "addc @0x1234,r5"},
  {0x01E00000, 0, S::kAddF,     "ADDF 1.0,R0",         "addf 1.0,r0"},
  {0x0262FFFF, 0, S::kAddI,     "ADDI -1,R2",          "addi -1,r2"},
  {0x02E3FFFF, 0, S::kAnd,      "AND 0xFFFF,R3",       "and 0xffff,r3"},
  {0x03E4FFFD, 0, S::kAsh,      "ASH -3,R4",           "ash -3,r4"},
  {0x04E80005, 0, S::kCmpI,     "CMPI 5,AR0",          "cmpi 5,ar0"},
  {0x05620400, 0, S::kFix,      "FIX 1.5,R2",          "fix 1.5,r2"},
  {0x05E3FFFB, 0, S::kFloat,    "FLOAT -5,R3",         "float -5,r3"},
  {0x07410005, 0, S::kLdF,      "LDF *+AR0(5),R1",     "ldf *+ar0(5),r1"},
  {0x07C2C100, 0, S::kLdFI,     "LDFI *AR1,R2",        "ldfi *ar1,r2"},
  {0x086FFFFF, 0, S::kLdI,      "LDI -1,AR7",          "ldi -1,ar7"},
  {0x08A10010, 0, S::kLdII,     "LDII @0x0010,R1",     "ldii @0x10,r1"},
  {0x09E00001, 0, S::kLsh,      "LSH 1,R0",            "lsh 1,r0"},
  {0x10670001, 0, S::kOr,       "OR 1,R7",             "or 1,r7"},
  {0x14C1C000, 0, S::kStFI,     "STFI R1,*AR0",        "stfi r1,*ar0"},
  {0x15C1C000, 0, S::kStII,     "STII R1,*AR0",        "stii r1,*ar0"},
  {0x17020001, 0, S::kSubC,     "SUBC R1,R2",          "subc r1,r2"},
  {0x1441C000, 0, S::kStF,      "STF R1,*AR0",         "stf r1,*ar0"},
  {0x14210100, 0, S::kStF,      "STF R1,@0x0100",      "stf r1,@0x100"},
  {0x15410803, 0, S::kStI,      "STI R1,*-AR0(3)",     "sti r1,*-ar0(3)"},
  {0x0E230000, 0, S::kPop,      "POP R3",              "pop r3"},
  {0x0EA40000, 0, S::kPopF,     "POPF R4",             "popf r4"},
  {0x0F250000, 0, S::kPush,     "PUSH R5",             "push r5"},
  {0x0FA60000, 0, S::kPushF,    "PUSHF R6",            "pushf r6"},
  {0x13FB000A, 0, S::kRptS,     "RPTS 0xA",            "rpts 10"},
  {0x139B0009, 0, S::kRptS,     "RPTS AR1",            "rpts ar1"},
  {0x11E10001, 0, S::kRol,      "ROL R1",              "rol r1"},
  {0x12610001, 0, S::kRolC,     "ROLC R1",             "rolc r1"},
  {0x12E1FFFF, 0, S::kRor,      "ROR R1",              "ror r1"},
  {0x1361FFFF, 0, S::kRorC,     "RORC R1",             "rorc r1"},
  {0x0C800000, 0, S::kNop,      "NOP",                 "nop"},
  {0x0CC02101, 0, S::kNop,      "NOP *AR1++",          "nop *ar1++"},
  {0x1B40C000, 0, S::kIack,     "IACK *AR0",           "iack *ar0"},
  {0x1B200020, 0, S::kIack,     "IACK @0x0020",        "iack @0x20"},
  {0x50700080, 0, S::kLdICond,  "LDIU 128,DP",         "ldp 0x80"},
  {0x0860FFFF, 0, S::kLdI,      "LDI -1,R0",           "ldi 65535,r0"},
  {0x40010000, 0, S::kLdFCond,  "LDFU R0,R1",          "ldfu r0,r1"},
  {0x07010000, 0, S::kLdF,      "LDF R0,R1",           "ldf r0,r1"},
  {0x00810001, 0, S::kAbsI,     "ABSI R1,R1",          "absi r1"},
  {0x0B820002, 0, S::kNegF,     "NEGF R2,R2",          "negf r2"},
  {0x0D830003, 0, S::kNot,      "NOT R3,R3",           "not r3"},
  {0x06000000, 0, S::kIdle,     "IDLE",                "idle"},
  {0x16000000, 0, S::kSigI,     "SIGI",                "sigi"},
  // §4.5 / §4.10 three-operand: first written operand = bits 7-0
  {0x214302C0, 0, S::kAddI3,    "ADDI3 *AR0,R2,R3",    "addi3 *ar0,r2,r3"},
  {0x2123C101, 0, S::kAddI3,    "ADDI3 R1,*AR1,R3",    "addi3 r1,*ar1,r3"},
  {0x2163C1C0, 0, S::kAddI3,    "ADDI3 *AR0,*AR1,R3",  "addi3 *ar0,*ar1,r3"},
  {0x27030201, 0, S::kSubI3,    "SUBI3 R1,R2,R3",      "subi3 r1,r2,r3"},
  {0x22830201, 0, S::kAsh3,     "ASH3 R1,R2,R3",       "ash3 r1,r2,r3"},
  {0x23800201, 0, S::kCmpI3,    "CMPI3 R1,R2",         "cmpi3 r1,r2"},
  {0x2160C2C9, 0, S::kAddI3,    "ADDI3 *AR1++(IR0)B,*AR2,R0", "addi3 *ar1++(ir0)b,*ar2,r0"},
  {0x20830201, 0, S::kAddF3,    "ADDF3 R1,R2,R3",      "addf r1,r2,r3"},
  {0x2162C1C0, 0, S::kAddI3,    "ADDI3 *AR0,*AR1,R2",  "addi *ar0,*ar1,r2"},
  {0x21020201, 0, S::kAddI3,    "ADDI3 R1,R2,R2",      "addi3 r1,r2"},
  // §4.6.1 multiply || add/subtract, all four routings
  {0x802CC1C0, 0, S::kMpyF3AddF3, "MPYF3 *AR0,*AR1,R0 || ADDF3 R4,R5,R2", "mpyf3 *ar0,*ar1,r0 || addf3 r4,r5,r2"},
  {0x8525C0C1, 0, S::kMpyF3SubF3, "MPYF3 *AR0,R4,R0 || SUBF3 R5,*AR1,R2", "mpyf3 *ar0,r4,r0 || subf3 r5,*ar1,r2"},
  {0x862CC1C0, 0, S::kMpyF3SubF3, "MPYF3 R4,R5,R0 || SUBF3 *AR0,*AR1,R2", "mpyf3 r4,r5,r0 || subf3 *ar0,*ar1,r2"},
  {0x8725C0C1, 0, S::kMpyF3SubF3, "MPYF3 *AR0,R4,R0 || SUBF3 *AR1,R5,R2", "mpyf3 *ar0,r4,r0 || subf3 *ar1,r5,r2"},
  {0x8CECC1C0, 0, S::kMpyI3SubI3, "MPYI3 *AR0,*AR1,R1 || SUBI3 R4,R5,R3", "mpyi3 *ar0,*ar1,r1 || subi3 r4,r5,r3"},
  // §4.6.2 op || store, load || load, store || store
  {0xC842C1C0, 0, S::kAbsFStF,  "ABSF *AR0,R1 || STF R2,*AR1",     "absf *ar0,r1 || stf r2,*ar1"},
  {0xCC5AC1C0, 0, S::kAddF3StF, "ADDF3 R3,*AR0,R1 || STF R2,*AR1", "addf3 *ar0,r3,r1 || stf r2,*ar1"},
  {0xD25AC1C0, 0, S::kAsh3StI,  "ASH3 R3,*AR0,R1 || STI R2,*AR1",  "ash3 r3,*ar0,r1 || sti r2,*ar1"},
  {0xEA5AC1C0, 0, S::kSubF3StF, "SUBF3 R3,*AR0,R1 || STF R2,*AR1", "subf3 r3,*ar0,r1 || stf r2,*ar1"},
  {0xC0422120, 0, S::kStFStF,   "STF R1,*AR0++ || STF R2,*AR1++",  "stf r1,*ar0++ || stf r2,*ar1++"},
  {0xC4502120, 0, S::kLdFLdF,   "LDF *AR0++,R1 || LDF *AR1++,R2",  "ldf *ar0++,r1 || ldf *ar1++,r2"},
  // §4.7 program control
  {0x60123456, 0, S::kBr,       "BR 0x123456",         "br 0x123456"},
  {0x61123456, 0, S::kBrD,      "BRD 0x123456",        "brd 0x123456"},
  {0x62123456, 0, S::kCall,     "CALL 0x123456",       "call 0x123456"},
  {0x64123456, 0, S::kRptB,     "RPTB 0x123456",       "rptb 0x123456"},
  {0x66000000, 0, S::kSwi,      "SWI",                 "swi"},
  {0x68000000, 0, S::kBCondReg, "BU R0",               "bu r0"},
  {0x6A00FFF9, 6, S::kBCondRel, "BU 0x000000",         "bu start (at 6)"},
  {0x6A20FFF6, 7, S::kBCondDRel, "BUD 0x000000",       "bud start (at 7)"},
  {0x68050001, 0, S::kBCondReg, "BEQ R1",              "beq r1"},
  {0x6E40FFDD, 0x22, S::kDbCondRel, "DBU AR1,0x000000",  "db ar1,start (at 0x22)"},
  {0x6EA0FFDA, 0x23, S::kDbCondDRel, "DBUD AR2,0x000000", "dbd ar2,start (at 0x23)"},
  {0x6CC60000, 0, S::kDbCondReg, "DBNE AR3,R0",        "dbne ar3,r0"},
  {0x70050001, 0, S::kCallCondReg, "CALLEQ R1",        "calleq r1"},
  {0x74000025, 0, S::kTrapCond, "TRAPU 5",             "trapu 5"},
  {0x7405003B, 0, S::kTrapCond, "TRAPEQ 27",           "trapeq 27"},
  {0x78000000, 0, S::kRetICond, "RETIU",               "retiu"},
  {0x78800000, 0, S::kRetSCond, "RETSU",               "retsu"},
  {0x78850000, 0, S::kRetSCond, "RETSEQ",              "retseq"},
  {0x78060000, 0, S::kRetICond, "RETINE",              "retine"},
};
// clang-format on

}  // namespace

TEST_CASE("GNU-verified words decode, disassemble and re-encode", "[golden]") {
  for (const auto& g : kGolden) {
    INFO(g.source << "  word " << std::hex << g.word);
    const DecodedInstruction d = decode(g.word);
    REQUIRE(d.legal());
    CHECK(d.row->semantics == g.semantics);
    DisassemblyOptions options;
    options.address = g.address;
    CHECK(disassemble(d, options) == g.text);
    const EncodeResult e = encode(*d.row, d.operands);
    REQUIRE(e.ok());
    CHECK(e.word == g.word);
  }
}

TEST_CASE("golden fields: the operand values behind the text", "[golden]") {
  SECTION("stf r1,*-ar0(3)... sti: register in 20-16, memory in 15-0") {
    const auto d = decode(0x15410803);
    CHECK(d.operands.list[0] == register_operand(1));
    CHECK(d.operands.list[1] == indirect_operand(0x01, 0, 3));
  }
  SECTION("addi3 *ar0,r2,r3: src2 (bits 7-0) indirect, src1 register") {
    const auto d = decode(0x214302C0);
    CHECK(d.operands.list[0] == indirect_operand(0x18, 0, 0));
    CHECK(d.operands.list[1] == register_operand(2));
    CHECK(d.operands.list[2] == register_operand(3));
  }
  SECTION("T-format indirect bytes carry the implied displacement 1") {
    const auto d = decode(0x2160C2C9);  // *ar1++(ir0)b, *ar2
    CHECK(d.operands.list[0] == indirect_operand(0x19, 1, 0));
    CHECK(d.operands.list[1] == indirect_operand(0x18, 2, 0));
  }
  SECTION("mpyi3 *ar0,*ar1,r1 || subi3 r4,r5,r3: halves and d1/d2") {
    const auto d = decode(0x8CECC1C0);
    REQUIRE(d.first_operands().size() == 3);
    REQUIRE(d.second_operands().size() == 3);
    CHECK(d.first_operands()[2] == register_operand(1));
    CHECK(d.second_operands()[0] == register_operand(4));
    CHECK(d.second_operands()[1] == register_operand(5));
    CHECK(d.second_operands()[2] == register_operand(3));
  }
  SECTION("db ar1,start at 0x22: ARn and the PC+1 target") {
    const auto d = decode(0x6E40FFDD);
    CHECK(d.operands.list[0] == register_operand(9));  // AR1
    CHECK(pc_relative_target(d.row->operands.slots[1], d.operands.list[1], 0x22) == 0);
  }
  SECTION("dbd ar2,start at 0x23: PC+3 target") {
    const auto d = decode(0x6EA0FFDA);
    CHECK(d.operands.list[0] == register_operand(10));
    CHECK(pc_relative_target(d.row->operands.slots[1], d.operands.list[1], 0x23) == 0);
  }
  SECTION("trapeq 27") {
    const auto d = decode(0x7405003B);
    CHECK(d.operands.condition == 0x05);
    CHECK(d.operands.list[0] == trap_operand(27));
  }
}

TEST_CASE("conditions verified with b<cond> (§4.3)", "[golden]") {
  // PC-relative Bcond with the ✔ condition field values; the displacement is arbitrary.
  const std::pair<uint32_t, const char*> cases[] = {
      {0x01, "BLO"}, {0x04, "BHS"}, {0x07, "BLT"}, {0x0A, "BGE"},
      {0x09, "BGT"}, {0x06, "BNE"}, {0x05, "BEQ"}, {0x14, "BZUF"},
  };
  for (const auto& [cond, name] : cases) {
    const auto d = decode(0x6A000000 | cond << 16);
    REQUIRE(d.legal());
    CHECK(disassemble(d) == std::string(name) + " 0x000001");
  }
  // ✔ partial words: `bned` rel = 0x6A26xxxx, `callne` rel = 0x7206xxxx.
  DisassemblyOptions at;
  at.address = 0x100;
  CHECK(disassemble(decode(0x6A260005), at) == "BNED 0x000108");   // 0x100 + 3 + 5
  CHECK(disassemble(decode(0x72060010), at) == "CALLNE 0x000111"); // 0x100 + 1 + 0x10
}

TEST_CASE("indirect fields verified in §4.2", "[golden]") {
  // G format: LDI <field>,R0 = 0x08400000 | field
  const std::pair<uint32_t, const char*> g_fields[] = {
      {0x2301, "*AR3++"},   {0xC000, "*AR0"},        {0x0005, "*+AR0(5)"},     {0x0803, "*-AR0(3)"},
      {0x3005, "*AR0++(5)%"}, {0xC800, "*AR0++(IR0)B"}, {0xB800, "*AR0--(IR1)%"}, {0x0001, "*+AR0"},
  };
  for (const auto& [field, text] : g_fields) {
    INFO(text);
    CHECK(disassemble(0x08400000 | field) == std::string("LDI ") + text + ",R0");
  }
  // 8-bit fields: ADDI3 <byte>,*AR0,R0 with src2 indirect (T = 11), src1 = *AR0 (0xC0).
  const std::pair<uint32_t, const char*> byte_fields[] = {
      {0x00, "*+AR0"},   {0x09, "*-AR1"},      {0x10, "*++AR0"},      {0x19, "*--AR1"},    {0x28, "*AR0--"},
      {0x31, "*AR1++%"}, {0x41, "*+AR1(IR0)"}, {0xC9, "*AR1++(IR0)B"}, {0xC2, "*AR2"},
  };
  for (const auto& [byte, text] : byte_fields) {
    INFO(text);
    CHECK(disassemble(0x2160C000 | byte) == std::string("ADDI3 ") + text + ",*AR0,R0");
  }
}

TEST_CASE("base words of the tables in c30-facts.md §4.4-§4.7 are the rows' fixed bits", "[golden]") {
  // (spelling, base word with every operand field 0), copied from the facts' tables: an
  // independent check of the table's match column for rows no ✔ word covers.
  const std::pair<const char*, uint32_t> kBaseWords[] = {
      {"ABSF", 0x00000000},
      {"ABSI", 0x00800000},
      {"ADDC", 0x01000000},
      {"ADDF", 0x01800000},
      {"ADDI", 0x02000000},
      {"AND", 0x02800000},
      {"ANDN", 0x03000000},
      {"ASH", 0x03800000},
      {"CMPF", 0x04000000},
      {"CMPI", 0x04800000},
      {"FIX", 0x05000000},
      {"FLOAT", 0x05800000},
      {"IDLE", 0x06000000},
      {"IDLE2", 0x06000001},
      {"LDE", 0x06800000},
      {"LDF", 0x07000000},
      {"LDFI", 0x07800000},
      {"LDI", 0x08000000},
      {"LDII", 0x08800000},
      {"LDM", 0x09000000},
      {"LSH", 0x09800000},
      {"MPYF", 0x0A000000},
      {"MPYI", 0x0A800000},
      {"NEGB", 0x0B000000},
      {"NEGF", 0x0B800000},
      {"NEGI", 0x0C000000},
      {"NOP", 0x0C800000},
      {"NORM", 0x0D000000},
      {"NOT", 0x0D800000},
      {"POP", 0x0E200000},
      {"POPF", 0x0EA00000},
      {"PUSH", 0x0F200000},
      {"PUSHF", 0x0FA00000},
      {"OR", 0x10000000},
      {"MAXSPEED", 0x10800000},
      {"LOPOWER", 0x10800001},
      {"RND", 0x11000000},
      {"ROL", 0x11E00001},
      {"ROLC", 0x12600001},
      {"ROR", 0x12E0FFFF},
      {"RORC", 0x1360FFFF},
      {"RPTS", 0x139B0000},
      {"STF", 0x14000000},
      {"STFI", 0x14800000},
      {"STI", 0x15000000},
      {"STII", 0x15800000},
      {"SIGI", 0x16000000},
      {"SUBB", 0x16800000},
      {"SUBC", 0x17000000},
      {"SUBF", 0x17800000},
      {"SUBI", 0x18000000},
      {"SUBRB", 0x18800000},
      {"SUBRF", 0x19000000},
      {"SUBRI", 0x19800000},
      {"TSTB", 0x1A000000},
      {"XOR", 0x1A800000},
      {"IACK", 0x1B000000},
      {"ADDC3", 0x20000000},
      {"ADDF3", 0x20800000},
      {"ADDI3", 0x21000000},
      {"AND3", 0x21800000},
      {"ANDN3", 0x22000000},
      {"ASH3", 0x22800000},
      {"CMPF3", 0x23000000},
      {"CMPI3", 0x23800000},
      {"LSH3", 0x24000000},
      {"MPYF3", 0x24800000},
      {"MPYI3", 0x25000000},
      {"OR3", 0x25800000},
      {"SUBB3", 0x26000000},
      {"SUBF3", 0x26800000},
      {"SUBI3", 0x27000000},
      {"TSTB3", 0x27800000},
      {"XOR3", 0x28000000},
      {"MPYF3||ADDF3", 0x80000000},
      {"MPYF3||SUBF3", 0x84000000},
      {"MPYI3||ADDI3", 0x88000000},
      {"MPYI3||SUBI3", 0x8C000000},
      {"STF||STF", 0xC0000000},
      {"STI||STI", 0xC2000000},
      {"LDF||LDF", 0xC4000000},
      {"LDI||LDI", 0xC6000000},
      {"ABSF||STF", 0xC8000000},
      {"ABSI||STI", 0xCA000000},
      {"ADDF3||STF", 0xCC000000},
      {"ADDI3||STI", 0xCE000000},
      {"AND3||STI", 0xD0000000},
      {"ASH3||STI", 0xD2000000},
      {"FIX||STI", 0xD4000000},
      {"FLOAT||STF", 0xD6000000},
      {"LDF||STF", 0xD8000000},
      {"LDI||STI", 0xDA000000},
      {"LSH3||STI", 0xDC000000},
      {"MPYF3||STF", 0xDE000000},
      {"MPYI3||STI", 0xE0000000},
      {"NEGF||STF", 0xE2000000},
      {"NEGI||STI", 0xE4000000},
      {"NOT||STI", 0xE6000000},
      {"OR3||STI", 0xE8000000},
      {"SUBF3||STF", 0xEA000000},
      {"SUBI3||STI", 0xEC000000},
      {"XOR3||STI", 0xEE000000},
      {"LDFU", 0x40000000},
      {"LDIU", 0x50000000},
      {"BR", 0x60000000},
      {"BRD", 0x61000000},
      {"CALL", 0x62000000},
      {"RPTB", 0x64000000},
      {"SWI", 0x66000000},
      {"BU", 0x68000000},
      {"BU", 0x6A000000},
      {"BUD", 0x68200000},
      {"BUD", 0x6A200000},
      {"DBU", 0x6C000000},
      {"DBU", 0x6E000000},
      {"DBUD", 0x6C200000},
      {"DBUD", 0x6E200000},
      {"CALLU", 0x70000000},
      {"CALLU", 0x72000000},
      {"TRAPU", 0x74000020},
      {"RETIU", 0x78000000},
      {"RETSU", 0x78800000},
  };
  for (const auto& [spelling, base] : kBaseWords) {
    INFO(spelling);
    std::array<const InstructionRow*, 8> rows{};
    const std::size_t n = find_rows(spelling, rows);
    REQUIRE(n >= 1);
    bool found = false;
    for (std::size_t i = 0; i < std::min(n, rows.size()); ++i) found = found || rows[i]->match == base;
    CHECK(found);
  }
  CHECK(std::size(kBaseWords) == 122);
}
