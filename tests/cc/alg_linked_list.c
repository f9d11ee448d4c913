/* a singly linked list of nodes in a static pool (a self-referential struct:
 * the compiler's own types form a cycle, which it must free, as LSan checks) */
struct Node { int value; struct Node *next; };
struct Node pool[8];
struct Node *head;

static void insert_sorted(struct Node *n) {
  struct Node **at = &head;
  while (*at && (*at)->value < n->value) at = &(*at)->next;
  n->next = *at;
  *at = n;
}

int main(void) {
  const int values[8] = {5, -3, 9, 0, 9, -7, 2, 4};
  const int sorted[8] = {-7, -3, 0, 2, 4, 5, 9, 9};
  struct Node *p;
  int i, sum = 0;
  for (i = 0; i < 8; i++) {
    pool[i].value = values[i];
    insert_sorted(&pool[i]);
  }
  for (p = head, i = 0; p; p = p->next, i++) {
    if (i >= 8) return 1;
    if (p->value != sorted[i]) return 2 + i;
    sum += p->value;
  }
  if (i != 8) return 20;
  if (sum != 19) return 21;
  return 0;
}
