/* string.h for c30cc: firmware/runtime/memcpy.asm, memset.asm. Sizes count words: char
 * is one 32-bit word on the C30 (sizeof(char) == sizeof(int) == 1). */
#ifndef __c30cc__
/* Host compilers that see firmware/include (the native controller build) get their own. */
#include_next <string.h>
#else
#ifndef C30_STRING_H
#define C30_STRING_H

#ifndef C30_SIZE_T
#define C30_SIZE_T
typedef unsigned size_t;
#endif

void *memcpy(void *dst, const void *src, size_t n); /* n words; n + 9 cycles */
void *memset(void *dst, int c, size_t n);           /* the whole word c, n times */

#endif
#endif
