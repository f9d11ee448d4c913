typedef struct { int k; float f; } pair;
static int counter;
int table[] = {3, 1, 4, 1, 5, 9, 2, 6};
pair pairs[2] = {{1, 1.5f}, {2, 2.5f}};
char msg[] = "hi";
int *ptr = &table[2];
const float pi = 3.14159f;
int next(void) { static int n = 10; return n++; }
int main(void) {
  if (counter != 0) return 1;
  if (sizeof(table) != 8 || table[5] != 9) return 2;
  if (pairs[1].k != 2 || pairs[1].f != 2.5f) return 3;
  if (msg[0] != 'h' || msg[1] != 'i' || msg[2] != 0) return 4;
  if (*ptr != 4) return 5;
  if (pi < 3.14f || pi > 3.15f) return 6;
  if (next() != 10 || next() != 11) return 7;
  counter++;
  return counter - 1;
}
