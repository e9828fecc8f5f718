/* scene.h — scene entities: what the evaluator produces and the renderer consumes.
 *
 * Entities carry the source location they came from. They are allocated by the front end's
 * arena (pn_scene_alloc) and live as long as the scene.
 */
#ifndef PN_SCENE_H
#define PN_SCENE_H

#include <stdbool.h>
#include <stddef.h>
#include "color.h"
#include "source.h"
#include "vec.h"
#include "xform.h"

/* ---- textures */

typedef enum pn_pattern {
  PN_PATTERN_SOLID,    /* one colour */
  PN_PATTERN_CHECKER   /* 3-D checker of two sub-pigments */
} pn_pattern;

typedef struct pn_pigment pn_pigment;
struct pn_pigment {
  pn_pattern pattern;    /* which pattern */
  pn_color5 color;       /* SOLID: the colour */
  pn_pigment *sub[2];    /* CHECKER: the two sub-pigments */
  pn_xform xform;        /* pattern space to world (applied transforms) */
  bool has_xform;        /* false: identity, skip the transform */
  pn_loc loc;
};

typedef struct pn_finish {
  pn_rgb ambient;        /* default 0.1 */
  pn_rgb emission;       /* default 0 */
  double diffuse;        /* default 0.6 */
  double brilliance;     /* default 1 */
  double phong;          /* default 0 */
  double phong_size;     /* default 40 */
  double specular;       /* default 0 */
  double roughness;      /* default 0.05 */
  pn_loc loc;
} pn_finish;

typedef struct pn_texture {
  pn_pigment *pigment;   /* never NULL once attached to an object */
  pn_finish *finish;     /* never NULL once attached to an object */
  pn_loc loc;
} pn_texture;

/* ---- objects */

typedef enum pn_shape_kind {
  PN_SHAPE_SPHERE,       /* p: center xyz, radius */
  PN_SHAPE_PLANE,        /* p: normal xyz, distance (points with N·P = d) */
  PN_SHAPE_BOX           /* p: corner1 xyz, corner2 xyz (min/max sorted) */
} pn_shape_kind;

enum pn_object_flags {
  PN_OBJ_NO_SHADOW = 1 << 0,
  PN_OBJ_HOLLOW = 1 << 1,
  PN_OBJ_INVERSE = 1 << 2,
  PN_OBJ_NO_IMAGE = 1 << 3,
  PN_OBJ_NO_REFLECTION = 1 << 4,
  PN_OBJ_DOUBLE_ILLUMINATE = 1 << 5
};

typedef struct pn_object {
  pn_shape_kind shape;   /* primitive */
  double p[8];           /* shape parameters, see pn_shape_kind */
  pn_xform xform;        /* object space to world */
  bool has_xform;        /* false: identity */
  pn_texture *texture;   /* never NULL after evaluation */
  unsigned flags;        /* pn_object_flags */
  pn_loc loc;
} pn_object;

/* ---- lights, camera, settings */

typedef struct pn_light {
  pn_vec3 pos;           /* world position */
  pn_rgb color;          /* default white */
  pn_loc loc;
} pn_light;

typedef struct pn_camera {
  pn_vec3 location;      /* eye point */
  pn_vec3 direction;     /* to the image centre; its length is the focal distance */
  pn_vec3 right;         /* image x axis, full width */
  pn_vec3 up;            /* image y axis, full height */
  pn_loc loc;
} pn_camera;

typedef struct pn_globals {
  double assumed_gamma;      /* 0 = not given */
  int max_trace_level;       /* default 5 */
  pn_rgb ambient_light;      /* default 1 */
} pn_globals;

typedef struct pn_scene {
  pn_camera camera;          /* POV-Ray's default camera unless the scene has one */
  pn_globals globals;
  pn_color5 background;      /* default black */
  pn_object **objects;       /* top-level objects, in scene order */
  size_t n_objects, cap_objects;
  pn_light **lights;
  size_t n_lights, cap_lights;
  double version;            /* #version in effect at the end of the scene */
} pn_scene;

void pn_scene_init(pn_scene *scene);
void pn_scene_add_object(pn_scene *scene, pn_object *obj);
void pn_scene_add_light(pn_scene *scene, pn_light *light);
void pn_scene_free(pn_scene *scene);   /* the arrays; entities belong to the arena */

/* Defaults, as POV-Ray 3.7. */
void pn_finish_default(pn_finish *f);
void pn_camera_default(pn_camera *c);

/* --dump-scene: the evaluated entities in a stable text form. */
void pn_scene_dump(const pn_scene *scene, void *file);
#endif
