/* limits.h for c30cc (freestanding C). char, short, int and long are all one 32-bit
 * word on the C30 (CHAR_BIT is 32); plain char is signed. long long is not supported. */
#ifndef __c30cc__
#include_next <limits.h>
#else
#ifndef C30_LIMITS_H
#define C30_LIMITS_H

#define CHAR_BIT 32
#define MB_LEN_MAX 1

#define SCHAR_MIN (-2147483647 - 1)
#define SCHAR_MAX 2147483647
#define UCHAR_MAX 4294967295u
#define CHAR_MIN SCHAR_MIN
#define CHAR_MAX SCHAR_MAX

#define SHRT_MIN (-2147483647 - 1)
#define SHRT_MAX 2147483647
#define USHRT_MAX 4294967295u

#define INT_MIN (-2147483647 - 1)
#define INT_MAX 2147483647
#define UINT_MAX 4294967295u

#define LONG_MIN (-2147483647L - 1)
#define LONG_MAX 2147483647L
#define ULONG_MAX 4294967295uL

#endif
#endif
