/* recursive quicksort (Lomuto partition) */
int v[16] = {9, 3, 15, 0, -4, 8, 8, 1, 22, -9, 5, 4, 13, 2, 7, 6};
void swap(int *a, int *b) { int t = *a; *a = *b; *b = t; }
void qs(int *a, int lo, int hi) {
  int p, i, j;
  if (lo >= hi) return;
  p = a[hi]; i = lo;
  for (j = lo; j < hi; j++) if (a[j] < p) { swap(&a[i], &a[j]); i++; }
  swap(&a[i], &a[hi]);
  qs(a, lo, i - 1);
  qs(a, i + 1, hi);
}
int main(void) {
  int i, s = 0;
  qs(v, 0, 15);
  for (i = 0; i < 15; i++) if (v[i] > v[i + 1]) return 1;
  for (i = 0; i < 16; i++) s += v[i];
  if (s != 90) return 2;
  return 0;
}
