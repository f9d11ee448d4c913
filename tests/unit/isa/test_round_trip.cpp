// decode -> encode identity and disassembly sanity over random words, random
// fillings of every row, and every row's boundary operand values.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"
#include "isa/encoder.hpp"
#include "isa/indirect_modes.hpp"
#include "isa/instruction_table.hpp"
#include "isa_test_util.hpp"

using namespace c30::isa;
using c30::isa::test::SplitMix64;

namespace {

// Checks one word; returns true if it was legal.
bool check_word(uint32_t word) {
  const DecodedInstruction d = decode(word);
  if (!d.legal()) return false;
  const EncodeResult e = encode(*d.row, d.operands);
  if (!e.ok() || e.word != word) {
    FAIL_CHECK("encode(decode(w)) != w for w = 0x" << std::hex << word << ": " << describe_error(e));
  }
  return true;
}

// Register numbers at the edges of a set.
std::vector<uint8_t> boundary_registers(RegisterSet set) {
  switch (set) {
    case RegisterSet::kAny: return {0x00, 0x07, 0x08, 0x10, 0x1B};
    case RegisterSet::kExtended: return {0, 7};
    case RegisterSet::kAuxiliary: return {0x08, 0x0F};
    case RegisterSet::kR0R1: return {0, 1};
    case RegisterSet::kR2R3: return {2, 3};
    case RegisterSet::kNone: return {};
  }
  return {};
}

// Indirect operands at the edges: first/last mode, AR0/AR7, d = 0/255 (or implied).
std::vector<Operand> boundary_indirects(bool implied_displacement) {
  std::vector<Operand> out;
  for (const auto& mode : indirect_mode_table()) {
    for (uint8_t ar : {uint8_t{0}, uint8_t{7}}) {
      if (implied_displacement) {
        out.push_back(indirect_operand(mode.code, ar, uses_displacement(mode) ? 1 : 0));
      } else if (uses_displacement(mode)) {
        for (uint8_t d : {uint8_t{0}, uint8_t{1}, uint8_t{255}}) out.push_back(indirect_operand(mode.code, ar, d));
      } else {
        out.push_back(indirect_operand(mode.code, ar, 0));
      }
    }
  }
  return out;
}

std::vector<Operand> boundary_operands(const OperandSlot& slot) {
  std::vector<Operand> out;
  const auto add_registers = [&] {
    for (uint8_t r : boundary_registers(slot.registers)) out.push_back(register_operand(r));
  };
  switch (slot.kind) {
    case SlotKind::kGeneralSource:
      if (slot.modes & modes::kRegister) add_registers();
      if (slot.modes & modes::kDirect) {
        for (uint16_t a : {uint16_t{0}, uint16_t{0x8000}, uint16_t{0xFFFF}}) out.push_back(direct_operand(a));
      }
      if (slot.modes & modes::kIndirect) {
        for (const auto& op : boundary_indirects(false)) out.push_back(op);
      }
      if (slot.modes & modes::kImmediate) {
        for (uint16_t v : {uint16_t{0}, uint16_t{1}, uint16_t{0x7FFF}, uint16_t{0x8000}, uint16_t{0xFFFF}}) {
          out.push_back(immediate_operand(v));
        }
      }
      break;
    case SlotKind::kRegister:
    case SlotKind::kRegisterOffset: add_registers(); break;
    case SlotKind::kRegisterOrIndirect:
      add_registers();
      for (const auto& op : boundary_indirects(true)) out.push_back(op);
      break;
    case SlotKind::kIndirect:
      for (const auto& op : boundary_indirects(true)) out.push_back(op);
      break;
    case SlotKind::kAbsoluteAddress:
      for (uint32_t a : {0u, 1u, 0x7FFFFFu, 0xFFFFFFu}) out.push_back(absolute_operand(a));
      break;
    case SlotKind::kPcRelative:
      for (uint16_t v : {uint16_t{0}, uint16_t{0x7FFF}, uint16_t{0x8000}, uint16_t{0xFFFF}}) {
        out.push_back(pc_relative_operand(v));
      }
      break;
    case SlotKind::kTrapVector:
      for (uint8_t n : {uint8_t{0}, uint8_t{31}}) out.push_back(trap_operand(n));
      break;
  }
  return out;
}

}  // namespace

