/* mem.h — large zeroed arrays with their pages faulted in at once. Under a hypervisor a
 * first-touch page fault (one per 4 KB) costs microseconds, more than building a BVH node or
 * shading a pixel: with the render's per-pixel arrays populated (and crosscheck.c's buffer
 * out of thread-local storage) the first 1-spp pass at 160x120 went from 7.8 to 6.3 ms. */
#ifndef PN_MEM_H
#define PN_MEM_H
#include <stddef.h>

/* Fault in the whole pages of [p, p + bytes) now, in one call (Linux's MADV_POPULATE_WRITE;
 * elsewhere, or on failure, nothing: it is advice). */
void pn_mem_populate(void *p, size_t bytes);

/* calloc(n, size), populated when it is at least 256 KB. NULL on overflow or no memory. */
void *pn_mem_calloc(size_t n, size_t size);

#endif
