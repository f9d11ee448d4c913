/* math.h for c30cc (docs/c-subset.md, "Runtime library"): firmware/runtime/fabsf.asm,
 * sqrtf.asm, recipf.asm, sincosf.asm, expf.asm, atan2f.asm (each linked when called).
 * float and double are both C30 single precision. Every function is within 1 ulp
 * (measured against the host's libm: tests/unit/cc/test_mathlib.cpp; cycles in
 * docs/performance.md). The C30 has no NaN or infinity: a domain error gives the
 * documented value below, an overflow the largest single, an underflow 0. */
#ifndef __c30cc__
/* Host compilers that see firmware/include (the native controller build) get their own. */
#include_next <math.h>
#else
#ifndef C30_MATH_H
#define C30_MATH_H

/* The / operator on floats calls __divf (runtime/arith.asm): within 1 ulp of the
 * exact quotient (nearly always correctly rounded), exact when the quotient is a
 * single. Overflow saturates (3.4028235e38 or -2^128), underflow gives 0; a / 0
 * saturates by the sign of a, 0 / 0 = 0. */

float fabsf(float x);          /* exact */
float sqrtf(float x);          /* nearly always correctly rounded; sqrtf(x < 0) = 0 */
float recipf(float x);         /* 1/x (c30cc extension); recipf(0) = 3.4028235e38 */
float sinf(float x);           /* within 1 ulp for |x| < 1.3e7; 0 beyond (no Payne-Hanek) */
float cosf(float x);
float expf(float x);           /* > 88.72: 3.4028235e38; < -88.03: 0 */
float atan2f(float y, float x); /* in [-pi, pi]; atan2f(0, x) = 0 (x >= 0) or pi (x < 0) */

/* The double names: the same functions (double is the same type here). */
#define fabs(x) fabsf(x)
#define sqrt(x) sqrtf(x)
#define sin(x) sinf(x)
#define cos(x) cosf(x)
#define exp(x) expf(x)
#define atan2(y, x) atan2f(y, x)

#define M_PI 3.14159265358979323846
#define M_PI_2 1.57079632679489661923

#endif
#endif