TEST_CASE("decode -> encode is the identity on 1M legal uniformly random words", "[round-trip]") {
  SplitMix64 rng{0xC30C30};
  uint64_t legal = 0, tried = 0;
  while (legal < 1000000) {
    ++tried;
    if (check_word(rng.next32())) ++legal;
  }
  INFO("legal " << legal << " of " << tried);
  CHECK(legal == 1000000);
}

TEST_CASE("decode -> encode is the identity on random fillings of every row", "[round-trip]") {
  SplitMix64 rng{0x5EED};
  for (const auto& row : instruction_table()) {
    INFO(row.mnemonic << " " << row.parallel_mnemonic);
    int legal = 0;
    for (int i = 0; i < 20000; ++i) {
      const uint32_t word = row.match | (rng.next32() & ~row.mask);
      if (check_word(word)) {
        ++legal;
        CHECK(decode(word).row == &row);
      }
    }
    CHECK(legal > 0);
  }
}

TEST_CASE("every row encodes and decodes its boundary operand values", "[round-trip]") {
  std::size_t combinations = 0;
  for (const auto& row : instruction_table()) {
    INFO(row.mnemonic << " " << row.parallel_mnemonic);
    const auto slots = row.operands.all();
    std::vector<std::vector<Operand>> choices;
    for (const auto& slot : slots) {
      choices.push_back(boundary_operands(slot));
      REQUIRE(!choices.back().empty());
    }
    // Vary one slot at a time through all its boundary values, the others at their first value.
    const std::size_t rounds = std::max<std::size_t>(1, slots.size());
    for (std::size_t varied = 0; varied < rounds; ++varied) {
      const std::size_t n = slots.empty() ? 1 : choices[varied].size();
      for (std::size_t k = 0; k < n; ++k) {
        Operands ops;
        ops.count = static_cast<uint8_t>(slots.size());
        for (std::size_t s = 0; s < slots.size(); ++s) ops.list[s] = choices[s][s == varied ? k : 0];
        if (row.has_condition()) ops.condition = static_cast<uint8_t>(k % 2 == 0 ? 0x00 : 0x14);
        const EncodeResult e = encode(row, ops);
        INFO("slot " << varied << " value " << k << ": " << describe_error(e));
        REQUIRE(e.ok());
        CHECK((e.word & row.mask) == row.match);
        const DecodedInstruction d = decode(e.word);
        REQUIRE(d.legal());
        CHECK(d.row == &row);
        CHECK(d.operands == ops);
        ++combinations;
      }
    }
  }
  CHECK(combinations > 2000);
}

TEST_CASE("disassembly is deterministic and never empty", "[round-trip][disassembler]") {
  SplitMix64 rng{0xD1543};
  int legal = 0;
  for (int i = 0; i < 300000; ++i) {
    const uint32_t word = rng.next32();
    const uint32_t address = rng.next32() & 0xFFFFFF;
    const DecodedInstruction d = decode(word);
    DisassemblyOptions options;
    options.address = address;
    const std::string first = disassemble(d, options);
    const std::string again = disassemble(decode(word), options);
    CHECK(first == again);
    CHECK(!first.empty());
    if (!d.legal()) {
      CHECK(first.rfind(".word 0x", 0) == 0);
      continue;
    }
    ++legal;
    CHECK(first.find('?') == std::string::npos);
    const auto parts = disassemble_parts(d, options);
    CHECK(parts.joined() == first);
    CHECK(d.row->is_parallel() == !parts.second.empty());
  }
  CHECK(legal > 50000);
}

TEST_CASE("decode does not allocate", "[decoder]") {
  SplitMix64 rng{42};
  decode(0);  // builds the dispatch table once
  const uint64_t before = c30::isa::test::allocation_count();
  uint32_t legal = 0;
  for (int i = 0; i < 100000; ++i) legal += decode(rng.next32()).legal() ? 1u : 0u;
  CHECK(c30::isa::test::allocation_count() == before);
  CHECK(legal > 0);
}
