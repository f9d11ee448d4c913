// Row selection and operand conversion. Every encoding fact comes from the isa
// table; this file only decides which row a written instruction means and turns
// parsed operands into isa::Operand values (range checks, relocations).
#include "asm/instruction_encoder.hpp"

#include <array>
#include <cstdio>

#include "arith/formats.hpp"
#include "coff/coff.hpp"
#include "isa/encoder.hpp"
#include "isa/indirect_modes.hpp"
#include "isa/instruction_table.hpp"
#include "isa/registers.hpp"

namespace c30::as {
namespace {

using isa::InstructionClass;
using isa::InstructionRow;
using isa::OperandSlot;
using isa::SlotKind;
using Kind = ParsedOperand::Kind;

// One written operand (nullptr op = NOP's implicit R0) and the half it belongs to.
struct Arg {
  const ParsedOperand* op = nullptr;
  const Half* half = nullptr;
};

// Why a row did not take the operands. `score` orders failures: the row that
// got furthest (and failed on a value rather than an operand kind) explains best.
struct Failure {
  int score = -1;
  const SourceLine* line = nullptr;
  uint32_t column = 0;
  std::string message;
};

std::string hex(uint64_t value) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "0x%llX", static_cast<unsigned long long>(value));
  return buffer;
}

// ---- what a slot is called and what it accepts (for messages) ----------------------------------

std::string role_of(const InstructionRow& row, std::size_t index) {
  const OperandSlot& slot = row.operands.slots[index];
  switch (slot.kind) {
    case SlotKind::kAbsoluteAddress: return row.semantics == isa::Semantics::kRptB ? "block end address" : "target";
    case SlotKind::kPcRelative: return "target";
    case SlotKind::kTrapVector: return "trap number";
    default: break;
  }
  if (row.klass == InstructionClass::kDecrementBranch) return index == 0 ? "counter register" : "target";
  if (row.klass == InstructionClass::kConditionalBranch || row.klass == InstructionClass::kConditionalCall) return "target";
  const bool second = row.is_parallel() && index >= row.operands.first_half;
  const std::size_t begin = second ? row.operands.first_half : 0;
  const std::size_t end = second || !row.is_parallel() ? row.operands.count : row.operands.first_half;
  const std::size_t n = end - begin, j = index - begin;
  if (n == 1) return row.klass == InstructionClass::kRepeatSingle ? "count" : "operand";
  if (n == 2) {
    if (row.klass == InstructionClass::kThreeOperand) return j == 0 ? "first source" : "second source";
    return j == 0 ? "source" : "destination";
  }
  return j == 0 ? "first source" : j == 1 ? "second source" : "destination";
}

std::string register_set_text(isa::RegisterSet set) {
  switch (set) {
    case isa::RegisterSet::kAny: return "a register";
    case isa::RegisterSet::kExtended: return "a register R0-R7";
    case isa::RegisterSet::kAuxiliary: return "an auxiliary register AR0-AR7";
    case isa::RegisterSet::kR0R1: return "R0 or R1";
    case isa::RegisterSet::kR2R3: return "R2 or R3";
    case isa::RegisterSet::kNone: return "no register";
  }
  return "?";
}

constexpr const char* kShortIndirect = "an indirect operand with displacement 0 or 1 or IR0/IR1 (e.g. *AR0++, *+AR1(IR0))";

std::string expectation(const OperandSlot& slot) {
  switch (slot.kind) {
    case SlotKind::kGeneralSource: {
      std::vector<std::string> parts;
      if (slot.modes & isa::modes::kRegister) parts.push_back(register_set_text(slot.registers));
      if (slot.modes & isa::modes::kDirect) parts.push_back("@address");
      if (slot.modes & isa::modes::kIndirect) parts.push_back("an indirect operand");
      if (slot.modes & isa::modes::kImmediate) {
        switch (slot.immediate) {
          case isa::ImmediateKind::kSigned: parts.push_back("a signed 16-bit immediate"); break;
          case isa::ImmediateKind::kUnsigned: parts.push_back("an unsigned 16-bit immediate"); break;
          case isa::ImmediateKind::kShortFloat: parts.push_back("a short float immediate"); break;
          case isa::ImmediateKind::kNone: break;
        }
      }
      std::string text;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i) text += i + 1 == parts.size() ? " or " : ", ";
        text += parts[i];
      }
      return text;
    }
    case SlotKind::kRegister:
    case SlotKind::kRegisterOffset: return register_set_text(slot.registers);
    case SlotKind::kRegisterOrIndirect: return register_set_text(slot.registers) + " or " + kShortIndirect;
    case SlotKind::kIndirect: return kShortIndirect;
    case SlotKind::kAbsoluteAddress: return "an address (0-0xFFFFFF or a label)";
    case SlotKind::kPcRelative: return "a label or address";
    case SlotKind::kTrapVector: return "a trap number 0-31";
  }
  return "?";
}

