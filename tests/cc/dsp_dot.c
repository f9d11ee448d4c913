/* float dot product (a multiply-accumulate loop), exact on dyadic data */
float x[16], y[16];
float dot(const float *a, const float *b, int n) { float s = 0.0f; int i; for (i = 0; i < n; i++) s += a[i] * b[i]; return s; }
int main(void) {
  int i;
  float want = 0.0f;
  for (i = 0; i < 16; i++) { x[i] = (float)i * 0.5f; y[i] = (float)(16 - i) * 0.25f; want += (float)(i * (16 - i)) * 0.125f; }
  if (dot(x, y, 16) != want) return 1;
  if (dot(x, y, 0) != 0.0f) return 2;
  if (dot(x, x, 4) != 3.5f) return 3;
  return 0;
}
