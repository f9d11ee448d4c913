// Integer, logical and shift instructions of the TMS320C30 (TI-UG chapter 13).
//
// Operands are the 32-bit words the instruction reads (an R register's bits
// 31-0; immediates already sign- or zero-extended). Each function returns the
// 32-bit result and updates the flags it affects in `st`; C and OVM are read
// from `st` where the instruction uses them.
//
// Flags follow TI-UG 13-28: N and Z come from the infinitely precise result
// when an operation overflows or is a compare, V = "result does not fit in 32
// bits", C = carry out of bit 31 (add) or borrow (subtract). With OVM = 1 an
// overflowing result saturates to 0x7FFFFFFF / 0x80000000 (by the true sign).
//
// Two-operand order is (dst, src) as the fields hold them: SUBI = dst - src,
// SUBRI = src - dst, ASH/LSH shift dst by the count in src.
#pragma once

#include <cstdint>

namespace c30 {

uint32_t addi(uint32_t dst, uint32_t src, uint32_t& st);   // dst + src
uint32_t addc(uint32_t dst, uint32_t src, uint32_t& st);   // dst + src + C
uint32_t subi(uint32_t dst, uint32_t src, uint32_t& st);   // dst - src
uint32_t subb(uint32_t dst, uint32_t src, uint32_t& st);   // dst - src - C
uint32_t subri(uint32_t dst, uint32_t src, uint32_t& st);  // src - dst
uint32_t subrb(uint32_t dst, uint32_t src, uint32_t& st);  // src - dst - C
uint32_t subc(uint32_t dst, uint32_t src);                 // division step; no flags
uint32_t negi(uint32_t src, uint32_t& st);                 // 0 - src
uint32_t negb(uint32_t src, uint32_t& st);                 // 0 - src - C
uint32_t absi(uint32_t src, uint32_t& st);                 // |src|
void cmpi(uint32_t dst, uint32_t src, uint32_t& st);       // flags of dst - src
uint32_t mpyi(uint32_t dst, uint32_t src, uint32_t& st);   // low 32 of sext24 * sext24

uint32_t and_(uint32_t dst, uint32_t src, uint32_t& st);   // dst & src
uint32_t andn(uint32_t dst, uint32_t src, uint32_t& st);   // dst & ~src
uint32_t or_(uint32_t dst, uint32_t src, uint32_t& st);    // dst | src
uint32_t xor_(uint32_t dst, uint32_t src, uint32_t& st);   // dst ^ src
uint32_t not_(uint32_t src, uint32_t& st);                 // ~src
void tstb(uint32_t dst, uint32_t src, uint32_t& st);       // flags of dst & src

// Shift count = the low 7 bits of `count`, sign-extended (-64..+63):
// positive shifts left, negative right.
uint32_t ash(uint32_t dst, uint32_t count, uint32_t& st);  // arithmetic
uint32_t lsh(uint32_t dst, uint32_t count, uint32_t& st);  // logical

uint32_t rol(uint32_t dst, uint32_t& st);   // rotate left 1, C = bit rotated out
uint32_t rolc(uint32_t dst, uint32_t& st);  // rotate left through C
uint32_t ror(uint32_t dst, uint32_t& st);   // rotate right 1
uint32_t rorc(uint32_t dst, uint32_t& st);  // rotate right through C

}  // namespace c30
