/* a circular-buffer moving average */
#define N 4
float buf[N];
int head;
float sum;
float avg(float x) { sum += x - buf[head]; buf[head] = x; head = (head + 1) % N; return sum * 0.25f; }
int main(void) {
  float in[8] = {4, 8, 12, 16, 20, 24, 28, 32};
  float want[8] = {1, 3, 6, 10, 14, 18, 22, 26};
  int i;
  for (i = 0; i < 8; i++) if (avg(in[i]) != want[i]) return 1 + i;
  return 0;
}
