float half(float x) { return x * 0.5f; }
int main(void) {
  float a = 1.5f, b = 2.25f;
  double c = a + b;
  if (c != 3.75) return 1;
  if (a * b != 3.375f) return 2;
  if (b - a != 0.75f) return 3;
  if (half(10.0f) != 5.0f) return 4;
  if (!(a < b) || a > b || a == b) return 5;
  if (-a != -1.5f) return 6;
  return 0;
}
