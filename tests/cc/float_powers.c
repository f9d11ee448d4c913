/* powers of two by repeated multiplication and exact halving */
int main(void) {
  float x = 1.0f;
  int i;
  for (i = 0; i < 100; i++) x *= 2.0f;
  for (i = 0; i < 100; i++) x = x / 2.0f;
  if (x != 1.0f) return 1;
  x = 3.0f;
  for (i = 0; i < 10; i++) x *= 0.5f;
  if (x != 3.0f / 1024.0f) return 2;
  return 0;
}
