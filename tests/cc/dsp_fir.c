/* an 8-tap FIR filter over a delay line; impulse and step responses */
float h[8] = {0.5f, 0.25f, 0.125f, 0.0625f, -0.5f, -0.25f, 1.0f, 2.0f};
float z[8];
float fir(float in) {
  int k;
  float acc = 0.0f;
  for (k = 7; k > 0; k--) z[k] = z[k - 1];
  z[0] = in;
  for (k = 0; k < 8; k++) acc += h[k] * z[k];
  return acc;
}
int main(void) {
  int n;
  float step = 0.0f;
  for (n = 0; n < 8; n++) if (fir(n == 0 ? 1.0f : 0.0f) != h[n]) return 1 + n;
  for (n = 0; n < 8; n++) { step += h[n]; if (fir(1.0f) != step) return 10 + n; }
  return 0;
}
