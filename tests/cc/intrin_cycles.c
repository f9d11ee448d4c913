/* c30_cycles(): timer 1 as a cycle counter (c30.h). The loop's cycles grow with its
   iterations: main returns 0 when they do. */
#include <c30.h>
volatile unsigned sink;
unsigned t0, t1, t2;
static unsigned loop(unsigned n) {
  unsigned a, i;
  a = c30_cycles();
  for (i = 0; i < n; i++) sink = i;
  return c30_cycles() - a;
}
int main(void) {
  c30_cycles_start();
  t0 = c30_cycles();
  loop(100);                      /* the first call also fills the instruction cache */
  t1 = loop(100);
  t2 = loop(200);
  if (t0 > 64) return 1;          /* just started (the start and the read cost a few dozen) */
  if (t1 < 300) return 2;         /* an iteration is a store, an add, a compare and a branch */
  if (t2 <= t1 + 250) return 3;   /* 100 more iterations */
  if (2 * t2 < 3 * t1 || 2 * t2 > 5 * t1) return 4;  /* twice the work: 1.5 to 2.5 times the cycles */
  return 0;
}
