/* string.h: memcpy and memset on words (char is one 32-bit word), overlapping
 * nothing, with guards on both sides; strings of chars copied as words. */
#include <string.h>

int a[20], b[20];
char text[] = "c30lab";
char copy[8];

int main(void) {
  int i;
  for (i = 0; i < 20; i++) { a[i] = i * i - 7; b[i] = -1; }
  if (memcpy(b + 1, a + 2, 15) != b + 1) return 1;
  for (i = 0; i < 20; i++)
    if (b[i] != (i >= 1 && i <= 15 ? a[i + 1] : -1)) return 2;
  memset(b, 0, 20);
  for (i = 0; i < 20; i++)
    if (b[i] != 0) return 3;
  memset(b + 3, -5, 1);
  if (b[2] != 0 || b[3] != -5 || b[4] != 0) return 4;
  memcpy(copy, text, sizeof text);
  if (sizeof text != 7 || copy[0] != 'c' || copy[5] != 'b' || copy[6] != 0) return 5;
  return 0;
}
