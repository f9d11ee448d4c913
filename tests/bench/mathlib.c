/* tests/bench/mathlib.c: the runtime library's cycle costs (docs/performance.md,
 * "Runtime library"). Built with internal.cmd (zero wait states) and run with
 * `c30run --mode cycle --profile`; each function is called 8 times on the
 * arguments below, so its profile line / 8 is the cost of one call. */
#include <math.h>
#include <string.h>

volatile float arg[8] = {0.3, 1.7, 2.9, 12.5, 0.01, 47.0, 0.77, 5.5};
volatile float sink;
int words_a[64], words_b[64];

int main(void) {
  int i;
  for (i = 0; i < 8; i++) sink = sqrtf(arg[i]);
  for (i = 0; i < 8; i++) sink = recipf(arg[i]);
  for (i = 0; i < 8; i++) sink = arg[i] / arg[7 - i];
  for (i = 0; i < 8; i++) sink = sinf(arg[i]);
  for (i = 0; i < 8; i++) sink = cosf(arg[i]);
  for (i = 0; i < 8; i++) sink = expf(arg[i]);
  for (i = 0; i < 8; i++) sink = atan2f(arg[i], arg[7 - i] - 3.0f);
  for (i = 0; i < 8; i++) sink = fabsf(arg[i]);
  for (i = 0; i < 8; i++) memcpy(words_a, words_b, 64);
  for (i = 0; i < 8; i++) memset(words_a, i, 64);
  return 0;
}
