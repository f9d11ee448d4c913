int fact(int n) { return n <= 1 ? 1 : n * fact(n - 1); }
int fib(int n) { if (n < 2) return n; return fib(n - 1) + fib(n - 2); }
int main(void) {
  if (fact(10) != 3628800) return 1;
  if (fib(15) != 610) return 2;
  return 0;
}
