int main(void) {
  int s = 0, i = 0;
  while (i < 10) { s += i; i++; }
  if (s != 45) return 1;
  do { s--; } while (s > 40);
  if (s != 40) return 2;
  for (i = 0; i < 100; i++) { if (i == 5) break; if (i & 1) continue; s += 100; }
  if (s != 340) return 3;
  for (;;) { s++; if (s == 350) break; }
  return s - 350;
}
