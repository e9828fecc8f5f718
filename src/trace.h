/* trace.h — the render-side scene and ray queries: nearest hit and shadow (any-hit) tests,
 * through a two-level BVH (objects at the top, each shared mesh's own BVH below).
 *
 * All intersection goes through these queries. The prepared scene is immutable once built and
 * shared by all threads; queries allocate nothing.
 */
#ifndef PN_TRACE_H
#define PN_TRACE_H

#include <stdbool.h>
#include <stddef.h>
#include "bvh.h"
#include "color.h"
#include "csg.h"
#include "scene.h"
#include "shape.h"
#include "vec.h"

/* Smallest t accepted along camera rays (whose directions are unit length): objects closer to
 * the eye than this are not seen, as POV-Ray's depth tolerance. */
#define PN_SHADE_TMIN 1e-6

/* One top-level object, prepared for tracing. */
typedef struct pn_render_object {
  const pn_object *obj;       /* the scene object */
  pn_csg_node node;           /* its primitive or CSG tree */
  pn_vec3 lo, hi;             /* world-space bounds; valid when bounded */
  bool bounded;               /* false: infinite (a plane, an inverse): tested by every ray */
  unsigned flags;             /* obj->flags (no_shadow, no_image, no_reflection) */
} pn_render_object;

/* The scene as the renderer sees it. */
typedef struct pn_render_scene {
  const pn_scene *scene;        /* the source scene (lights, globals, camera) */
  pn_render_object *objects;    /* every top-level object (except bare lights), scene order */
  size_t n_objects;
  size_t n_casters;             /* how many cast shadows (no PN_OBJ_NO_SHADOW) */
  uint32_t *unbounded;          /* indices of the unbounded objects */
  size_t n_unbounded;
  pn_bvh bvh;                   /* over the bounded objects; prims index objects */
  pn_csg_cache cache;           /* prepared primitive data (mesh BVHs, shared by instances) */
  pn_rgb background;            /* colour of rays that hit nothing */
} pn_render_scene;

/* Build and free the prepared scene. 0, or -1 when memory runs out. */
int pn_render_scene_init(pn_render_scene *rs, const pn_scene *scene);
void pn_render_scene_free(pn_render_scene *rs);

/* The nearest hit along a world-space ray with tmin < t < tmax among the objects none of
 * whose flags are in skip (e.g. PN_OBJ_NO_REFLECTION for reflected rays). hit->point and
 * hit->normal are in the object space of hit->obj. */
bool pn_trace_query(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax,
                    unsigned skip, pn_hit *hit);
/* Camera rays: pn_trace_query skipping no_image objects. */
bool pn_trace_nearest(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax,
                      pn_hit *hit);
/* Whether any shadow-casting object lies along the ray with tmin < t < tmax. */
bool pn_trace_occluded(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax);

/* The world-space rounding-error bound of a hit point: offset a new ray's origin by (a little
 * more than) this along the normal, away from the surface, to leave it without acne. */
double pn_trace_hit_error(const pn_hit *hit);
#endif
