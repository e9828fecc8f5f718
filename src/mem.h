/* mem.h — large zeroed arrays with their pages faulted in at once. Under a hypervisor a
 * first-touch page fault (one per 4 KB) costs microseconds: a render's per-pixel arrays of a
 * 160x120 image took 5 ms of faults in the first pass, more than the pass's samples. */
#ifndef PN_MEM_H
#define PN_MEM_H
#include <stddef.h>

/* Fault in the whole pages of [p, p + bytes) now, in one call (Linux's MADV_POPULATE_WRITE;
 * elsewhere, or on failure, nothing: it is advice). */
void pn_mem_populate(void *p, size_t bytes);

/* calloc(n, size), populated when it is at least 256 KB. NULL on overflow or no memory. */
void *pn_mem_calloc(size_t n, size_t size);

#endif
