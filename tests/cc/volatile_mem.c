volatile int flag;
int buf[4];
int main(void) {
  volatile int *p = (volatile int *)&buf[1];
  *p = 5;
  flag = 1;
  flag = flag + 1;
  if (flag != 2 || buf[1] != 5) return 1;
  unsigned addr = (unsigned)&buf[0];
  if (addr < 0x809800u || addr > 0x80A000u) return 2;
  return 0;
}
