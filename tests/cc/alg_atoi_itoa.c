/* decimal conversions both ways */
int atoi_(const char *s) { int neg = 0, v = 0; if (*s == '-') { neg = 1; s++; } while (*s >= '0' && *s <= '9') v = v * 10 + (*s++ - '0'); return neg ? -v : v; }
int itoa_(int v, char *out) { char tmp[12]; int n = 0, i = 0; unsigned u = v < 0 ? 0u - (unsigned)v : (unsigned)v; do { tmp[n++] = (char)('0' + u % 10u); u /= 10u; } while (u); if (v < 0) out[i++] = '-'; while (n) out[i++] = tmp[--n]; out[i] = 0; return i; }
char b[16];
int main(void) {
  if (atoi_("12345") != 12345 || atoi_("-907") != -907 || atoi_("0") != 0) return 1;
  if (itoa_(-2147483647 - 1, b) != 11 || atoi_(b + 1) != -2147483647 - 1) return 2;
  itoa_(40960, b);
  if (b[0] != '4' || b[4] != '0' || b[5] != 0) return 3;
  return 0;
}
