int main(void) {
  int x = 10;
  unsigned u = 100;
  float f = 2.0f;
  int a[3] = {1, 2, 3};
  x += 5; x -= 3; x *= 2; x /= 4; x %= 4;
  if (x != 2) return 1;
  x <<= 3; x >>= 1; x |= 1; x &= 7; x ^= 2;
  if (x != 3) return 2;
  u -= 1; u /= 3u;
  if (u != 33u) return 3;
  f *= 1.5f; f += 1;
  if (f != 4.0f) return 4;
  x += 0.5f;  /* int op= float: computed in float, truncated back */
  if (x != 3) return 5;
  a[1] += 10; a[2]++; --a[0];
  if (a[0] != 0 || a[1] != 12 || a[2] != 4) return 6;
  int i = 0;
  int j = i++ + i++;
  if (i != 2 || j != 1) return 7;
  return 0;
}
