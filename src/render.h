/* render.h — rendering a scene into an image: tiles handed to a pthreads pool, one
 * deterministic sampler, progress on stderr, final statistics.
 *
 * The result is bit-identical for any thread count and tile size: every pixel is a pure
 * function of the scene, the sampler and its coordinates.
 */
#ifndef PN_RENDER_H
#define PN_RENDER_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include "image.h"
#include "scene.h"

typedef struct pn_render_opts {
  int threads;            /* worker threads; 0 = one per online CPU */
  int tile_size;          /* edge of the square tiles in pixels; 0 = 32 */
  const char *sampler;    /* sampler name ("center", "random"); NULL = "center" */
  uint32_t spp;           /* samples per pixel; 0 = 1 (the center sampler always takes 1) */
  uint32_t seed;          /* sampler seed */
  bool quiet;             /* no progress display */
  FILE *progress;         /* where progress goes; NULL = stderr */
} pn_render_opts;

typedef struct pn_render_stats {
  double wall_seconds;      /* from the start of pn_render to the last pixel */
  uint64_t camera_rays;     /* primary rays */
  uint64_t shadow_rays;     /* shadow rays */
  uint64_t total_rays;      /* all rays */
  double rays_per_second;   /* total_rays / wall_seconds */
  uint64_t pixels;          /* pixels rendered */
  uint64_t samples;         /* camera samples (pixels * spp) */
  uint32_t spp;             /* samples per pixel used */
  int threads;              /* worker threads used */
  int tiles;                /* tiles the image was split into */
} pn_render_stats;

/* Errors pn_render returns. */
enum {
  PN_RENDER_OK = 0,
  PN_RENDER_ENOMEM = -1,    /* out of memory */
  PN_RENDER_ESAMPLER = -2,  /* unknown sampler name */
  PN_RENDER_ETHREAD = -3,   /* no worker thread could be started */
  PN_RENDER_EARG = -4       /* bad arguments (no image, size 0...) */
};

void pn_render_opts_init(pn_render_opts *opts);   /* the defaults above (all zero / NULL) */

/* Render scene into out (allocated by the caller; its size is the image size): linear RGB,
 * A = 1. opts may be NULL (defaults); stats may be NULL. Returns PN_RENDER_OK or an error. */
int pn_render(const pn_scene *scene, const pn_render_opts *opts, pn_image *out,
              pn_render_stats *stats);
const char *pn_render_strerror(int err);

/* Final statistics as a few aligned lines. */
void pn_render_stats_print(const pn_render_stats *stats, FILE *f);
#endif
