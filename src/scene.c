/* scene.c — scene containers, POV-Ray 3.7's defaults, and the --dump-scene text form. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "scene.h"

void pn_camera_default(pn_camera *c) {
  memset(c, 0, sizeof *c);
  c->location = pn_v3(0, 0, 0);
  c->direction = pn_v3(0, 0, 1);
  c->up = pn_v3(0, 1, 0);
  c->right = pn_v3(1.33, 0, 0);
  c->confidence = 0.9;
  c->variance = 1.0 / 128.0;
  c->shutter_open = 0.0;
  c->shutter_close = 1.0;
  c->shutter = PN_SHUTTER_BOX;
}

void pn_finish_default(pn_finish *f) {
  memset(f, 0, sizeof *f);
  f->ambient = pn_rgb_make(0.1, 0.1, 0.1);
  f->emission = pn_rgb_make(0, 0, 0);
  f->diffuse = 0.6;
  f->brilliance = 1.0;
  f->phong = 0.0;
  f->phong_size = 40.0;
  f->specular = 0.0;
  f->roughness = 0.05;
  f->reflection_falloff = 1.0;
  f->reflection_exponent = 1.0;
}

void pn_scene_init(pn_scene *scene) {
  memset(scene, 0, sizeof *scene);
  pn_camera_default(&scene->camera);
  scene->globals.assumed_gamma = 0.0;
  scene->globals.max_trace_level = 5;
  scene->globals.adc_bailout = 1.0 / 255.0;
  scene->globals.ambient_light = pn_rgb_make(1, 1, 1);
  scene->version = 3.7;
}

/* Make room for one more pointer in a growable array; exits (status 3, as the arena does)
 * when memory runs out. */
static void *grow(void *array, size_t n, size_t *cap) {
  if (n < *cap) return array;
  size_t ncap = *cap ? *cap * 2 : 16;
  void *p = realloc(array, ncap * sizeof(void *));
  if (!p) {
    fputs("penumbra: out of memory\n", stderr);
    exit(3);
  }
  *cap = ncap;
  return p;
}

void pn_scene_add_object(pn_scene *scene, pn_object *obj) {
  scene->objects = grow(scene->objects, scene->n_objects, &scene->cap_objects);
  scene->objects[scene->n_objects++] = obj;
}

void pn_scene_add_light(pn_scene *scene, pn_light *light) {
  scene->lights = grow(scene->lights, scene->n_lights, &scene->cap_lights);
  scene->lights[scene->n_lights++] = light;
}

void pn_scene_free(pn_scene *scene) {
  free(scene->objects);
  free(scene->lights);
  scene->objects = NULL;
  scene->lights = NULL;
  scene->n_objects = scene->cap_objects = 0;
  scene->n_lights = scene->cap_lights = 0;
}

/* ---- dump */

/* A number as %.6g, with rounding noise below 1e-12 (cos 90°) and -0 printed as 0, so the
 * text is the same on every libm. */
static void num(FILE *f, double v) {
  if (fabs(v) < 1e-12) v = 0.0;
  fprintf(f, "%.6g", v + 0.0);
}

static void vec(FILE *f, const double *v, int n) {
  fputc('<', f);
  for (int i = 0; i < n; i++) {
    if (i) fputc(',', f);
    num(f, v[i]);
  }
  fputc('>', f);
}

static void v3(FILE *f, const char *label, pn_vec3 v) {
  double a[3] = {v.x, v.y, v.z};
  fprintf(f, " %s ", label);
  vec(f, a, 3);
}

static void rgb(FILE *f, const char *label, pn_rgb c) {
  double a[3] = {c.r, c.g, c.b};
  fprintf(f, " %s ", label);
  vec(f, a, 3);
}

static void xform(FILE *f, const pn_xform *t, bool has) {
  fputs(" transform [", f);
  pn_xform id;
  pn_xform_identity(&id);
  if (!has) t = &id;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 4; j++) {
      if (i || j) fputc(' ', f);
      num(f, t->m[i][j]);
    }
  fputc(']', f);
}