// The mnemonic of the half that owns slot `index`, as written.
std::string half_name(const InstructionRow& row, std::size_t index, const std::vector<Arg>& args) {
  if (index < args.size() && args[index].half != nullptr) return upper(args[index].half->mnemonic.text);
  return std::string(row.is_parallel() && index >= row.operands.first_half ? row.parallel_mnemonic : row.mnemonic);
}

// ---- converting one operand for one slot ----------------------------------------------------------

class Converter {
 public:
  Converter(EncoderContext& context, const InstructionRow& row, const std::vector<Arg>& args)
      : ctx_(context), row_(row), args_(args) {}

  std::optional<Fix> fix;
  Failure failure;

  bool convert(std::size_t index, isa::Operand& out) {
    index_ = index;
    const OperandSlot& slot = row_.operands.slots[index];
    const ParsedOperand* op = args_[index].op;
    if (op == nullptr) {  // implicit R0 (NOP)
      out = isa::register_operand(isa::reg::kR0);
      return true;
    }
    switch (slot.kind) {
      case SlotKind::kGeneralSource: return general(slot, *op, out);
      case SlotKind::kRegister:
      case SlotKind::kRegisterOffset:
        if (op->kind != Kind::kRegister) return mismatch(slot, *op);
        return register_in(slot, *op, out);
      case SlotKind::kRegisterOrIndirect:
        if (op->kind == Kind::kRegister) return register_in(slot, *op, out);
        if (op->kind == Kind::kIndirect) return short_indirect(*op, out);
        return mismatch(slot, *op);
      case SlotKind::kIndirect:
        if (op->kind != Kind::kIndirect) return mismatch(slot, *op);
        return short_indirect(*op, out);
      case SlotKind::kAbsoluteAddress: return absolute_address(slot, *op, out);
      case SlotKind::kPcRelative: return pc_relative(slot, *op, out);
      case SlotKind::kTrapVector: return trap_vector(slot, *op, out);
    }
    return mismatch(slot, *op);
  }

  // An error about a value (deeper than a kind mismatch at the same operand).
  bool value_error(const ParsedOperand& op, std::string message, uint32_t column = 0) {
    return fail(2 * static_cast<int>(index_) + 1, column ? column : op.column, std::move(message));
  }

 private:
  EncoderContext& ctx_;
  const InstructionRow& row_;
  const std::vector<Arg>& args_;
  std::size_t index_ = 0;

  const SourceLine* line() const {
    return index_ < args_.size() && args_[index_].half ? args_[index_].half->line : nullptr;
  }
  std::string who() const { return half_name(row_, index_, args_) + "'s " + role_of(row_, index_); }

  bool fail(int score, uint32_t column, std::string message) {
    failure = {score, line(), column, std::move(message)};
    return false;
  }
  bool mismatch(const OperandSlot& slot, const ParsedOperand& op) {
    return fail(2 * static_cast<int>(index_), op.column,
                "expected " + expectation(slot) + " for " + who() + ", got '" + op.text + "'");
  }

  bool eval(const Expr& expr, const ParsedOperand& op, Value& v) {
    EvalError error;
    if (!evaluate(expr, ctx_.resolver, v, error)) return value_error(op, error.message, error.column);
    return true;
  }
  bool integer(const Expr& expr, const ParsedOperand& op, int64_t& value, std::string_view what) {
    Value v;
    if (!eval(expr, op, v)) return false;
    if (v.is_float || v.relocatable()) {
      return value_error(op, std::string(what) + " must be an absolute integer, got '" + op.text + "'");
    }
    value = v.integer;
    return true;
  }

  bool register_in(const OperandSlot& slot, const ParsedOperand& op, isa::Operand& out) {
    if (!isa::in_register_set(op.reg, slot.registers)) {
      return fail(2 * static_cast<int>(index_), op.column,
                  "expected " + register_set_text(slot.registers) + " for " + who() + ", got '" + op.text + "'");
    }
    out = isa::register_operand(op.reg);
    return true;
  }

