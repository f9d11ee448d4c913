/* Ackermann's function: deep recursion on the stack */
int ack(int m, int n) {
  if (m == 0) return n + 1;
  if (n == 0) return ack(m - 1, 1);
  return ack(m - 1, ack(m, n - 1));
}
int main(void) {
  if (ack(2, 3) != 9) return 1;
  if (ack(3, 2) != 29) return 2;
  return 0;
}
