/* insertion sort of floats through a pointer */
void sort(float *v, int n) {
  int i, j;
  for (i = 1; i < n; i++) {
    float x = v[i];
    for (j = i - 1; j >= 0 && v[j] > x; j--) v[j + 1] = v[j];
    v[j + 1] = x;
  }
}
float d[8] = {3.5f, -1.25f, 0.0f, 100.0f, -50.5f, 2.0f, 2.0f, 0.5f};
int main(void) {
  int i;
  sort(d, 8);
  for (i = 0; i < 7; i++) if (d[i] > d[i + 1]) return 1 + i;
  if (d[0] != -50.5f || d[7] != 100.0f) return 10;
  return 0;
}
