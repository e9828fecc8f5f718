/* shape_box.c — the axis-aligned box primitive: p[0..2] and p[3..5] two opposite corners,
 * intersected with the slab test. */
#include <math.h>
#include "shape.h"

static void box_corners(const pn_object *obj, double lo[3], double hi[3]) {
  for (int a = 0; a < 3; a++) {
    double p = obj->p[a], q = obj->p[a + 3];   /* (fmin/fmax are library calls) */
    lo[a] = p < q ? p : q;
    hi[a] = p < q ? q : p;
  }
}

static void box_bounds(const pn_object *obj, pn_vec3 *lo, pn_vec3 *hi) {
  double l[3], h[3];
  box_corners(obj, l, h);
  *lo = pn_v3(l[0], l[1], l[2]);
  *hi = pn_v3(h[0], h[1], h[2]);
}

static bool box_intersect(const pn_object *obj, const void *data, const pn_ray *ray,
                             double tmin, double tmax, pn_hit *hit) {
  (void)data;
  double lo[3], hi[3];
  box_corners(obj, lo, hi);
  const double org[3] = {ray->org.x, ray->org.y, ray->org.z};
  const double dir[3] = {ray->dir.x, ray->dir.y, ray->dir.z};
  double tnear = -INFINITY, tfar = INFINITY;
  int near_axis = -1, far_axis = -1;
  for (int a = 0; a < 3; a++) {
    if (dir[a] == 0.0) {
      /* parallel to this slab: inside it for every t, or never */
      if (org[a] < lo[a] || org[a] > hi[a]) return false;
      continue;
    }
    double inv = 1.0 / dir[a];
    double t0 = (lo[a] - org[a]) * inv, t1 = (hi[a] - org[a]) * inv;
    if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
    if (t0 > tnear) { tnear = t0; near_axis = a; }
    if (t1 < tfar) { tfar = t1; far_axis = a; }
    if (tnear > tfar) return false;
  }
  int axis;
  double t, side;   /* side: -1 the face at lo, +1 the face at hi */
  if (near_axis >= 0 && tnear > tmin && tnear < tmax) {
    t = tnear; axis = near_axis; side = dir[axis] > 0.0 ? -1.0 : 1.0;  /* entering */
  } else if (far_axis >= 0 && tfar > tmin && tfar < tmax) {
    t = tfar; axis = far_axis; side = dir[axis] > 0.0 ? 1.0 : -1.0;    /* leaving */
  } else {
    return false;
  }
  double p[3] = {org[0] + dir[0] * t, org[1] + dir[1] * t, org[2] + dir[2] * t};
  p[axis] = side > 0.0 ? hi[axis] : lo[axis];   /* exactly on the face */
  double n[3] = {0.0, 0.0, 0.0};
  n[axis] = side;
  pn_shape_set_hit(hit, obj, t, pn_v3(p[0], p[1], p[2]), pn_v3(n[0], n[1], n[2]));
  return true;
}

static bool box_inside(const pn_object *obj, const void *data, pn_vec3 p) {
  (void)data;
  double lo[3], hi[3];
  box_corners(obj, lo, hi);
  return p.x > lo[0] && p.x < hi[0] && p.y > lo[1] && p.y < hi[1] && p.z > lo[2] && p.z < hi[2];
}

const pn_shape_ops pn_shape_box_ops = {
  .name = "box",
  .bounds = box_bounds,
  .intersect = box_intersect,
  .inside = box_inside,
};