  // Indirect in the G format: displacement 0-255; d = 0 -> *ARn (§4.2, GNU).
  bool long_indirect(const ParsedOperand& op, isa::Operand& out) {
    const IndirectSyntax& ind = op.indirect;
    const isa::IndirectModeRow* mode = isa::find_indirect_mode(ind.mode);
    uint8_t displacement = 0;
    uint8_t code = ind.mode;
    if (isa::uses_displacement(*mode)) {
      int64_t d = 1;
      if (ind.displacement && !integer(*ind.displacement, op, d, "a displacement")) return false;
      if (d < 0 || d > 255) {
        return value_error(op, "displacement " + std::to_string(d) + " in '" + op.text + "' is outside 0-255",
                           ind.displacement_column);
      }
      displacement = static_cast<uint8_t>(d);
      if (d == 0) code = isa::kIndirectPlainCode;
    }
    out = isa::indirect_operand(code, ind.ar, displacement);
    return true;
  }

  // Indirect in an 8-bit T/parallel field: displacement 0 or 1 only.
  bool short_indirect(const ParsedOperand& op, isa::Operand& out) {
    const IndirectSyntax& ind = op.indirect;
    const isa::IndirectModeRow* mode = isa::find_indirect_mode(ind.mode);
    if (!isa::uses_displacement(*mode)) {
      out = isa::indirect_operand(ind.mode, ind.ar, 0);
      return true;
    }
    int64_t d = 1;
    if (ind.displacement && !integer(*ind.displacement, op, d, "a displacement")) return false;
    if (d != 0 && d != 1) {
      return value_error(op, "3-operand and parallel instructions allow only displacement 0 or 1 (or IR0/IR1); '" +
                                 op.text + "' has " + std::to_string(d),
                         ind.displacement_column);
    }
    out = d == 0 ? isa::indirect_operand(isa::kIndirectPlainCode, ind.ar, 0) : isa::indirect_operand(ind.mode, ind.ar, 1);
    return true;
  }

  bool direct(const ParsedOperand& op, const Value& v, isa::Operand& out) {
    if (v.is_float) return value_error(op, "a direct address must be an integer, got '" + op.text + "'");
    if (v.relocatable()) {
      fix = Fix{coff::kRelPartLs16, v.base};
      out = isa::direct_operand(static_cast<uint16_t>(static_cast<uint64_t>(v.integer) & 0xFFFFu));
      return true;
    }
    if (v.integer < 0 || v.integer > 0xFFFFFF) {
      return value_error(op, "direct address " + std::to_string(v.integer) + " is outside 0-0xFFFFFF");
    }
    out = isa::direct_operand(static_cast<uint16_t>(v.integer & 0xFFFF));
    return true;
  }

  bool immediate(const OperandSlot& slot, const ParsedOperand& op, const Value& v, isa::Operand& out) {
    if (v.relocatable()) {
      return value_error(op, "relocatable value '" + op.text + "' cannot be an immediate of " + who());
    }
    switch (slot.immediate) {
      case isa::ImmediateKind::kSigned:
      case isa::ImmediateKind::kUnsigned: {
        const bool is_signed = slot.immediate == isa::ImmediateKind::kSigned;
        if (v.is_float) {
          return value_error(op, "expected an integer immediate for " + who() + ", got '" + op.text + "'");
        }
        const int64_t low = is_signed ? -32768 : 0;
        if (v.integer < low || v.integer > 65535) {
          return value_error(op, "immediate " + std::to_string(v.integer) + " is out of range for " + who() + " (" +
                                     (is_signed ? "signed: -32768..65535" : "unsigned: 0..65535") + ")");
        }
        out = isa::immediate_operand(static_cast<uint16_t>(static_cast<uint64_t>(v.integer) & 0xFFFFu));
        return true;
      }
      case isa::ImmediateKind::kShortFloat: {
        const double value = v.is_float ? v.real : static_cast<double>(v.integer);
        const c30::Encoded e = c30::encode_short(value);
        if (e.overflow || e.underflow || e.nan) {
          return value_error(op, "short float immediate '" + op.text +
                                     "' is out of range: the exponent must be -7..+7 (magnitude 0.0078125..255.9375, which values from "
                                     "0.00390625 round to, or 0)");
        }
        out = isa::immediate_operand(static_cast<uint16_t>(e.word));
        return true;
      }
      case isa::ImmediateKind::kNone: break;
    }
    return mismatch(slot, op);
  }

