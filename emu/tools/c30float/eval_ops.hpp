// The operations `c30float eval` knows: one row per instruction, naming how its
// operands are read and how its result is printed.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "arith/formats.hpp"

namespace c30::tools {

enum class OperandKind { Float, Int };
enum class ResultKind { Register, Integer, SingleWord, FlagsOnly };

// One evaluated operation: the chip's operand order is `OP src, dst`, so for a
// binary op the first operand is src and the second dst (SUBF a b = b - a).
struct EvalOp {
  std::string_view name;
  int arity;                 // 1 or 2
  OperandKind operands;      // how A and B are parsed
  ResultKind result;
  bool integer_flags;        // print C= as well
  // Exactly one of these is set, by the kinds above.
  Extended (*float_binary)(Extended dst, Extended src, uint32_t& st) = nullptr;
  Extended (*float_unary)(Extended src, uint32_t& st) = nullptr;
  uint32_t (*int_binary)(uint32_t dst, uint32_t src, uint32_t& st) = nullptr;
  uint32_t (*int_unary)(uint32_t src, uint32_t& st) = nullptr;
  uint32_t (*float_to_int)(Extended src, uint32_t& st) = nullptr;
  Extended (*int_to_float)(uint32_t src, uint32_t& st) = nullptr;
};

std::span<const EvalOp> eval_ops();
const EvalOp* find_eval_op(std::string_view name);  // case-insensitive

}  // namespace c30::tools