static void pigment(FILE *f, const pn_pigment *p, int depth) {
  fprintf(f, "%*spigment", 2 * depth, "");
  if (!p) {
    fputs(" none\n", f);
    return;
  }
  switch (p->pattern) {
  case PN_PATTERN_SOLID:
    fputs(" color ", f);
    vec(f, p->color.c, 5);
    break;
  case PN_PATTERN_CHECKER:
    fputs(" checker", f);
    break;
  default:
    fprintf(f, " pattern %d", (int)p->pattern);
    break;
  }
  if (p->has_xform) xform(f, &p->xform, true);
  fputc('\n', f);
  if (p->pattern == PN_PATTERN_CHECKER)
    for (int i = 0; i < 2; i++) pigment(f, p->sub[i], depth + 1);
}

static void finish(FILE *f, const pn_finish *fin) {
  if (!fin) {
    fputs("  finish none\n", f);
    return;
  }
  fputs("  finish", f);
  rgb(f, "ambient", fin->ambient);
  rgb(f, "emission", fin->emission);
  const char *names[] = {"diffuse", "brilliance", "phong", "phong_size", "specular",
                         "roughness"};
  const double vals[] = {fin->diffuse, fin->brilliance, fin->phong, fin->phong_size,
                         fin->specular, fin->roughness};
  for (int i = 0; i < 6; i++) {
    fprintf(f, " %s ", names[i]);
    num(f, vals[i]);
  }
  fputc('\n', f);
}

static void flags(FILE *f, unsigned fl) {
  static const char *names[] = {"no_shadow", "hollow", "inverse", "no_image", "no_reflection",
                                "double_illuminate"};
  fputs(" flags ", f);
  if (!fl) {
    fputs("none", f);
    return;
  }
  bool first = true;
  for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) {
    if (!(fl & (1u << i))) continue;
    fprintf(f, "%s%s", first ? "" : "|", names[i]);
    first = false;
  }
}

static void object(FILE *f, const pn_object *o) {
  const double *p = o->p;
  switch (o->shape) {
  case PN_SHAPE_SPHERE:
    fputs("sphere", f);
    v3(f, "center", pn_v3(p[0], p[1], p[2]));
    fputs(" radius ", f);
    num(f, p[3]);
    break;
  case PN_SHAPE_PLANE:
    fputs("plane", f);
    v3(f, "normal", pn_v3(p[0], p[1], p[2]));
    fputs(" distance ", f);
    num(f, p[3]);
    break;
  case PN_SHAPE_BOX:
    fputs("box", f);
    v3(f, "corner1", pn_v3(p[0], p[1], p[2]));
    v3(f, "corner2", pn_v3(p[3], p[4], p[5]));
    break;
  default:
    fprintf(f, "shape %d p", (int)o->shape);
    for (int i = 0; i < 18; i++) { fputc(' ', f); num(f, p[i]); }
    break;
  }
  flags(f, o->flags);
  xform(f, &o->xform, o->has_xform);
  fputc('\n', f);
  if (!o->texture) {
    fputs("  texture none\n", f);
    return;
  }
  pigment(f, o->texture->pigment, 1);
  finish(f, o->texture->finish);
}

void pn_scene_dump(const pn_scene *scene, void *file) {
  FILE *f = file;
  const pn_globals *g = &scene->globals;
  fputs("version ", f);
  num(f, scene->version);
  fputs("\nglobal_settings assumed_gamma ", f);
  num(f, g->assumed_gamma);
  fprintf(f, " max_trace_level %d", g->max_trace_level);
  rgb(f, "ambient_light", g->ambient_light);
  fputs("\nbackground ", f);
  vec(f, scene->background.c, 5);
  fputs("\ncamera", f);
  v3(f, "location", scene->camera.location);
  v3(f, "direction", scene->camera.direction);
  v3(f, "right", scene->camera.right);
  v3(f, "up", scene->camera.up);
  fputc('\n', f);
  for (size_t i = 0; i < scene->n_lights; i++) {
    fputs("light", f);
    double pos[3] = {scene->lights[i]->pos.x, scene->lights[i]->pos.y, scene->lights[i]->pos.z};
    fputc(' ', f);
    vec(f, pos, 3);
    rgb(f, "color", scene->lights[i]->color);
    fputc('\n', f);
  }
  for (size_t i = 0; i < scene->n_objects; i++) object(f, scene->objects[i]);
}
