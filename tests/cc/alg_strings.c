/* string routines over one-word characters */
int len(const char *s) { int n = 0; while (s[n]) n++; return n; }
int cmp(const char *a, const char *b) { while (*a && *a == *b) { a++; b++; } return *a - *b; }
void cpy(char *d, const char *s) { while ((*d++ = *s++) != 0) {} }
void rev(char *s) { int i = 0, j = len(s) - 1; while (i < j) { char t = s[i]; s[i++] = s[j]; s[j--] = t; } }
char buf[16];
int main(void) {
  if (len("c30lab") != 6) return 1;
  if (cmp("abc", "abd") >= 0 || cmp("b", "a") <= 0 || cmp("same", "same") != 0) return 2;
  cpy(buf, "hello");
  rev(buf);
  if (cmp(buf, "olleh") != 0) return 3;
  return 0;
}
