/* a dense switch with fall-through and default in the middle */
int f(int x) {
  int r = 0;
  switch (x) {
    case 0: r += 1;
    case 1: r += 2; break;
    default: r = -1; break;
    case 5: r = 50;
    case 6: r += 6; break;
    case -3: return 33;
  }
  return r;
}
int main(void) {
  if (f(0) != 3 || f(1) != 2 || f(2) != -1 || f(5) != 56 || f(6) != 6 || f(-3) != 33 || f(100) != -1) return 1;
  return 0;
}
