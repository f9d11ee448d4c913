/* tests/bench/kernels.c: the issue #5 benchmark kernels in C; kernels_hand.asm has the
 * same kernels written by hand (_hand_*). run.sh builds both at -O2 into one program
 * and reads each function's cycles from c30run --profile (docs/performance.md). */
float a[64], b[64];
float m[4][4], v[4], mv[4];
float h[32], x[32];
float iir_c[5], iir_s[2];
float num[16], den[16], quo[16];
float r_dot, r_fir, r_iir, r_hand; /* results stored: compared as singles */

float dot(const float *p, const float *q) {
  float s = 0.0f;
  int i;
  for (i = 0; i < 64; i++) s += p[i] * q[i];
  return s;
}

void matvec(void) {
  int i, j;
  for (i = 0; i < 4; i++) {
    float s = 0.0f;
    for (j = 0; j < 4; j++) s += m[i][j] * v[j];
    mv[i] = s;
  }
}

/* one output of a 32-tap FIR over a delay line x (newest first) */
float fir(void) {
  float s = 0.0f;
  int k;
  for (k = 0; k < 32; k++) s += h[k] * x[k];
  return s;
}

/* one sample of a biquad, direct form II: c = b0 b1 b2 a1 a2, s = w1 w2 */
float iir(float in) {
  float w = in - iir_c[3] * iir_s[0] - iir_c[4] * iir_s[1];
  float y = iir_c[0] * w + iir_c[1] * iir_s[0] + iir_c[2] * iir_s[1];
  iir_s[1] = iir_s[0];
  iir_s[0] = w;
  return y;
}

void divloop(void) {
  int i;
  for (i = 0; i < 16; i++) quo[i] = num[i] / den[i];
}

extern float hand_dot(const float *p, const float *q);
extern void hand_matvec(void);
extern float hand_fir(void);
extern float hand_iir(float in);
extern void hand_divloop(void);

int main(void) {
  int i, j;
  float t[16];
  for (i = 0; i < 64; i++) { a[i] = (float)i * 0.25f; b[i] = 1.0f - (float)i * 0.125f; }
  for (i = 0; i < 4; i++) { v[i] = (float)(i + 1); for (j = 0; j < 4; j++) m[i][j] = (float)(i - j) * 0.5f; }
  for (i = 0; i < 32; i++) { h[i] = 1.0f / (float)(i + 1); x[i] = (float)(i % 5) - 2.0f; }
  iir_c[0] = 0.25f; iir_c[1] = 0.5f; iir_c[2] = 0.25f; iir_c[3] = -0.5f; iir_c[4] = 0.125f;
  for (i = 0; i < 16; i++) { num[i] = (float)(i * 7 + 1); den[i] = (float)(i + 3) * 0.75f; }
  /* each kernel once compiled, once by hand: the results must agree to the bit */
  r_dot = dot(a, b);
  r_hand = hand_dot(a, b);
  if (r_hand != r_dot) return 1;
  matvec();
  for (i = 0; i < 4; i++) { t[i] = mv[i]; mv[i] = 0.0f; }
  hand_matvec();
  for (i = 0; i < 4; i++) if (mv[i] != t[i]) return 2;
  r_fir = fir();
  r_hand = hand_fir();
  if (r_hand != r_fir) return 3;
  iir_s[0] = 0.0f; iir_s[1] = 0.0f;
  r_iir = iir(1.0f);
  r_iir = iir(0.5f);
  t[0] = iir_s[0]; t[1] = iir_s[1];
  iir_s[0] = 0.0f; iir_s[1] = 0.0f;
  r_hand = hand_iir(1.0f);
  r_hand = hand_iir(0.5f);
  if (r_hand != r_iir || iir_s[0] != t[0] || iir_s[1] != t[1]) return 4;
  divloop();
  for (i = 0; i < 16; i++) { t[i] = quo[i]; quo[i] = 0.0f; }
  hand_divloop();
  for (i = 0; i < 16; i++) if (quo[i] != t[i]) return 5;
  return 0;
}
