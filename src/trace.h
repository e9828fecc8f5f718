/* trace.h — the render-side scene and ray queries: nearest hit and shadow (any-hit) tests.
 *
 * All intersection goes through pn_trace_nearest and pn_trace_occluded, so that an
 * acceleration structure can replace the flat object list behind them.
 */
#ifndef PN_TRACE_H
#define PN_TRACE_H

#include <stdbool.h>
#include <stddef.h>
#include "color.h"
#include "scene.h"
#include "shape.h"
#include "vec.h"

/* Smallest t accepted along camera rays (whose directions are unit length): objects closer to
 * the eye than this are not seen, as POV-Ray's depth tolerance. */
#define PN_SHADE_TMIN 1e-6

/* One object, prepared for tracing. */
typedef struct pn_render_object {
  const pn_object *obj;       /* the scene object */
  const pn_shape_ops *ops;    /* its primitive's operations */
  pn_vec3 lo, hi;             /* world-space bounds (slightly padded); valid when bounded */
  bool bounded;               /* false: infinite (a plane): no bounds test */
  bool identity;              /* no transform: world rays are used as they are */
} pn_render_object;

/* The scene as the renderer sees it. Immutable once built: shared by all threads. */
typedef struct pn_render_scene {
  const pn_scene *scene;        /* the source scene (lights, globals, camera) */
  pn_render_object *objects;    /* every object with a known primitive, in scene order */
  size_t n_objects;
  pn_render_object *casters;    /* the objects that cast shadows (no PN_OBJ_NO_SHADOW) */
  size_t n_casters;
  pn_rgb background;            /* colour of rays that hit nothing */
} pn_render_scene;

/* Build and free the prepared scene. 0, or -1 when memory runs out. Objects whose shape kind
 * is unknown are left out. */
int pn_render_scene_init(pn_render_scene *rs, const pn_scene *scene);
void pn_render_scene_free(pn_render_scene *rs);

/* The nearest hit along a world-space ray with tmin < t < tmax. hit->point and hit->normal are
 * in the object space of hit->obj. */
bool pn_trace_nearest(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax,
                      pn_hit *hit);
/* Whether any shadow-casting object lies along the ray with tmin < t < tmax. */
bool pn_trace_occluded(const pn_render_scene *rs, const pn_ray *ray, double tmin, double tmax);

#endif
