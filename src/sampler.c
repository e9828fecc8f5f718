/* sampler.c — the "center" and "random" samplers. */
#include <stdlib.h>
#include <string.h>
#include "sampler.h"

/* splitmix64's finaliser: a bijective 64-bit mixer with full avalanche. */
static uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t pn_sampler_hash(uint32_t px, uint32_t py, uint32_t sample, uint32_t dim, uint32_t seed) {
  /* Each stage folds 64 new bits into a fully mixed state; the golden-ratio constant keeps
   * an all-zero input away from the mixer's fixed point at 0. */
  uint64_t h = mix64((uint64_t)seed + 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ (((uint64_t)px << 32) | py));
  h = mix64(h ^ (((uint64_t)sample << 32) | dim));
  return h;
}

static double center_get(const pn_sampler *s, uint32_t px, uint32_t py, uint32_t sample,
                         uint32_t dim) {
  (void)s; (void)px; (void)py; (void)sample; (void)dim;
  return 0.5;
}

static double random_get(const pn_sampler *s, uint32_t px, uint32_t py, uint32_t sample,
                         uint32_t dim) {
  /* the top 53 bits as a double in [0, 1) */
  return (double)(pn_sampler_hash(px, py, sample, dim, s->seed) >> 11) * 0x1.0p-53;
}

static const pn_sampler_ops center_ops = {"center", center_get};
static const pn_sampler_ops random_ops = {"random", random_get};
static const pn_sampler_ops *const kinds[] = {&center_ops, &random_ops};

pn_sampler *pn_sampler_new(const char *name, uint32_t spp, uint32_t seed) {
  if (!name) return NULL;
  for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
    if (strcmp(kinds[i]->name, name) != 0) continue;
    pn_sampler *s = malloc(sizeof *s);
    if (!s) return NULL;
    s->ops = kinds[i];
    s->spp = kinds[i] == &center_ops || spp == 0 ? 1 : spp;
    s->seed = seed;
    return s;
  }
  return NULL;
}

void pn_sampler_free(pn_sampler *s) { free(s); }
