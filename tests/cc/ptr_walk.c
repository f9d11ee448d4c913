/* pointer arithmetic, differences and comparisons */
int a[10] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
int main(void) {
  int *p = a, *q = &a[9], s = 0;
  while (p < q) { s += *p++ * *q--; }
  if (s != 0 * 9 + 1 * 8 + 2 * 7 + 3 * 6 + 4 * 5) return 1;
  if (q - p != -1 && q - p != 0) return 2;
  p = a + 3;
  if (p[2] != 5 || *(p - 1) != 2 || &a[7] - p != 4) return 3;
  return 0;
}
