// The decoder: dispatch on bits 31-21, then match/mask, then the operand slots.
#include "isa/decoder.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

#include "isa/conditions.hpp"
#include "isa/foreign_encodings.hpp"
#include "isa/instruction_table.hpp"

namespace c30::isa {
namespace {

constexpr unsigned kDispatchShift = 21;                     // index = bits 31-21
constexpr std::size_t kDispatchSize = std::size_t{1} << (32 - kDispatchShift);
constexpr std::size_t kMaxRowsPerBucket = 3;                // IDLE/IDLE2 share one bucket; 3 is headroom

// The rows that can match a word whose bits 31-21 are the bucket's index.
struct Bucket {
  uint8_t count = 0;
  std::array<uint8_t, kMaxRowsPerBucket> rows{};
};
using DispatchTable = std::array<Bucket, kDispatchSize>;

// A row can match words of bucket `index` if its fixed bits within 31-21 agree.
bool row_fits_bucket(const InstructionRow& row, uint32_t index) {
  const uint32_t high_mask = row.mask >> kDispatchShift;
  return (index & high_mask) == (row.match >> kDispatchShift);
}

DispatchTable build_dispatch_table() {
  DispatchTable table{};
  const auto rows = instruction_table();
  static_assert(kMaxRowsPerBucket <= 255);
  for (uint32_t index = 0; index < kDispatchSize; ++index) {
    Bucket& bucket = table[index];
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (!row_fits_bucket(rows[r], index)) continue;
      if (bucket.count == kMaxRowsPerBucket) {
        // A table error, not a runtime condition: the overlap tests catch it first.
        std::fprintf(stderr, "c30 isa: more than %zu rows in dispatch bucket 0x%03X\n", kMaxRowsPerBucket, index);
        std::abort();
      }
      bucket.rows[bucket.count++] = static_cast<uint8_t>(r);
    }
  }
  return table;
}

const DispatchTable& dispatch_table() {
  static const DispatchTable table = build_dispatch_table();
  return table;
}

const InstructionRow* find_row(uint32_t word) {
  const Bucket& bucket = dispatch_table()[word >> kDispatchShift];
  const auto rows = instruction_table();
  for (uint8_t i = 0; i < bucket.count; ++i) {
    const InstructionRow& row = rows[bucket.rows[i]];
    if (row.matches(word)) return &row;
  }
  return nullptr;
}

// Marks `out` illegal (one object all the way through decode, so it is built in place).
DecodedInstruction& mark_illegal(DecodedInstruction& out, IllegalReason reason, const InstructionRow* resembles) {
  out.illegal = reason;
  out.resembles = resembles;
  out.operands = {};
  return out;
}

}  // namespace

std::span<const Operand> DecodedInstruction::first_operands() const {
  const uint8_t n = row != nullptr ? row->operands.first_half : 0;
  return {operands.list.data(), n};
}

std::span<const Operand> DecodedInstruction::second_operands() const {
  if (row == nullptr) return {};
  const uint8_t first = row->operands.first_half;
  return {operands.list.data() + first, static_cast<std::size_t>(operands.count - first)};
}

DecodedInstruction decode(uint32_t word, DecodeOptions options) {
  DecodedInstruction out;
  out.word = word;
  const InstructionRow* row = find_row(word);
  if (row == nullptr) return mark_illegal(out, IllegalReason::kNoSuchInstruction, nullptr);
  if (static_cast<uint8_t>(row->silicon) > static_cast<uint8_t>(options.silicon)) {
    return mark_illegal(out, IllegalReason::kLaterSilicon, row);
  }
  if (row->has_condition()) {
    const uint32_t code = BitField{row->condition_lsb, 5}.extract(word);
    if (find_condition(code) == nullptr) return mark_illegal(out, IllegalReason::kReservedCondition, row);
    out.operands.condition = static_cast<uint8_t>(code);
  }
  const auto slots = row->operands.all();
  for (uint8_t i = 0; i < slots.size(); ++i) {
    const FieldError error = decode_slot(slots[i], word, out.operands.list[i]);
    if (error != FieldError::kNone) {
      out.field_error = error;
      out.operand_index = i;
      return mark_illegal(out, IllegalReason::kBadOperand, row);
    }
  }
  out.operands.count = static_cast<uint8_t>(slots.size());
  out.row = row;
  return out;
}

std::string describe_illegal(const DecodedInstruction& decoded) {
  if (decoded.legal()) return {};
  std::string text;
  if (decoded.resembles != nullptr) {
    text += decoded.resembles->mnemonic;
    if (decoded.resembles->is_parallel()) {
      text += "||";
      text += decoded.resembles->parallel_mnemonic;
    }
    text += ": ";
  }
  switch (decoded.illegal) {
    case IllegalReason::kNone: break;
    case IllegalReason::kNoSuchInstruction: text += "no C30 instruction has this encoding"; break;
    case IllegalReason::kLaterSilicon: text += "needs C30 silicon revision 7.0 or later"; break;
    case IllegalReason::kReservedCondition: text += "reserved condition code"; break;
    case IllegalReason::kBadOperand:
      text += "operand " + std::to_string(decoded.operand_index + 1) + ": ";
      text += field_error_text(decoded.field_error);
      break;
  }
  if (const std::string_view foreign = foreign_form(decoded.word); !foreign.empty()) {
    text += " (";
    text += foreign;
    text += ")";
  }
  return text;
}

}  // namespace c30::isa
