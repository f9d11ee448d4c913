/* function-local statics keep their values between calls */
int counter(void) { static int n; return ++n; }
int seq(void) { static int a = 1, b = 1; int t = a + b; a = b; b = t; return a; }
int main(void) {
  int i;
  for (i = 1; i <= 5; i++) if (counter() != i) return i;
  if (seq() != 1 || seq() != 2 || seq() != 3 || seq() != 5 || seq() != 8) return 10;
  return 0;
}
