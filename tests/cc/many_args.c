int f8(int a, int b, int c, int d, int e, int f, int g, int h) { return a + 2*b + 3*c + 4*d + 5*e + 6*f + 7*g + 8*h; }
float mix(int a, float b, int c, float d) { return a * b + c * d; }
int main(void) {
  if (f8(1, 1, 1, 1, 1, 1, 1, 1) != 36) return 1;
  if (f8(8, 7, 6, 5, 4, 3, 2, 1) != 120) return 2;
  if (mix(2, 1.5f, 3, 0.5f) != 4.5f) return 3;
  return 0;
}
