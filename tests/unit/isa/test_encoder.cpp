// The encoder as the assembler will call it: structured operands in, a word or
// an error out.
#include <catch2/catch.hpp>

#include "isa/decoder.hpp"
#include "isa/encoder.hpp"
#include "isa/instruction_table.hpp"
#include "isa/registers.hpp"

using namespace c30::isa;

namespace {

const InstructionRow& row_for(Semantics key) {
  for (const auto& row : instruction_table()) {
    if (row.semantics == key) return row;
  }
  FAIL("no row");
  return instruction_table()[0];
}

Operands make(std::initializer_list<Operand> list, uint8_t condition = 0) {
  Operands ops;
  ops.condition = condition;
  for (const auto& op : list) ops.list[ops.count++] = op;
  return ops;
}

}  // namespace

TEST_CASE("encoding from structured operands reproduces GNU's words", "[encoder]") {
  CHECK(encode(row_for(Semantics::kAddI), make({immediate_operand(0xFFFF), register_operand(2)})).word == 0x0262FFFF);
  CHECK(encode(row_for(Semantics::kStI), make({register_operand(1), indirect_operand(0x01, 0, 3)})).word == 0x15410803);
  CHECK(encode(row_for(Semantics::kAddI3), make({indirect_operand(0x19, 1, 0), indirect_operand(0x18, 2, 0),
                                                 register_operand(0)}))
            .word == 0x2160C2C9);
  CHECK(encode(row_for(Semantics::kTrapCond), make({trap_operand(27)}, 0x05)).word == 0x7405003B);
  CHECK(encode(row_for(Semantics::kLdICond), make({immediate_operand(0x80), register_operand(reg::kDP)})).word ==
        0x50700080);
}

TEST_CASE("encoder range and set checks return errors", "[encoder]") {
  const auto& addi = row_for(Semantics::kAddI);
  const auto& addf = row_for(Semantics::kAddF);
  const auto& addf3 = row_for(Semantics::kAddF3);
  const auto& stf = row_for(Semantics::kStF);
  const auto& br = row_for(Semantics::kBr);
  const auto& bu = row_for(Semantics::kBCondRel);

  const auto bad = [](const EncodeResult& r, FieldError field, uint8_t index) {
    CHECK(r.error == EncodeError::kBadOperand);
    CHECK(r.field_error == field);
    CHECK(r.operand_index == index);
    CHECK(!describe_error(r).empty());
  };
  CHECK(encode(addi, make({register_operand(1)})).error == EncodeError::kWrongOperandCount);
  Operand too_wide = immediate_operand(0);
  too_wide.value = 0x10000;
  bad(encode(addi, make({too_wide, register_operand(0)})), FieldError::kValueOutOfRange, 0);
  bad(encode(addi, make({register_operand(0x1C), register_operand(0)})), FieldError::kReservedRegister, 0);
  bad(encode(addf, make({register_operand(reg::kAR0), register_operand(0)})), FieldError::kRegisterNotAllowed, 0);
  bad(encode(addf, make({register_operand(0), register_operand(reg::kSP)})), FieldError::kRegisterNotAllowed, 1);
  bad(encode(stf, make({register_operand(1), immediate_operand(5)})), FieldError::kModeNotAllowed, 1);
  bad(encode(stf, make({register_operand(1), register_operand(2)})), FieldError::kModeNotAllowed, 1);
  bad(encode(addi, make({indirect_operand(0x1A, 0, 0), register_operand(0)})), FieldError::kReservedIndirectMode, 0);
  bad(encode(addi, make({indirect_operand(0x18, 0, 4), register_operand(0)})), FieldError::kNonZeroUnusedBits, 0);
  bad(encode(addi, make({indirect_operand(0x00, 8, 1), register_operand(0)})), FieldError::kValueOutOfRange, 0);
  // 8-bit indirect fields: d is implied (1 with a displacement mode, none otherwise).
  bad(encode(addf3, make({indirect_operand(0x00, 0, 5), register_operand(1), register_operand(2)})),
      FieldError::kImpliedDisplacement, 0);
  CHECK(encode(addf3, make({indirect_operand(0x00, 0, 1), register_operand(1), register_operand(2)})).ok());
  bad(encode(br, make({absolute_operand(0x1000000)})), FieldError::kValueOutOfRange, 0);
  bad(encode(br, make({register_operand(0)})), FieldError::kModeNotAllowed, 0);
  CHECK(encode(bu, make({pc_relative_operand(0)}, 0x0B)).error == EncodeError::kReservedCondition);
  CHECK(encode(addi, make({register_operand(0), register_operand(0)}, 0x05)).error == EncodeError::kReservedCondition);
}

TEST_CASE("PC-relative displacement fields from targets", "[encoder]") {
  const auto& bu = row_for(Semantics::kBCondRel);
  const auto& bud = row_for(Semantics::kBCondDRel);
  uint16_t field = 0;
  // ✔ at 6: bu start (0) = 0x6A00FFF9; at 7: bud start = 0x6A20FFF6 (§4.7)
  REQUIRE(pc_relative_field(bu.operands.slots[0], 6, 0, field));
  CHECK(encode(bu, make({pc_relative_operand(field)})).word == 0x6A00FFF9);
  REQUIRE(pc_relative_field(bud.operands.slots[0], 7, 0, field));
  CHECK(encode(bud, make({pc_relative_operand(field)})).word == 0x6A20FFF6);
  // range: PC + 1 + 32767 reachable, PC + 1 + 32768 not; -32768 reachable
  CHECK(pc_relative_field(bu.operands.slots[0], 0x1000, 0x1000 + 1 + 32767, field));
  CHECK_FALSE(pc_relative_field(bu.operands.slots[0], 0x1000, 0x1000 + 1 + 32768, field));
  CHECK(pc_relative_field(bu.operands.slots[0], 0x9000, 0x9000 + 1 - 32768, field));
  CHECK(field == 0x8000);
  // 24-bit wrap-around: from the top of memory forward to 0
  CHECK(pc_relative_field(bu.operands.slots[0], 0xFFFFFE, 0x000002, field));
  CHECK(pc_relative_target(bu.operands.slots[0], pc_relative_operand(field), 0xFFFFFE) == 0x000002);
}
