/* float.h for c30cc (freestanding C): float and double are both the C30's single
 * precision (TI format, not IEEE; docs/c-subset.md, c30-facts.md §2): value =
 * (1.f) * 2^E with a 23-bit fraction f and -127 <= E <= 127, no denormals, no
 * infinities or NaNs. In C's model (a significand in [1/2, 1)) the exponents run
 * from -126 to 128. Values in registers carry 32-bit mantissas (FLT_EVAL_METHOD 2
 * in spirit: see "Float precision" in docs/c-subset.md); these limits are those of
 * a stored float. */
#ifndef __c30cc__
#include_next <float.h>
#else
#ifndef C30_FLOAT_H
#define C30_FLOAT_H

#define FLT_RADIX 2
#define FLT_ROUNDS 3 /* stores truncate toward minus infinity (STF); the arithmetic floors too */
#define FLT_EVAL_METHOD (-1) /* registers hold wider values than a stored float; see the note above */
#define DECIMAL_DIG 9

#define FLT_MANT_DIG 24
#define FLT_DIG 6
#define FLT_MIN_EXP (-126)
#define FLT_MIN_10_EXP (-38)
#define FLT_MAX_EXP 128
#define FLT_MAX_10_EXP 38
#define FLT_MAX 0x1.fffffep127f /* (2 - 2^-23) * 2^127 */
#define FLT_EPSILON 0x1p-23f /* 2^-23 */
#define FLT_MIN 0x1p-127f /* 2^-127: the smallest non-zero magnitude */

#define DBL_MANT_DIG FLT_MANT_DIG
#define DBL_DIG FLT_DIG
#define DBL_MIN_EXP FLT_MIN_EXP
#define DBL_MIN_10_EXP FLT_MIN_10_EXP
#define DBL_MAX_EXP FLT_MAX_EXP
#define DBL_MAX_10_EXP FLT_MAX_10_EXP
#define DBL_MAX 0x1.fffffep127
#define DBL_EPSILON 0x1p-23
#define DBL_MIN 0x1p-127

#endif
#endif
