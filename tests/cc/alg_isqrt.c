/* integer square root by bisection and by Newton's method */
unsigned isqrt(unsigned x) {
  unsigned lo = 0, hi = 65536u;
  while (hi - lo > 1u) { unsigned m = (lo + hi) / 2u; if (m * m <= x) lo = m; else hi = m; }
  return lo;
}
int nsqrt(int x) { int r = x, p; if (x < 2) return x; do { p = r; r = (r + x / r) / 2; } while (r < p); return p; }
int main(void) {
  if (isqrt(0u) != 0u || isqrt(99u) != 9u || isqrt(100u) != 10u) return 1;
  if (isqrt(4294836225u) != 65535u) return 2;
  if (nsqrt(1000000) != 1000 || nsqrt(999999) != 999) return 3;
  return 0;
}
