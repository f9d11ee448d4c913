// Structural properties of the instruction table itself (style.md §2):
// no two rows overlap, every bit of every row is accounted for, every row has
// one semantics key and one timing class.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>

#include "isa/decoder.hpp"
#include "isa/instruction_table.hpp"
#include "isa_test_util.hpp"

using namespace c30::isa;

namespace {

std::string row_name(const InstructionRow& row) {
  std::string name(row.mnemonic);
  if (row.is_parallel()) name += "||" + std::string(row.parallel_mnemonic);
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, " [%08X/%08X]", row.match, row.mask);
  return name + buffer;
}

uint32_t condition_bits(const InstructionRow& row) {
  return row.has_condition() ? BitField{row.condition_lsb, 5}.mask() : 0u;
}

}  // namespace

TEST_CASE("every row's match lies inside its mask", "[table]") {
  for (const auto& row : instruction_table()) {
    INFO(row_name(row));
    CHECK((row.match & ~row.mask) == 0);
  }
}

// Two patterns (v1, m1) and (v2, m2) share a word iff they agree on every bit
// both fix: ((v1 ^ v2) & m1 & m2) == 0. If they disagree on one common fixed
// bit, no word can satisfy both: that is the whole proof of disjointness.
TEST_CASE("no two rows can match the same word", "[table]") {
  const auto rows = instruction_table();
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      const uint32_t common = rows[i].mask & rows[j].mask;
      INFO(row_name(rows[i]) << " vs " << row_name(rows[j]));
      CHECK(((rows[i].match ^ rows[j].match) & common) != 0);
      ++pairs;
    }
  }
  CHECK(pairs == rows.size() * (rows.size() - 1) / 2);
}

TEST_CASE("fixed bits, condition and operand fields partition all 32 bits of every row", "[table]") {
  for (const auto& row : instruction_table()) {
    INFO(row_name(row));
    uint32_t covered = row.mask;
    const uint32_t cond = condition_bits(row);
    CHECK((covered & cond) == 0);
    covered |= cond;
    for (const auto& slot : row.operands.all()) {
      const uint32_t bits = c30::isa::test::slot_bits(slot);
      // A field may be shared only by slots naming the same bits (never the case today).
      CHECK((covered & bits) == 0);
      covered |= bits;
    }
    CHECK(covered == 0xFFFFFFFFu);
  }
}

TEST_CASE("every row has a mnemonic, a timing class and sane operand lists", "[table]") {
  for (const auto& row : instruction_table()) {
    INFO(row_name(row));
    CHECK(!row.mnemonic.empty());
    CHECK(row.operands.count <= kMaxOperands);
    CHECK(row.operands.first_half <= row.operands.count);
    CHECK(row.is_parallel() == (row.operands.first_half < row.operands.count));
    CHECK(base_cycles(row.timing) >= 1);
    CHECK(timing_class_name(row.timing) != "?");
    CHECK(instruction_class_name(row.klass) != "?");
    CHECK(semantics_name(row.semantics) != "?");
    CHECK(row.has_condition() == (row.mnemonic.find("<c>") != std::string_view::npos));
  }
}

TEST_CASE("every semantics key belongs to exactly one row, except the documented shared ones", "[table]") {
  std::map<Semantics, std::vector<const InstructionRow*>> rows_by_key;
  for (const auto& row : instruction_table()) rows_by_key[row.semantics].push_back(&row);
  CHECK(rows_by_key.size() == kSemanticsCount);
  for (std::size_t k = 0; k < kSemanticsCount; ++k) {
    const auto key = static_cast<Semantics>(k);
    INFO(semantics_name(key));
    const auto& rows = rows_by_key[key];
    if (!is_shared_semantics(key)) {
      CHECK(rows.size() == 1);
      continue;
    }
    // A shared MPY||ADD key: the four P routings (bits 25-24) of one group,
    // identical in every column but the operand slots (c30-facts.md §4.6.1).
    REQUIRE(rows.size() == 4);
    std::set<uint32_t> p_values;
    for (const auto* row : rows) {
      p_values.insert((row->match >> 24) & 3u);
      CHECK(row->klass == InstructionClass::kParallelMultiply);
      CHECK((row->match & ~0x03000000u) == (rows[0]->match & ~0x03000000u));
      CHECK(row->mask == rows[0]->mask);
      CHECK(row->flags == rows[0]->flags);
      CHECK(row->timing == rows[0]->timing);
    }
    CHECK(p_values.size() == 4);
  }
}

TEST_CASE("row counts per class match c30-facts.md §4", "[table]") {
  std::map<InstructionClass, int> count;
  for (const auto& row : instruction_table()) ++count[row.klass];
  CHECK(count[InstructionClass::kThreeOperand] == 17);            // §4.5: 0x00-0x10
  CHECK(count[InstructionClass::kParallelMultiply] == 16);        // §4.6.1: 4 groups x 4 routings
  CHECK(count[InstructionClass::kParallelOpStore] +               // §4.6.2: 24 C30 forms
            count[InstructionClass::kParallelLoadLoad] + count[InstructionClass::kParallelStoreStore] ==
        24);
  CHECK(count[InstructionClass::kConditionalLoad] == 2);
  CHECK(instruction_table().size() == 134);
}

