int add(int a, int b) { return a + b; }
int sub(int a, int b) { return a - b; }
int apply(int (*op)(int, int), int a, int b) { return op(a, b); }
int (*ops[2])(int, int) = {add, sub};
int main(void) {
  if (apply(add, 3, 4) != 7) return 1;
  if (apply(sub, 3, 4) != -1) return 2;
  if (ops[1](10, 4) != 6) return 3;
  return 0;
}
