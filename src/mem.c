/* mem.c — large zeroed arrays with their pages faulted in at once (see mem.h). */
#define _DEFAULT_SOURCE 1   /* madvise, MAP_ANONYMOUS */
#include <stdint.h>
#include <stdlib.h>
#include "mem.h"
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

/* What sits in the 64 bytes before a block: how it was obtained. */
typedef struct block_head {
  void *map;        /* the mapping's start (the head itself), NULL: from calloc */
  size_t map_len;   /* the mapping's length */
} block_head;
#define HEAD 64     /* keeps the block as aligned as the memory under it (64 is a multiple of
                       malloc's alignment) */
#define HUGE_PAGE ((size_t)1 << 21)

void pn_mem_populate(void *p, size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  uintptr_t page = (uintptr_t)sysconf(_SC_PAGESIZE);
  uintptr_t a = ((uintptr_t)p + page - 1) & ~(page - 1), e = ((uintptr_t)p + bytes) & ~(page - 1);
  if (e > a) madvise((void *)a, e - a, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

#if defined(__linux__) && defined(MADV_HUGEPAGE)
/* A zeroed mapping of at least bytes, starting on a 2 MB boundary and a whole number of 2 MB
 * long, marked for transparent huge pages; NULL if the system gives none. */
static void *map_huge(size_t bytes, size_t *len) {
  if (bytes > SIZE_MAX - 2 * HUGE_PAGE) return NULL;
  size_t want = (bytes + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE, over = want + HUGE_PAGE;
  char *m = mmap(NULL, over, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) return NULL;
  char *a = (char *)(((uintptr_t)m + HUGE_PAGE - 1) & ~(uintptr_t)(HUGE_PAGE - 1));
  if (a > m) munmap(m, (size_t)(a - m));                   /* the unaligned head */
  if (a + want < m + over) munmap(a + want, (size_t)(m + over - (a + want)));   /* the tail */
  madvise(a, want, MADV_HUGEPAGE);   /* advice: without huge pages it is 4 KB pages */
  *len = want;
  return a;
}
#endif

void *pn_mem_calloc(size_t n, size_t size) {
  if (size && n > SIZE_MAX / size) return NULL;
  size_t bytes = (n ? n : 1) * (size ? size : 1);
  if (bytes > SIZE_MAX - HEAD) return NULL;
  block_head *h = NULL;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  size_t len = 0;
  if (bytes >= ((size_t)1 << 18) && (h = map_huge(bytes + HEAD, &len)) != NULL) {
    h->map = h;
    h->map_len = len;
    /* the bytes used only: with huge pages that is the whole of each 2 MB page, without
     * them the 4 KB pages the block covers */
    pn_mem_populate(h, bytes + HEAD);
    return (char *)h + HEAD;
  }
#endif
  if (!(h = calloc(1, bytes + HEAD))) return NULL;
  h->map = NULL;
  if (bytes >= ((size_t)1 << 18)) pn_mem_populate(h, bytes + HEAD);
  return (char *)h + HEAD;
}

void pn_mem_free(void *p) {
  if (!p) return;
  block_head *h = (block_head *)(void *)((char *)p - HEAD);
#if defined(__linux__)
  if (h->map) {
    munmap(h->map, h->map_len);
    return;
  }
#endif
  free(h);
}
