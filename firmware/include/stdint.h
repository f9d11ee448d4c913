/* stdint.h for c30cc (freestanding C). The C30's only integer width is 32 bits (CHAR_BIT
 * is 32), so the exact-width types are the 32-bit ones: int8_t, int16_t and 64-bit types
 * do not exist (C leaves them out where the machine has no such width); the "least" and
 * "fast" types of 8 and 16 bits are 32-bit. */
#ifndef __c30cc__
#include_next <stdint.h>
#else
#ifndef C30_STDINT_H
#define C30_STDINT_H

typedef int int32_t;
typedef unsigned uint32_t;

typedef int int_least8_t;
typedef int int_least16_t;
typedef int int_least32_t;
typedef unsigned uint_least8_t;
typedef unsigned uint_least16_t;
typedef unsigned uint_least32_t;

typedef int int_fast8_t;
typedef int int_fast16_t;
typedef int int_fast32_t;
typedef unsigned uint_fast8_t;
typedef unsigned uint_fast16_t;
typedef unsigned uint_fast32_t;

typedef int intptr_t;
typedef unsigned uintptr_t;
typedef int intmax_t;
typedef unsigned uintmax_t;

#define INT32_MIN (-2147483647 - 1)
#define INT32_MAX 2147483647
#define UINT32_MAX 4294967295u

#define INT_LEAST8_MIN INT32_MIN
#define INT_LEAST8_MAX INT32_MAX
#define UINT_LEAST8_MAX UINT32_MAX
#define INT_LEAST16_MIN INT32_MIN
#define INT_LEAST16_MAX INT32_MAX
#define UINT_LEAST16_MAX UINT32_MAX
#define INT_LEAST32_MIN INT32_MIN
#define INT_LEAST32_MAX INT32_MAX
#define UINT_LEAST32_MAX UINT32_MAX

#define INT_FAST8_MIN INT32_MIN
#define INT_FAST8_MAX INT32_MAX
#define UINT_FAST8_MAX UINT32_MAX
#define INT_FAST16_MIN INT32_MIN
#define INT_FAST16_MAX INT32_MAX
#define UINT_FAST16_MAX UINT32_MAX
#define INT_FAST32_MIN INT32_MIN
#define INT_FAST32_MAX INT32_MAX
#define UINT_FAST32_MAX UINT32_MAX

#define INTPTR_MIN INT32_MIN
#define INTPTR_MAX INT32_MAX
#define UINTPTR_MAX UINT32_MAX
#define INTMAX_MIN INT32_MIN
#define INTMAX_MAX INT32_MAX
#define UINTMAX_MAX UINT32_MAX
#define PTRDIFF_MIN INT32_MIN
#define PTRDIFF_MAX INT32_MAX
#define SIZE_MAX UINT32_MAX

#define INT8_C(v) (v)
#define INT16_C(v) (v)
#define INT32_C(v) (v)
#define UINT8_C(v) (v##u)
#define UINT16_C(v) (v##u)
#define UINT32_C(v) (v##u)
#define INTMAX_C(v) (v)
#define UINTMAX_C(v) (v##u)

#endif
#endif