  bool general(const OperandSlot& slot, const ParsedOperand& op, isa::Operand& out) {
    switch (op.kind) {
      case Kind::kRegister:
        if (!(slot.modes & isa::modes::kRegister)) return mismatch(slot, op);
        return register_in(slot, op, out);
      case Kind::kIndirect:
        if (!(slot.modes & isa::modes::kIndirect)) return mismatch(slot, op);
        return long_indirect(op, out);
      case Kind::kDirect: {
        if (!(slot.modes & isa::modes::kDirect)) return mismatch(slot, op);
        Value v;
        return eval(*op.expr, op, v) && direct(op, v, out);
      }
      case Kind::kExpression: {
        if (!(slot.modes & (isa::modes::kDirect | isa::modes::kImmediate))) return mismatch(slot, op);
        Value v;
        if (!eval(*op.expr, op, v)) return false;
        // GNU: an expression built on a label or external is a direct operand.
        if (v.address && (slot.modes & isa::modes::kDirect)) return direct(op, v, out);
        if (!(slot.modes & isa::modes::kImmediate)) return mismatch(slot, op);
        return immediate(slot, op, v, out);
      }
    }
    return mismatch(slot, op);
  }

  bool target_value(const OperandSlot& slot, const ParsedOperand& op, Value& v) {
    if (op.kind != Kind::kExpression && op.kind != Kind::kDirect) return mismatch(slot, op);
    if (!eval(*op.expr, op, v)) return false;
    if (v.is_float) return value_error(op, "a branch target must be an integer, got '" + op.text + "'");
    return true;
  }

  bool absolute_address(const OperandSlot& slot, const ParsedOperand& op, isa::Operand& out) {
    Value v;
    if (!target_value(slot, op, v)) return false;
    if (v.relocatable()) {
      fix = Fix{coff::kRelRel24, v.base};
      out = isa::absolute_operand(static_cast<uint32_t>(static_cast<uint64_t>(v.integer) & 0xFFFFFFu));
      return true;
    }
    if (v.integer < 0 || v.integer > 0xFFFFFF) {
      return value_error(op, "address " + std::to_string(v.integer) + " is outside 0-0xFFFFFF");
    }
    out = isa::absolute_operand(static_cast<uint32_t>(v.integer));
    return true;
  }

  bool pc_relative(const OperandSlot& slot, const ParsedOperand& op, isa::Operand& out) {
    Value v;
    if (!target_value(slot, op, v)) return false;
    uint32_t pc = ctx_.offset, target = 0;
    if (v.relocatable()) {
      const auto position = ctx_.resolver.position(v.base);
      if (!position || position->first != ctx_.section) {
        // Another section or an external: the linker finishes it (linker.hpp convention).
        fix = Fix{coff::kRelPcrWord, v.base};
        const int64_t addend = v.integer - static_cast<int64_t>(ctx_.offset) - slot.pc_offset;
        out = isa::pc_relative_operand(static_cast<uint16_t>(static_cast<uint64_t>(addend) & 0xFFFFu));
        return true;
      }
      target = static_cast<uint32_t>(position->second + v.integer);
    } else {
      if (!ctx_.origin) {
        return value_error(op, "PC-relative " + half_name(row_, index_, args_) + " to the absolute address " +
                                   hex(static_cast<uint64_t>(v.integer)) +
                                   " needs the final placement of this section: branch to a label, or use BR/CALL");
      }
      if (v.integer < 0 || v.integer > 0xFFFFFF) {
        return value_error(op, "address " + std::to_string(v.integer) + " is outside 0-0xFFFFFF");
      }
      pc = *ctx_.origin + ctx_.offset;
      target = static_cast<uint32_t>(v.integer);
    }
    uint16_t field = 0;
    if (!isa::pc_relative_field(slot, pc, target, field)) {
      const int64_t distance = static_cast<int64_t>(target) - static_cast<int64_t>(pc) - slot.pc_offset;
      return value_error(op, "branch target '" + op.text + "' is " + std::to_string(distance) +
                                 " words away; a PC-relative displacement reaches -32768..32767");
    }
    out = isa::pc_relative_operand(field);
    return true;
  }

