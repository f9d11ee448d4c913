int calls;
int t(void) { calls++; return 1; }
int f(void) { calls++; return 0; }
int main(void) {
  int a = 3, b = 0;
  if (!(a && !b)) return 1;
  if (f() && t()) return 2;
  if (calls != 1) return 3;
  if (!(t() || f())) return 4;
  if (calls != 2) return 5;
  int v = a > b ? a : b;
  if (v != 3) return 6;
  int w = (a == 3) + (b != 0) * 2 + (a >= 3) * 4;
  if (w != 5) return 7;
  return 0;
}
