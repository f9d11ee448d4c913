/* math.h through the preprocessor at every -O level: values known in closed
 * form, identities, and results passed around in registers and memory. */
#include <math.h>

static int close(float got, float want, float tol) {
  float d = got - want;
  return fabsf(d) <= tol * fabsf(want);
}

float table[4];

int main(void) {
  int i;
  float s, c;
  if (sqrtf(4.0f) != 2.0f) return 1;                      /* exact */
  if (!close(sqrtf(2.0f), 1.41421356f, 1.2e-7f)) return 2;
  if (sqrtf(-1.0f) != 0.0f) return 3;                      /* documented */
  if (recipf(0.25f) != 4.0f) return 4;
  if (!close(recipf(3.0f), 0.33333333f, 1.2e-7f)) return 5;
  if (expf(0.0f) != 1.0f) return 6;
  if (!close(expf(1.0f), 2.71828183f, 1.2e-7f)) return 7;
  if (!close(expf(-10.0f), 4.53999298e-5f, 1.2e-7f)) return 8;
  if (!close(atan2f(1.0f, 1.0f), 0.78539816f, 1.2e-7f)) return 9;
  if (!close(atan2f(0.0f, -2.0f), 3.14159265f, 1.2e-7f)) return 10;
  if (!close(atan2f(-1.0f, 0.0f), -1.57079633f, 1.2e-7f)) return 11;
  if (!close(sinf(0.5f), 0.47942554f, 1.2e-7f)) return 12;
  if (!close(cosf(2.0f), -0.41614684f, 1.2e-7f)) return 13;
  if (fabsf(-3.5f) != 3.5f || fabs(2.0) != 2.0) return 14;
  for (i = 0; i < 4; i++) {                               /* sin^2 + cos^2 = 1 */
    s = sinf(i * 1.7f - 3.0f);
    c = cosf(i * 1.7f - 3.0f);
    table[i] = s * s + c * c;
  }
  for (i = 0; i < 4; i++)
    if (!close(table[i], 1.0f, 4e-7f)) return 20 + i;
  if (!close(sqrt(expf(2.0f)), expf(1.0f), 2.4e-7f)) return 30;
  return 0;
}
