void swap(int *a, int *b) { int t = *a; *a = *b; *b = t; }
int sum(const int *p, int n) { int s = 0; while (n--) s += *p++; return s; }
int main(void) {
  int x = 1, y = 2;
  int v[4] = {10, 20, 30, 40};
  int *p = v;
  swap(&x, &y);
  if (x != 2 || y != 1) return 1;
  if (sum(v, 4) != 100) return 2;
  p += 2;
  if (*p != 30 || p[1] != 40 || p - v != 2) return 3;
  *--p = 5;
  if (v[1] != 5) return 4;
  if (p == 0 || !(p > v)) return 5;
  return 0;
}
