/* Fibonacci: recursive, iterative, and modulo 2^32 */
int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }
int main(void) {
  unsigned a = 0, b = 1, t;
  int i;
  if (fib(15) != 610) return 1;
  for (i = 0; i < 50; i++) { t = a + b; a = b; b = t; }
  if (a != 3996334433u) return 2;  /* F(50) mod 2^32 */
  return 0;
}
