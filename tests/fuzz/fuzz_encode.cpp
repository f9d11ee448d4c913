// Fuzz target: the instruction encoder (emu/isa/encoder.hpp), driven by a row
// of the instruction table and arbitrary operand values.
//
// Input layout (missing bytes read as 0):
//   bytes 0-1  row index, little-endian, modulo the table size
//   byte  2    condition code (raw; most rows must reject all but a few)
//   byte  3    bit 7 set: operand count = (bits 2-0) % 7, else the row's count
//   then per operand 9 bytes: type (mod 8), reg, mod, ar, displacement, value (u32 LE)
//
// For every input encode() must return without a sanitizer report, and when it
// accepts the operands (ok()):
//   * decode(word) must be legal, give back the same row, the same condition
//     and the same operands (comparing only the fields meaningful for each
//     operand type: the encoder ignores the others);
//   * encode(decode(word)) must be the word again, and it must disassemble to a
//     non-empty, non-".word" text.
// So the encoder never produces a word that the decoder rejects or reads as
// something else. A violated property aborts (FUZZ_CHECK).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"
#include "isa/encoder.hpp"
#include "isa/instruction_table.hpp"

using namespace c30::isa;
using c30::fuzz::hex32;

namespace {

struct Input {
  const uint8_t* data;
  size_t size;
  size_t at = 0;
  uint8_t u8() { return at < size ? data[at++] : (++at, uint8_t{0}); }
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(u8()) << (8 * i);
    return v;
  }
};

bool same_meaning(const Operand& a, const Operand& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case OperandType::kRegister: return a.reg == b.reg;
    case OperandType::kIndirect: return a.mod == b.mod && a.ar == b.ar && a.displacement == b.displacement;
    case OperandType::kNone: return true;
    default: return a.value == b.value;
  }
}

std::string describe(const InstructionRow& row, const Operands& ops) {
  std::string s = std::string(row.mnemonic);
  if (row.is_parallel()) s += " || " + std::string(row.parallel_mnemonic);
  s += " cond=" + std::to_string(ops.condition) + " operands:";
  for (const Operand& op : ops.all()) {
    s += " {type " + std::to_string(static_cast<int>(op.type)) + " reg " + std::to_string(op.reg) + " mod " +
         std::to_string(op.mod) + " ar " + std::to_string(op.ar) + " d " + std::to_string(op.displacement) +
         " value " + hex32(op.value) + "}";
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto table = instruction_table();
  if (table.empty()) return 0;
  Input in{data, size};
  const uint16_t index = static_cast<uint16_t>(in.u8() | (in.u8() << 8));
  const InstructionRow& row = table[index % table.size()];
  Operands ops;
  ops.condition = in.u8();
  const uint8_t count_byte = in.u8();
  ops.count = (count_byte & 0x80) ? static_cast<uint8_t>((count_byte & 7) % (kMaxOperands + 1)) : row.operands.count;
  for (uint8_t i = 0; i < ops.count; ++i) {
    Operand& op = ops.list[i];
    op.type = static_cast<OperandType>(in.u8() % 8);
    op.reg = in.u8();
    op.mod = in.u8();
    op.ar = in.u8();
    op.displacement = in.u8();
    op.value = in.u32();
  }

  const EncodeResult e = encode(row, ops);
  if (!e.ok()) {
    FUZZ_CHECK(!describe_error(e).empty(), "a failed encode without an explanation");
    return 0;
  }
  const uint32_t w = e.word;
  const std::string what = describe(row, ops) + " -> " + hex32(w);
  FUZZ_CHECK(row.matches(w), "encoded word does not match its row's fixed bits: " + what);

  const DecodedInstruction d = decode(w);
  FUZZ_CHECK(d.legal(), "the encoder produced a word the decoder rejects (" + describe_illegal(d) + "): " + what);
  FUZZ_CHECK(d.row == &row, "the word decodes as another row (" + std::string(d.row->mnemonic) + "): " + what);
  if (row.has_condition()) FUZZ_CHECK(d.operands.condition == ops.condition, "condition changed: " + what);
  FUZZ_CHECK(d.operands.count == ops.count, "operand count changed: " + what);
  for (uint8_t i = 0; i < ops.count; ++i) {
    FUZZ_CHECK(same_meaning(d.operands.list[i], ops.list[i]),
               "operand " + std::to_string(i + 1) + " decodes differently: " + what + " decoded as " + describe(*d.row, d.operands));
  }
  const EncodeResult again = encode(*d.row, d.operands);
  FUZZ_CHECK(again.ok() && again.word == w, "encode(decode(encode(x))) != encode(x): " + what);
  const std::string text = disassemble(d);
  FUZZ_CHECK(!text.empty() && text.rfind(".word", 0) != 0, "bad disassembly '" + text + "': " + what);
  return 0;
}
