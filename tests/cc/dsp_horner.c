/* polynomial evaluation by Horner's rule */
float c[5] = {1.0f, -2.0f, 0.5f, 0.25f, -0.125f};
float poly(float x) { float r = c[4]; int i; for (i = 3; i >= 0; i--) r = r * x + c[i]; return r; }
int main(void) {
  if (poly(0.0f) != 1.0f) return 1;
  if (poly(1.0f) != -0.375f) return 2;
  if (poly(2.0f) != -1.0f) return 3;
  if (poly(-2.0f) != 3.0f) return 4;
  return 0;
}
