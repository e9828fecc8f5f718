/* shade.h — Whitted shading with POV-Ray 3.7's lighting formulas (tracing is in trace.h). */
#ifndef PN_SHADE_H
#define PN_SHADE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "color.h"
#include "sampler.h"
#include "scene.h"
#include "shape.h"
#include "trace.h"
#include "vec.h"

/* Ray counts of one thread (plain integers: each thread owns its own). */
typedef struct pn_shade_stats {
  uint64_t camera_rays;         /* primary rays traced */
  uint64_t shadow_rays;         /* shadow rays traced */
} pn_shade_stats;

/* Per-thread shading state: the counters, and the sample being shaded (for the sampler's
 * later dimensions: light, gloss...). */
typedef struct pn_shade_ctx {
  pn_shade_stats stats;         /* this thread's ray counts */
  const pn_sampler *sampler;    /* the render's sampler (may be NULL) */
  uint32_t px, py, sample;      /* the pixel and sample index being shaded */
} pn_shade_ctx;

/* The colour seen along one camera ray (counted in ctx->stats): nearest hit shaded with
 * ambient, emission, and per light diffuse, phong and specular with shadows; the background
 * when nothing is hit. Linear RGB, not clamped. No allocation. */
pn_rgb pn_shade_ray(const pn_render_scene *rs, const pn_ray *ray, pn_shade_ctx *ctx);
#endif
