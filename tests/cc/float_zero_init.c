/* Floats that C says start at zero must be 0.0: the C30's zero is the word
   0x80000000 (the word 0 is 1.0), so .bss zero-fill is not enough. Regression:
   c30cc put these in .bss and partial initialisers filled words with 0. */
float g;
float arr[5];
struct S { int n; float x[2]; float y; } s;
float part[4] = {2.5f};
struct S parts = {3};
int main(void) {
  static float st;
  float loc[3] = {1.0f};
  struct S ls = {7};
  int i;
  if (g != 0.0f) return 1;
  for (i = 0; i < 5; i++) if (arr[i] != 0.0f) return 2;
  if (s.n != 0 || s.x[0] != 0.0f || s.x[1] != 0.0f || s.y != 0.0f) return 3;
  if (part[0] != 2.5f || part[1] != 0.0f || part[3] != 0.0f) return 4;
  if (parts.n != 3 || parts.x[1] != 0.0f || parts.y != 0.0f) return 5;
  if (st != 0.0f) return 6;
  if (loc[1] != 0.0f || loc[2] != 0.0f) return 7;
  if (ls.n != 7 || ls.x[0] != 0.0f || ls.y != 0.0f) return 8;
  g += 1.5f;
  if (g != 1.5f) return 9;
  return 0;
}
