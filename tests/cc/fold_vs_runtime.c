/* Constant folding gives what the same operation gives at run time (c30cc's
 * documented choices where C leaves it undefined): float -> int saturates as
 * FIX does, (unsigned)f is (unsigned)(int)f, shift counts beyond 31 give 0 to
 * the left and the sign to the right, as LSH/ASH read the count (its 7 LSBs,
 * sign-extended). (Before: 3e9 folded as an unsigned, 1e20 to 0, 1 << 40 to
 * 1 << 8, and a constant count in code was masked to 0..31.) */
volatile float big = 3e9f, huge = 1e20f, neg_huge = -1e20f;
volatile int one = 1, minus8 = -8, forty = 40, thirtythree = 33, hundred = 100;
volatile unsigned top = 0x80000000u;
enum { SHIFTED = 1 << 40, SIGN = -8 >> 33 };
int main(void) {
  if ((unsigned)3e9f != (unsigned)big) return 1;
  if ((int)1e20f != (int)huge) return 2;
  if ((int)-1e20f != (int)neg_huge) return 3;
  if ((int)1e20f != 2147483647) return 4;
  if ((int)-1e20f != -2147483647 - 1) return 5;
  if (SHIFTED != (one << forty)) return 6;
  if (SIGN != (minus8 >> thirtythree)) return 7;
  if ((1 << 40) != (one << forty)) return 8;
  /* a constant count in code shifts as a variable one (it was masked to 0..31) */
  if ((minus8 >> 33) != (minus8 >> thirtythree)) return 9;
  if ((one << 100) != (one << hundred)) return 10;  /* 100 reads as -28: a right shift */
  if ((top >> 33) != (top >> thirtythree) || (top >> 33) != 0) return 11;
  if ((minus8 >> 33) != -1) return 12;
  return 0;
}
