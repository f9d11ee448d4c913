/* the host preprocessor: macros, conditionals, includes of firmware headers */
#include <c30.h>
#define SQR(x) ((x) * (x))
#define MAX(a, b) ((a) > (b) ? (a) : (b))
#ifndef __c30cc__
#error "c30cc defines __c30cc__"
#endif
int main(void) {
  if (SQR(7) != 49 || SQR(1 + 2) != 9) return 1;
  if (MAX(3, -4) != 3 || MAX(-1.5f, -0.5f) != -0.5f) return 2;
  return 0;
}
