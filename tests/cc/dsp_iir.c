/* a 2nd-order IIR section (direct form I) against a closed form */
typedef struct { float b0, b1, b2, a1, a2, x1, x2, y1, y2; } Biquad;
float biquad(Biquad *q, float x) {
  float y = q->b0 * x + q->b1 * q->x1 + q->b2 * q->x2 - q->a1 * q->y1 - q->a2 * q->y2;
  q->x2 = q->x1; q->x1 = x; q->y2 = q->y1; q->y1 = y;
  return y;
}
int main(void) {
  /* y[n] = x[n] + 0.5 y[n-1]: the impulse response is 0.5^n, exact */
  Biquad q = {1.0f, 0.0f, 0.0f, -0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  float want = 1.0f;
  int n;
  for (n = 0; n < 20; n++) { if (biquad(&q, n == 0 ? 1.0f : 0.0f) != want) return 1 + n; want *= 0.5f; }
  return 0;
}
