/* binary search over a sorted table */
int t[12] = {-40, -7, 0, 3, 9, 10, 11, 50, 51, 99, 1000, 4000};
int find(int x) {
  int lo = 0, hi = 11;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    if (t[mid] == x) return mid;
    if (t[mid] < x) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}
int main(void) {
  int i;
  for (i = 0; i < 12; i++) if (find(t[i]) != i) return 1 + i;
  if (find(4) != -1 || find(-41) != -1 || find(5000) != -1) return 20;
  return 0;
}
