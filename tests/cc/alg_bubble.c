/* bubble sort of ints, then a check that the array is ordered */
int a[10] = {5, -3, 9, 0, 12, -8, 7, 7, 1, 100};
int main(void) {
  int i, j, t;
  for (i = 0; i < 10; i++)
    for (j = 0; j + 1 < 10 - i; j++)
      if (a[j] > a[j + 1]) { t = a[j]; a[j] = a[j + 1]; a[j + 1] = t; }
  for (i = 0; i + 1 < 10; i++) if (a[i] > a[i + 1]) return 1 + i;
  if (a[0] != -8 || a[9] != 100) return 20;
  return 0;
}
