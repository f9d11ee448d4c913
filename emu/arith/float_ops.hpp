// Floating-point instructions of the TMS320C30, bit-exact to TI's rules
// (TI-UG chapter 5 flowcharts and the chapter-13 instruction pages).
//
// Every operation takes its operands already converted to extended precision
// (memory singles via from_single, immediates via from_short) and updates the
// condition flags in `st` as the instruction would: the flags it affects are
// set or cleared, LV/LUF are latched, every other ST bit is left alone.
// Whether those flags reach the real ST is the core's decision (R0-R7 only).
//
// Operand order follows the instruction's fields: for two-operand forms
// `OP src, dst` the first parameter is dst (the value in the register), the
// second src; for SUBF `dst - src`, for SUBRF `src - dst`.
//
// Deliberate choices where TI's text leaves room are listed in docs/fidelity.md.
//
// ADDF, SUBF, SUBRF, CMPF and MPYF are defined inline (below, on the internal
// significand.hpp) so that the emulator's instruction handlers, which name
// them as template arguments, compile them into their own code.
#pragma once

#include <cstdint>

#include "arith/formats.hpp"
#include "arith/significand.hpp"

namespace c30 {

[[gnu::always_inline]] inline Extended addf(Extended dst, Extended src, uint32_t& st) {  // dst + src
  return detail::add_core<false>(dst, src, st);
}
[[gnu::always_inline]] inline Extended subf(Extended dst, Extended src, uint32_t& st) {  // dst - src
  return detail::add_core<true>(dst, src, st);
}
[[gnu::always_inline]] inline Extended subrf(Extended dst, Extended src, uint32_t& st) {  // src - dst
  return detail::add_core<true>(src, dst, st);
}
// dst * src (24-bit mantissas)
[[gnu::always_inline]] inline Extended mpyf(Extended dst, Extended src, uint32_t& st) {
  return detail::mpy_core(dst, src, st);
}
[[gnu::always_inline]] inline void cmpf(Extended dst, Extended src, uint32_t& st) {  // flags of dst - src
  detail::add_core<true>(dst, src, st);
}

Extended negf(Extended src, uint32_t& st);                 // -src
Extended absf(Extended src, uint32_t& st);                 // |src|

Extended float_(uint32_t src, uint32_t& st);  // FLOAT: 32-bit integer -> extended (exact)
uint32_t fix(Extended src, uint32_t& st);     // FIX: floor to a 32-bit integer, saturating

Extended norm(Extended src, uint32_t& st);  // NORM: normalise an unnormalised mantissa
Extended rnd(Extended src, uint32_t& st);   // RND: round to single precision (8 LSBs 0)

Extended lde(Extended dst, Extended src);  // LDE: exponent of src into dst; no flags
Extended ldm(Extended dst, Extended src);  // LDM: mantissa of src into dst; no flags
Extended ldf(Extended src, uint32_t& st);  // LDF/LDFI/POPF: flags N, Z; V = UF = 0
uint32_t stf(Extended src);                // STF/STFI/PUSHF: truncate to single; no flags

}  // namespace c30
