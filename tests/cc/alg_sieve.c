/* sieve of Eratosthenes: 25 primes below 100 */
int comp[100];
int main(void) {
  int i, j, n = 0, sum = 0;
  for (i = 2; i < 100; i++)
    if (!comp[i]) { n++; sum += i; for (j = i * i; j < 100; j += i) comp[j] = 1; }
  if (n != 25) return 1;
  if (sum != 1060) return 2;
  return 0;
}