  bool trap_vector(const OperandSlot& slot, const ParsedOperand& op, isa::Operand& out) {
    if (op.kind != Kind::kExpression) return mismatch(slot, op);
    int64_t n = 0;
    if (!integer(*op.expr, op, n, "a trap number")) return false;
    if (n < 0 || n > 31) return value_error(op, "trap number " + std::to_string(n) + " is outside 0-31");
    out = isa::trap_operand(static_cast<uint8_t>(n));
    return true;
  }
};

// ---- trying rows ------------------------------------------------------------------------------

struct Success {
  uint32_t word = 0;
  std::optional<Fix> fix;
  isa::Operands operands;
  const InstructionRow* row = nullptr;
};

bool try_row(const InstructionRow& row, const std::vector<Arg>& args, std::optional<uint8_t> condition,
             EncoderContext& ctx, Success& success, Failure& failure) {
  Converter converter(ctx, row, args);
  isa::Operands operands;
  operands.count = row.operands.count;
  operands.condition = condition.value_or(0);
  for (std::size_t i = 0; i < row.operands.count; ++i) {
    if (!converter.convert(i, operands.list[i])) {
      failure = converter.failure;
      return false;
    }
  }
  const isa::EncodeResult e = isa::encode(row, operands);
  if (!e.ok()) {
    const std::size_t i = e.operand_index < args.size() ? e.operand_index : 0;
    const ParsedOperand* op = i < args.size() ? args[i].op : nullptr;
    failure = {2 * static_cast<int>(i) + 1, i < args.size() && args[i].half ? args[i].half->line : nullptr,
               op ? op->column : 0, upper(row.mnemonic) + ": " + isa::describe_error(e)};
    return false;
  }
  success = {e.word, converter.fix, operands, &row};
  return true;
}

bool ends_with_3(std::string_view name) { return !name.empty() && name.back() == '3'; }

// The argument lists a row may mean for these written operands (count rules of §4.10).
std::vector<std::vector<Arg>> arrangements(const InstructionRow& row, const std::vector<Arg>& args,
                                           std::string_view written, std::size_t first_count) {
  std::vector<std::vector<Arg>> out;
  const std::size_t n = row.operands.count;
  if (row.is_parallel()) {
    if (args.size() == n && first_count == row.operands.first_half) out.push_back(args);
    return out;
  }
  if (args.size() == n) out.push_back(args);
  // absi r1 = absi r1,r1: a register source without its destination.
  if (n == 2 && args.size() == 1 && (row.klass == InstructionClass::kGeneral || row.klass == InstructionClass::kConditionalLoad) &&
      row.operands.slots[0].kind == SlotKind::kGeneralSource && args[0].op && args[0].op->kind == Kind::kRegister) {
    out.push_back({args[0], args[0]});
  }
  // addi3 r1,r2 = addi3 r1,r2,r2 (only with the "3" written).
  if (n == 3 && args.size() == 2 && row.klass == InstructionClass::kThreeOperand && ends_with_3(written) &&
      args[1].op && args[1].op->kind == Kind::kRegister) {
    out.push_back({args[0], args[1], args[1]});
  }
  // NOP: the register operand R0 is written as nothing.
  if (n == 1 && args.empty() && row.operands.slots[0].implicit_r0) out.push_back({Arg{}});
  return out;
}

bool is_commutative(std::string_view name) {
  for (std::string_view c : {"ADDF3", "ADDI3", "AND3", "MPYF3", "MPYI3", "OR3", "XOR3"}) {
    if (name == c) return true;
  }
  return false;
}

std::string count_text(const std::vector<std::size_t>& counts) {
  std::string text;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (i) text += i + 1 == counts.size() ? " or " : ", ";
    text += std::to_string(counts[i]);
  }
  return text;
}

