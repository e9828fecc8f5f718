/* trace.c — the prepared scene, and nearest-hit and shadow tracing over a flat object list. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "trace.h"
#include "xform.h"

/* ---- the prepared scene */

/* World bounds of an object: its object-space box with the 8 corners transformed. false when
 * the object is unbounded (or the bounds are not finite). */
static bool world_bounds(const pn_object *obj, const pn_shape_ops *ops, pn_vec3 *lo,
                         pn_vec3 *hi) {
  pn_vec3 a, b;
  ops->bounds(obj, &a, &b);
  if (!isfinite(a.x) || !isfinite(a.y) || !isfinite(a.z) || !isfinite(b.x) ||
      !isfinite(b.y) || !isfinite(b.z))
    return false;
  if (!obj->has_xform) {
    *lo = a;
    *hi = b;
  } else {
    *lo = pn_v3(INFINITY, INFINITY, INFINITY);
    *hi = pn_v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < 8; i++) {
      pn_vec3 c = pn_v3(i & 1 ? b.x : a.x, i & 2 ? b.y : a.y, i & 4 ? b.z : a.z);
      pn_vec3 w = pn_xform_point(&obj->xform, c);
      *lo = pn_v3(fmin(lo->x, w.x), fmin(lo->y, w.y), fmin(lo->z, w.z));
      *hi = pn_v3(fmax(hi->x, w.x), fmax(hi->y, w.y), fmax(hi->z, w.z));
    }
  }
  /* pad by a little more than rounding, so that hits on the bounds are never culled */
  double s = fmax(fmax(fmax(fabs(lo->x), fabs(lo->y)), fmax(fabs(lo->z), fabs(hi->x))),
                  fmax(fmax(fabs(hi->y), fabs(hi->z)), 1.0));
  double pad = 1e-9 * s;
  *lo = pn_v3(lo->x - pad, lo->y - pad, lo->z - pad);
  *hi = pn_v3(hi->x + pad, hi->y + pad, hi->z + pad);
  return isfinite(lo->x) && isfinite(lo->y) && isfinite(lo->z) && isfinite(hi->x) &&
         isfinite(hi->y) && isfinite(hi->z);
}

int pn_render_scene_init(pn_render_scene *rs, const pn_scene *scene) {
  memset(rs, 0, sizeof *rs);
  rs->scene = scene;
  rs->background = pn_color5_rgb(&scene->background);
  size_t n = scene->n_objects ? scene->n_objects : 1;
  rs->objects = malloc(n * sizeof *rs->objects);
  rs->casters = malloc(n * sizeof *rs->casters);
  if (!rs->objects || !rs->casters) {
    pn_render_scene_free(rs);
    return -1;
  }
  for (size_t i = 0; i < scene->n_objects; i++) {
    const pn_object *obj = scene->objects[i];
    const pn_shape_ops *ops = pn_shape_ops_of(obj->shape);
    if (!ops) continue;
    pn_render_object ro;
    ro.obj = obj;
    ro.ops = ops;
    ro.bounded = world_bounds(obj, ops, &ro.lo, &ro.hi);
    ro.identity = !obj->has_xform || pn_xform_is_identity(&obj->xform);
    /* no_image: not seen by camera rays, still casts shadows; no_shadow: the reverse */
    if (!(obj->flags & PN_OBJ_NO_IMAGE)) rs->objects[rs->n_objects++] = ro;
    if (!(obj->flags & PN_OBJ_NO_SHADOW)) rs->casters[rs->n_casters++] = ro;
  }
  return 0;
}

void pn_render_scene_free(pn_render_scene *rs) {
  free(rs->objects);
  free(rs->casters);
  rs->objects = rs->casters = NULL;
  rs->n_objects = rs->n_casters = 0;
}

/* ---- tracing */

/* A ray with what the bounds test needs precomputed. */
typedef struct ray_pre {
  pn_ray ray;
  double org[3], inv[3];   /* origin, 1/direction per axis (infinite for 0) */
} ray_pre;

static void ray_prepare(ray_pre *r, const pn_ray *ray) {
  r->ray = *ray;
  r->org[0] = ray->org.x; r->org[1] = ray->org.y; r->org[2] = ray->org.z;
  r->inv[0] = 1.0 / ray->dir.x; r->inv[1] = 1.0 / ray->dir.y; r->inv[2] = 1.0 / ray->dir.z;
}

/* Whether the ray meets the box [lo, hi] somewhere in (tmin, tmax). */
static bool bounds_hit(const ray_pre *r, const pn_render_object *ro, double tmin, double tmax) {
  const double lo[3] = {ro->lo.x, ro->lo.y, ro->lo.z}, hi[3] = {ro->hi.x, ro->hi.y, ro->hi.z};
  for (int a = 0; a < 3; a++) {
    if (isinf(r->inv[a])) {   /* parallel to the slab */
      if (r->org[a] < lo[a] || r->org[a] > hi[a]) return false;
      continue;
    }
    double t0 = (lo[a] - r->org[a]) * r->inv[a], t1 = (hi[a] - r->org[a]) * r->inv[a];
    if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
    if (t0 > tmin) tmin = t0;
    if (t1 < tmax) tmax = t1;
    if (tmin > tmax) return false;
  }
  return true;
}

/* Intersect one object with a world ray (moved to object space when transformed). */
static bool object_hit(const pn_render_object *ro, const pn_ray *ray, double tmin, double tmax,
                       pn_hit *hit) {
  if (ro->identity) return ro->ops->intersect(ro->obj, ray, tmin, tmax, hit);
  pn_ray local = {pn_xform_inv_point(&ro->obj->xform, ray->org),
                  pn_xform_inv_vector(&ro->obj->xform, ray->dir), ray->time};
  return ro->ops->intersect(ro->obj, &local, tmin, tmax, hit);
}

bool pn_trace_nearest(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax,
                      pn_hit *hit) {
  ray_pre r;
  ray_prepare(&r, ray);
  bool found = false;
  for (size_t i = 0; i < rs->n_objects; i++) {
    const pn_render_object *ro = &rs->objects[i];
    if (ro->bounded && !bounds_hit(&r, ro, tmin, tmax)) continue;
    if (object_hit(ro, ray, tmin, tmax, hit)) {
      tmax = hit->t;
      found = true;
    }
  }
  return found;
}

bool pn_trace_occluded(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax) {
  ray_pre r;
  ray_prepare(&r, ray);
  pn_hit hit;
  for (size_t i = 0; i < rs->n_casters; i++) {
    const pn_render_object *ro = &rs->casters[i];
    if (ro->bounded && !bounds_hit(&r, ro, tmin, tmax)) continue;
    if (object_hit(ro, ray, tmin, tmax, &hit)) return true;
  }
  return false;
}

