/* mem.c — large zeroed arrays with their pages faulted in at once (see mem.h). */
#define _DEFAULT_SOURCE 1   /* madvise */
#include <stdint.h>
#include <stdlib.h>
#include "mem.h"
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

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

void *pn_mem_calloc(size_t n, size_t size) {
  if (size && n > SIZE_MAX / size) return NULL;
  void *p = calloc(n ? n : 1, size ? size : 1);
  if (p && n * size >= ((size_t)1 << 18)) pn_mem_populate(p, n * size);
  return p;
}
