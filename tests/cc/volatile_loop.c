/* volatile reads are never cached in registers */
volatile int flag;
int reads;
int main(void) {
  int i;
  flag = 3;
  for (i = 0; i < 5; i++) if (flag == 3) reads++;
  if (reads != 5) return 1;
  flag = flag + 1;
  if (flag != 4) return 2;
  return 0;
}
