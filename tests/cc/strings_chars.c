int len(const char *s) { int n = 0; while (*s++) n++; return n; }
int main(void) {
  const char *s = "hello, c30";
  char buf[8];
  int i;
  if (len(s) != 10) return 1;
  if (s[7] != 'c' || s[10] != '\0') return 2;
  for (i = 0; i < 7; i++) buf[i] = 'a' + i;
  buf[7] = 0;
  if (len(buf) != 7 || buf[6] != 'g') return 3;
  if (sizeof(char) != 1 || sizeof(int) != 1 || sizeof(float) != 1 || sizeof(char *) != 1) return 4;
  return 0;
}