// TI calls these parallel combinations undefined; GNU's and TI's assemblers warn.
void parallel_warnings(const Success& s, const Statement& st, std::vector<Report>& reports) {
  const auto& ops = s.operands.list;
  const SourceLine* line = st.bars_line ? st.bars_line : st.line;
  if (s.row->klass == InstructionClass::kParallelLoadLoad && ops[1].reg == ops[3].reg) {
    reports.push_back({line, st.bars_column,
                       "both loads of this parallel pair write " + std::string(isa::register_name(ops[1].reg)) +
                           "; TI leaves the result undefined",
                       true});
  }
  if (s.row->klass == InstructionClass::kParallelStoreStore) {
    // Same address: same ARn and the same address formula (post-modify forms use ARn itself).
    const auto key = [](const isa::Operand& op) {
      const isa::IndirectModeRow* m = isa::find_indirect_mode(op.mod);
      const bool uses_arn = m->index == isa::IndexSource::kNone ||
                           (m->modify != isa::Modify::kUnchanged && m->modify != isa::Modify::kPre);
      return uses_arn ? std::array<int, 4>{op.ar, -1, 0, 0}
                      : std::array<int, 4>{op.ar, static_cast<int>(m->index), m->subtract ? 1 : 0, op.displacement};
    };
    if (key(ops[1]) == key(ops[3])) {
      reports.push_back({line, st.bars_column, "both stores of this parallel pair write the same address; TI leaves the result undefined", true});
    }
  }
}

// LDP addr: LDIU page, DP (isa pseudo_instructions(), c30-facts.md §4.4, §4.10).
bool encode_ldp(const Statement& st, EncoderContext& ctx, EncodedInstruction& out, std::vector<Report>& reports) {
  const isa::PseudoInstruction& ldp = isa::pseudo_instructions()[0];
  const InstructionRow* row = nullptr;
  for (const auto& r : isa::instruction_table()) {
    if (r.semantics == ldp.stands_for) row = &r;
  }
  const Half& h = *st.first;
  const auto error = [&](uint32_t column, std::string message) {
    reports.push_back({h.line, column, std::move(message), false});
    return false;
  };
  if (h.operands.empty() || h.operands.size() > 2) {
    return error(h.mnemonic.column, "LDP takes 1 operand (a page or an address), got " + std::to_string(h.operands.size()));
  }
  if (h.operands.size() == 2 && (h.operands[1].kind != Kind::kRegister || h.operands[1].reg != ldp.fixed_destination)) {
    return error(h.operands[1].column, "expected DP as LDP's destination, got '" + h.operands[1].text + "'");
  }
  const ParsedOperand& op = h.operands[0];
  if (op.kind != Kind::kDirect && op.kind != Kind::kExpression) {
    return error(op.column, "expected a page number or an address for LDP, got '" + op.text + "'");
  }
  Value v;
  EvalError e;
  if (!evaluate(*op.expr, ctx.resolver, v, e)) return error(e.column, e.message);
  if (v.is_float) return error(op.column, "LDP needs an integer, got '" + op.text + "'");
  uint32_t field = 0;
  if (v.relocatable()) {
    if (v.integer < -32768 || v.integer > 32767) {
      return error(op.column, "LDP's addend " + std::to_string(v.integer) + " does not fit the relocation (-32768..32767)");
    }
    out.fix = Fix{coff::kRelPartMs8, v.base};
    field = static_cast<uint32_t>(static_cast<uint64_t>(v.integer) & 0xFFFFu);
  } else if (op.kind == Kind::kDirect || v.address) {
    if (v.integer < 0 || v.integer > 0xFFFFFF) return error(op.column, "address " + std::to_string(v.integer) + " is outside 0-0xFFFFFF");
    field = static_cast<uint32_t>(v.integer >> 16) & 0xFFu;
  } else {
    if (v.integer < 0 || v.integer > 0xFFFF) {
      return error(op.column, "LDP takes a data-page number (0-255) or a label, got the constant '" + op.text +
                                  "'; write 'LDP @" + op.text + "' for the page of an address (bits 23-16)");
    }
    field = static_cast<uint32_t>(v.integer);
  }
  isa::Operands operands;
  operands.condition = ldp.condition;
  operands.count = 2;
  operands.list[0] = isa::immediate_operand(static_cast<uint16_t>(field));
  operands.list[1] = isa::register_operand(ldp.fixed_destination);
  const isa::EncodeResult r = isa::encode(*row, operands);
  if (!r.ok()) return error(op.column, "LDP: " + isa::describe_error(r));
  out.word = r.word;
  return true;
}

}  // namespace