TEST_CASE("the G-format opcodes 0x00-0x36 are all present, 0x37-0x3F absent", "[table]") {
  // §4.4: one row per opcode, two rows where bit 0 distinguishes (IDLE/IDLE2, MAXSPEED/LOPOWER).
  std::map<uint32_t, int> rows_per_opcode;
  for (const auto& row : instruction_table()) {
    if ((row.match >> 29) == 0) ++rows_per_opcode[(row.match >> 23) & 0x3F];
  }
  for (uint32_t op = 0; op <= 0x36; ++op) {
    INFO("opcode " << op);
    CHECK(rows_per_opcode[op] == ((op == 0x0C || op == 0x21) ? 2 : 1));
  }
  for (uint32_t op = 0x37; op <= 0x3F; ++op) CHECK(rows_per_opcode.count(op) == 0);
}

TEST_CASE("later-silicon rows are exactly IDLE2, LOPOWER and MAXSPEED", "[table]") {
  std::set<std::string> later;
  for (const auto& row : instruction_table()) {
    if (row.silicon == Silicon::kRev7) later.insert(std::string(row.mnemonic));
  }
  CHECK(later == std::set<std::string>{"IDLE2", "LOPOWER", "MAXSPEED"});
}

TEST_CASE("timing classes follow c30-facts.md §5.3", "[table]") {
  for (const auto& row : instruction_table()) {
    INFO(row_name(row));
    switch (row.klass) {
      case InstructionClass::kConditionalTrap: CHECK(base_cycles(row.timing) == 5); break;
      case InstructionClass::kConditionalReturn:
      case InstructionClass::kConditionalCall: CHECK(base_cycles(row.timing) == 4); break;
      case InstructionClass::kConditionalBranch:
      case InstructionClass::kDecrementBranch: {
        const bool delayed = row.mnemonic.ends_with("D");
        CHECK(row.timing == (delayed ? TimingClass::kDelayedBranch : TimingClass::kStandardBranch));
        break;
      }
      case InstructionClass::kRepeatSingle: CHECK(row.timing == TimingClass::kRepeatSetup); break;
      case InstructionClass::kGeneral:
      case InstructionClass::kThreeOperand:
      case InstructionClass::kParallelMultiply:
      case InstructionClass::kParallelOpStore:
      case InstructionClass::kParallelLoadLoad:
      case InstructionClass::kParallelStoreStore:
      case InstructionClass::kConditionalLoad:
      case InstructionClass::kStack:
      case InstructionClass::kRotate:
      case InstructionClass::kNop: CHECK(row.timing == TimingClass::kSingleCycle); break;
      default: break;
    }
  }
  CHECK(base_cycles(TimingClass::kDelayedBranch) == 1);
  CHECK(base_cycles(TimingClass::kStandardBranch) == 4);
  CHECK(base_cycles(TimingClass::kRepeatSetup) == 4);
}

TEST_CASE("the dispatch table finds the same row as a scan of every row", "[table][decoder]") {
  c30::isa::test::SplitMix64 rng{0xD15A7C4};
  for (int i = 0; i < 200000; ++i) {
    const uint32_t word = rng.next32();
    const DecodedInstruction d = decode(word);
    const InstructionRow* oracle = c30::isa::test::linear_find_row(word);
    if (d.legal()) {
      CHECK(d.row == oracle);
    } else if (d.illegal == IllegalReason::kNoSuchInstruction) {
      CHECK(oracle == nullptr);
    } else {
      CHECK(d.resembles == oracle);
    }
  }
}

TEST_CASE("mnemonic lookup finds canonical spellings, conditions and aliases", "[table]") {
  std::array<const InstructionRow*, 8> found{};
  CHECK(find_rows("ADDF3", found) == 1);
  CHECK(found[0]->semantics == Semantics::kAddF3);
  CHECK(find_rows("addf", found) == 2);  // the 2-operand row and the 3-operand alias
  CHECK(find_rows("BNED", found) == 2);  // register and PC-relative forms
  CHECK(spelled_condition(*found[0], "BNED") == uint8_t{0x06});
  CHECK(find_rows("B", found) == 2);
  CHECK(spelled_condition(*found[0], "B") == uint8_t{0x00});
  CHECK(find_rows("BZUF", found) == 2);
  CHECK(find_rows("LDF", found) == 1);   // the G-format LDF: "LDF" never means LDFU (§4.7 ✔)
  CHECK(find_rows("LDFU", found) == 1);
  CHECK(find_rows("CALLU", found) == 2);
  CHECK(find_rows("CALL", found) == 1);  // the absolute CALL, never CALLcond (§4.7 ✔)
  CHECK(find_rows("TRAP", found) == 1);
  CHECK(find_rows("RETS", found) == 1);
  CHECK(find_rows("MPYF3||ADDF3", found) == 4);
  CHECK(find_rows("mpyf||addf", found) == 4);
  CHECK(find_rows("LDF||LDF", found) == 1);
  CHECK(find_rows("ADDF||STF", found) == 1);
  CHECK(find_rows("XYZZY", found) == 0);
  std::array<char, 16> buffer{};
  CHECK(spell_mnemonic("DB<c>D", 0x14, buffer) == "DBZUFD");
  CHECK(spell_mnemonic("LDI<c>", 0x00, buffer) == "LDIU");
}

TEST_CASE("LDP is LDIU imm16, DP", "[table]") {
  REQUIRE(pseudo_instructions().size() == 1);
  const auto& ldp = pseudo_instructions()[0];
  CHECK(ldp.mnemonic == "LDP");
  CHECK(ldp.fixed_destination == 0x10);
  const DecodedInstruction d = decode(0x50700080);  // ✔ `ldp 0x80` (§4.4)
  REQUIRE(d.legal());
  CHECK(d.row->semantics == ldp.stands_for);
  CHECK(d.operands.condition == ldp.condition);
  CHECK(d.operands.list[1].reg == ldp.fixed_destination);
}
