#include "eval_ops.hpp"

#include <array>
#include <cctype>

#include "arith/float_ops.hpp"
#include "arith/int_ops.hpp"

namespace c30::tools {

namespace {

// Adapters for the few operations whose library form has no flags argument or
// no result, so every row has one of the uniform signatures above.
Extended cmpf_flags(Extended dst, Extended src, uint32_t& st) {
  cmpf(dst, src, st);
  return kZero;
}
uint32_t cmpi_flags(uint32_t dst, uint32_t src, uint32_t& st) {
  cmpi(dst, src, st);
  return 0;
}
uint32_t tstb_flags(uint32_t dst, uint32_t src, uint32_t& st) {
  tstb(dst, src, st);
  return 0;
}
uint32_t subc_(uint32_t dst, uint32_t src, uint32_t&) { return subc(dst, src); }
Extended lde_(Extended dst, Extended src, uint32_t&) { return lde(dst, src); }
Extended ldm_(Extended dst, Extended src, uint32_t&) { return ldm(dst, src); }
uint32_t stf_(Extended src, uint32_t&) { return stf(src); }

constexpr EvalOp fbin(std::string_view n, Extended (*f)(Extended, Extended, uint32_t&),
                      ResultKind r = ResultKind::Register) {
  EvalOp op{n, 2, OperandKind::Float, r, false};
  op.float_binary = f;
  return op;
}
constexpr EvalOp fun(std::string_view n, Extended (*f)(Extended, uint32_t&)) {
  EvalOp op{n, 1, OperandKind::Float, ResultKind::Register, false};
  op.float_unary = f;
  return op;
}
constexpr EvalOp ibin(std::string_view n, uint32_t (*f)(uint32_t, uint32_t, uint32_t&),
                      ResultKind r = ResultKind::Integer) {
  EvalOp op{n, 2, OperandKind::Int, r, true};
  op.int_binary = f;
  return op;
}
constexpr EvalOp iun(std::string_view n, uint32_t (*f)(uint32_t, uint32_t&)) {
  EvalOp op{n, 1, OperandKind::Int, ResultKind::Integer, true};
  op.int_unary = f;
  return op;
}
constexpr EvalOp f2i(std::string_view n, uint32_t (*f)(Extended, uint32_t&), ResultKind r) {
  EvalOp op{n, 1, OperandKind::Float, r, false};
  op.float_to_int = f;
  return op;
}
constexpr EvalOp i2f(std::string_view n, Extended (*f)(uint32_t, uint32_t&)) {
  EvalOp op{n, 1, OperandKind::Int, ResultKind::Register, false};
  op.int_to_float = f;
  return op;
}

const std::array kOps{
    fbin("ADDF", addf),   fbin("SUBF", subf),  fbin("SUBRF", subrf), fbin("MPYF", mpyf),
    fbin("CMPF", cmpf_flags, ResultKind::FlagsOnly),
    fun("NEGF", negf),    fun("ABSF", absf),   fun("NORM", norm),    fun("RND", rnd),
    fun("LDF", ldf),      fbin("LDE", lde_),   fbin("LDM", ldm_),
    f2i("FIX", fix, ResultKind::Integer),      f2i("STF", stf_, ResultKind::SingleWord),
    i2f("FLOAT", float_),
    ibin("ADDI", addi),   ibin("ADDC", addc),  ibin("SUBI", subi),   ibin("SUBB", subb),
    ibin("SUBRI", subri), ibin("SUBRB", subrb), ibin("SUBC", subc_), ibin("MPYI", mpyi),
    ibin("CMPI", cmpi_flags, ResultKind::FlagsOnly),
    iun("NEGI", negi),    iun("NEGB", negb),   iun("ABSI", absi),
    ibin("AND", and_),    ibin("ANDN", andn),  ibin("OR", or_),      ibin("XOR", xor_),
    iun("NOT", not_),     ibin("TSTB", tstb_flags, ResultKind::FlagsOnly),
    ibin("ASH", ash),     ibin("LSH", lsh),
    iun("ROL", rol),      iun("ROLC", rolc),   iun("ROR", ror),      iun("RORC", rorc),
};

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) != b[i]) return false;
  }
  return true;
}

}  // namespace

std::span<const EvalOp> eval_ops() { return kOps; }

const EvalOp* find_eval_op(std::string_view name) {
  for (const EvalOp& op : kOps) {
    if (same_name(name, op.name)) return &op;
  }
  return nullptr;
}

}  // namespace c30::tools
