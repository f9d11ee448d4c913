/* stddef.h for c30cc (freestanding C). Every scalar is one 32-bit word on the C30:
 * sizeof counts words, so size_t and ptrdiff_t are 32-bit and offsetof is in words. */
#ifndef __c30cc__
#include_next <stddef.h>
#else
#ifndef C30_STDDEF_H
#define C30_STDDEF_H

#ifndef C30_SIZE_T
#define C30_SIZE_T
typedef unsigned size_t;
#endif
typedef int ptrdiff_t;
typedef int wchar_t;

#define NULL ((void *)0)
#define offsetof(type, member) ((size_t) & ((type *)0)->member)

#endif
#endif