bool encode_instruction(const Statement& st, EncoderContext& ctx, EncodedInstruction& out, std::vector<Report>& reports) {
  out = {};
  const Half& first = *st.first;
  const std::string first_name = upper(first.mnemonic.text);
  if (!st.second && first_name == "LDP") return encode_ldp(st, ctx, out, reports);

  std::array<const InstructionRow*, 32> buffer{};
  std::vector<Arg> args;
  std::size_t first_count = first.operands.size();
  std::string name = first_name;
  std::size_t found = 0;
  if (st.second) {
    const std::string second_name = upper(st.second->mnemonic.text);
    name = first_name + "||" + second_name;
    found = isa::find_rows(name, buffer);
    bool reversed = false;
    if (found == 0) {
      // GNU also accepts the store (or the add) written first.
      found = isa::find_rows(second_name + "||" + first_name, buffer);
      for (std::size_t i = 0; i < std::min(found, buffer.size()); ++i) {
        const auto k = buffer[i]->klass;
        if (k != InstructionClass::kParallelOpStore && k != InstructionClass::kParallelMultiply) found = 0;
      }
      reversed = found != 0;
    }
    if (found == 0) {
      reports.push_back({st.bars_line, st.bars_column,
                         "'" + first_name + " || " + second_name + "' is not a parallel pair of the C30", false});
      return false;
    }
    const Half& a = reversed ? *st.second : first;
    const Half& b = reversed ? first : *st.second;
    first_count = a.operands.size();
    for (const auto& op : a.operands) args.push_back({&op, &a});
    for (const auto& op : b.operands) args.push_back({&op, &b});
  } else {
    found = isa::find_rows(name, buffer);
    for (const auto& op : first.operands) args.push_back({&op, &first});
    if (found == 0) {
      reports.push_back({first.line, first.mnemonic.column, "unknown instruction '" + std::string(first.mnemonic.text) + "'", false});
      return false;
    }
  }
  found = std::min(found, buffer.size());

  Failure best;
  std::vector<std::size_t> counts;
  const auto attempt = [&](const std::vector<Arg>& list, Success& success) {
    for (std::size_t r = 0; r < found; ++r) {
      const InstructionRow& row = *buffer[r];
      std::optional<uint8_t> condition;
      if (row.has_condition()) condition = isa::spelled_condition(row, name);
      const std::size_t n = row.operands.count;
      if (std::find(counts.begin(), counts.end(), n) == counts.end()) counts.push_back(n);
      for (const auto& arranged : arrangements(row, list, name, first_count)) {
        Failure failure;
        if (try_row(row, arranged, condition, ctx, success, failure)) return true;
        if (failure.score > best.score) best = failure;
      }
    }
    return false;
  };

  Success success;
  bool ok = attempt(args, success);
  // Commutative sources in the other order (GNU's table lists both for these).
  if (!ok && st.second && first_count >= 2 && buffer[0]->is_parallel()) {
    const auto klass = buffer[0]->klass;
    const std::string_view op = buffer[0]->mnemonic;
    const bool swappable = (klass == InstructionClass::kParallelMultiply && (op == "MPYF3" || op == "MPYI3")) ||
                           (klass == InstructionClass::kParallelOpStore && is_commutative(op));
    if (swappable) {
      std::vector<Arg> swapped = args;
      std::swap(swapped[0], swapped[1]);
      const Failure keep = best;
      ok = attempt(swapped, success);
      if (!ok) best = keep;  // explain with the operands as written
    }
  }
  if (!ok) {
    if (best.score < 0) {
      std::sort(counts.begin(), counts.end());
      if (st.second) {
        reports.push_back({first.line, first.mnemonic.column,
                           "wrong number of operands for the parallel pair " + first_name + " || " +
                               upper(st.second->mnemonic.text),
                           false});
      } else {
        reports.push_back({first.line, first.mnemonic.column,
                           first_name + " takes " + count_text(counts) + " operand" +
                               (counts.size() == 1 && counts[0] == 1 ? "" : "s") + ", got " +
                               std::to_string(first.operands.size()),
                           false});
      }
    } else {
      reports.push_back({best.line ? best.line : first.line, best.column, best.message, false});
    }
    return false;
  }
  if (success.row->silicon == isa::Silicon::kRev7 && ctx.silicon_revision < 7) {
    reports.push_back({first.line, first.mnemonic.column,
                       first_name + " needs C30 silicon revision 7 or later (assemble with --mrev 7)", false});
    return false;
  }
  if (st.second) parallel_warnings(success, st, reports);
  out.word = success.word;
  out.fix = success.fix;
  return true;
}

}  // namespace c30::as
