/* a table of function pointers (command dispatch) */
int add(int a, int b) { return a + b; }
int sub(int a, int b) { return a - b; }
int mul(int a, int b) { return a * b; }
int (*ops[3])(int, int) = {add, sub, mul};
int apply(int (*f)(int, int), int a, int b) { return f(a, b); }
int main(void) {
  if (ops[0](3, 4) != 7 || ops[1](3, 4) != -1 || ops[2](3, 4) != 12) return 1;
  if (apply(ops[2], -6, 7) != -42) return 2;
  if (apply(sub, 10, 20) != -10) return 3;
  return 0;
}
