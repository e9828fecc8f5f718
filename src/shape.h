/* shape.h — the geometric primitives behind one small const vtable: object-space bounds,
 * ray intersection and inside tests. One primitive per file (shape_sphere.c, shape_plane.c,
 * shape_box.c).
 *
 * Rays arrive in object space: the caller applies the object's inverse transform and does not
 * renormalise the direction, so t means the same in object and world space.
 */
#ifndef PN_SHAPE_H
#define PN_SHAPE_H

#include <stdbool.h>
#include "scene.h"
#include "vec.h"

/* A ray-surface intersection, in object space. */
typedef struct pn_hit {
  double t;               /* ray parameter of the hit */
  pn_vec3 point;          /* object-space hit point */
  pn_vec3 normal;         /* object-space outward normal, not necessarily unit length */
  const pn_object *obj;   /* the object hit */
} pn_hit;

typedef struct pn_shape_ops {
  const char *name;       /* "sphere", "plane", "box" */
  /* Object-space bounds; unbounded axes are -INFINITY..+INFINITY. */
  void (*bounds)(const pn_object *obj, pn_vec3 *lo, pn_vec3 *hi);
  /* The nearest hit with tmin < t < tmax; fills hit and returns true, else returns false
   * and leaves hit alone. */
  bool (*intersect)(const pn_object *obj, const pn_ray *object_space_ray, double tmin,
                    double tmax, pn_hit *hit);
  /* Whether an object-space point is strictly inside the solid (ignores PN_OBJ_INVERSE). */
  bool (*inside)(const pn_object *obj, pn_vec3 p);
} pn_shape_ops;

extern const pn_shape_ops pn_shape_sphere_ops;
extern const pn_shape_ops pn_shape_plane_ops;
extern const pn_shape_ops pn_shape_box_ops;

/* The operations of a primitive kind; NULL for an unknown kind. */
static inline const pn_shape_ops *pn_shape_ops_of(pn_shape_kind kind) {
  switch (kind) {
  case PN_SHAPE_SPHERE: return &pn_shape_sphere_ops;
  case PN_SHAPE_PLANE: return &pn_shape_plane_ops;
  case PN_SHAPE_BOX: return &pn_shape_box_ops;
  default: return NULL;
  }
}
#endif
