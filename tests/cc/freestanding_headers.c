/* The freestanding headers: every scalar is a 32-bit word (CHAR_BIT 32), floats are the
 * C30's single precision. */
#include <float.h>
#include <limits.h>
#include <stddef.h>
#include <stdint.h>

struct pair { int a; float b[3]; int c; };
volatile float one = 1.0f, big = FLT_MAX, small = FLT_MIN;
float stored;

int main(void) {
  int32_t i = INT32_MIN;
  uint32_t u = UINT32_MAX;
  size_t n = sizeof(struct pair);
  ptrdiff_t d = &((int *)0)[5] - (int *)0;
  if (CHAR_BIT != 32 || sizeof(int_least8_t) != 1 || sizeof(intptr_t) != 1) return 1;
  if (i != INT_MIN || i + 1 != -INT_MAX || (unsigned)i != 0x80000000u) return 2;
  if (u != UINT_MAX || u + 1u != 0u || SIZE_MAX != UINT_MAX) return 3;
  if (n != 5 || offsetof(struct pair, c) != 4 || d != 5) return 4;
  if (CHAR_MIN >= 0 || SCHAR_MAX != INT_MAX || LONG_MAX != INT_MAX) return 5;
  if (NULL != (void *)0) return 6;
  /* FLT_MAX is the largest single: doubling it saturates (MPYF overflow, to the largest
   * extended value in the register), and the store truncates that to FLT_MAX */
  stored = big * 2.0f;
  if (stored != FLT_MAX || big <= 3.4e38f) return 7;
  /* FLT_EPSILON: 1 + eps survives a store, 1 + eps/2 does not (STF keeps 23 fraction bits) */
  stored = one + FLT_EPSILON;
  if (stored == 1.0f) return 8;
  stored = one + FLT_EPSILON / 2.0f;
  if (stored != 1.0f) return 9;
  /* FLT_MIN is the smallest non-zero magnitude: half of it underflows to 0 */
  if (small == 0.0f || small * 0.5f != 0.0f) return 10;
  if (FLT_MANT_DIG != 24 || FLT_RADIX != 2 || DBL_MANT_DIG != FLT_MANT_DIG) return 11;
  if (INT32_C(7) + UINT32_C(1) != 8u) return 12;
  return 0;
}
