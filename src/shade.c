/* shade.c — Whitted shading with POV-Ray 3.7's finish formulas. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "shade.h"
#include "texture.h"
#include "xform.h"

/* ---- shading */

/* Scale of a point's coordinates (at least 1), for offsets that stay above rounding error. */
static double point_scale(pn_vec3 p) {
  return fmax(fmax(fabs(p.x), fabs(p.y)), fmax(fabs(p.z), 1.0));
}

/* Relative size of the shadow-ray offset: far above the rounding error of a hit point
 * (~1e-15 relative), far below anything visible. */
#define SHADOW_EPS 1e-9

/* The light reaching point p (normal n facing the viewer) from one light, or false when the
 * light is behind the surface or shadowed. Sets *l to the unit direction to the light. */
static bool light_visible(const pn_render_scene *rs, const pn_light *light, pn_vec3 p,
                          pn_vec3 n, pn_vec3 *l, pn_shade_ctx *ctx) {
  pn_vec3 to = pn_v3_sub(light->pos, p);
  double dist = pn_v3_len(to);
  if (!(dist > 0.0)) return false;
  *l = pn_v3_scale(to, 1.0 / dist);
  if (!(pn_v3_dot(n, *l) > 0.0)) return false;
  /* start off the surface along the normal, towards the light's side; stop short of it */
  pn_vec3 org = pn_v3_madd(p, n, SHADOW_EPS * point_scale(p));
  pn_vec3 d = pn_v3_sub(light->pos, org);
  double len = pn_v3_len(d);
  if (!(len > 0.0)) return true;
  pn_ray shadow = {org, pn_v3_scale(d, 1.0 / len), 0.0};
  double tmax = len - SHADOW_EPS * point_scale(light->pos);
  ctx->stats.shadow_rays++;
  return !(tmax > 0.0 && pn_trace_occluded(rs, &shadow, 0.0, tmax));
}

/* Diffuse, phong and specular of one unshadowed light (POV-Ray 3.7):
 *   diffuse  = pigment * light * diffuse * (N.L)^brilliance
 *   phong    = light * phong * (R.L)^phong_size,  R = reflect(D, N)
 *   specular = light * specular * (N.H)^(1/roughness),  H = normalize(L - D) */
static pn_rgb light_term(const pn_finish *f, pn_rgb pigment, pn_rgb light, pn_vec3 n,
                         pn_vec3 l, pn_vec3 d) {
  pn_rgb c = pn_rgb_make(0, 0, 0);
  double ndl = pn_v3_dot(n, l);
  if (f->diffuse != 0.0) {
    double k = f->diffuse * (f->brilliance == 1.0 ? ndl : pow(ndl, f->brilliance));
    c = pn_rgb_add(c, pn_rgb_scale(pn_rgb_mul(pigment, light), k));
  }
  if (f->phong > 0.0) {
    double cr = pn_v3_dot(pn_v3_reflect(d, n), l);
    if (cr > 0.0) c = pn_rgb_add(c, pn_rgb_scale(light, f->phong * pow(cr, f->phong_size)));
  }
  if (f->specular > 0.0 && f->roughness > 0.0) {
    double cn = pn_v3_dot(n, pn_v3_norm(pn_v3_sub(l, d)));
    if (cn > 0.0)
      c = pn_rgb_add(c, pn_rgb_scale(light, f->specular * pow(cn, 1.0 / f->roughness)));
  }
  return c;
}

pn_rgb pn_shade_ray(const pn_render_scene *rs, const pn_ray *ray, pn_shade_ctx *ctx) {
  ctx->stats.camera_rays++;
  pn_hit hit;
  if (!pn_trace_nearest(rs, ray, PN_SHADE_TMIN, INFINITY, &hit)) return rs->background;
  const pn_object *obj = hit.obj;
  pn_vec3 p = hit.point, n = hit.normal;
  if (obj->has_xform) {
    p = pn_xform_point(&obj->xform, p);
    n = pn_xform_normal(&obj->xform, n);
  }
  n = pn_v3_norm(n);
  pn_vec3 d = pn_v3_norm(ray->dir);
  if (pn_v3_dot(n, d) > 0.0) n = pn_v3_neg(n);   /* face the incoming ray */

  const pn_texture *tex = obj->texture;
  const pn_finish *f = tex->finish;
  pn_color5 pc = pn_pigment_eval(tex ? tex->pigment : NULL, p);
  pn_rgb pig = pn_color5_rgb(&pc);

  /* ambient (scaled by ambient_light) and emission (not), both tinted by the pigment */
  const pn_globals *g = &rs->scene->globals;
  pn_rgb amb = pn_rgb_add(pn_rgb_mul(f->ambient, g->ambient_light), f->emission);
  pn_rgb col = pn_rgb_mul(pig, amb);
  for (size_t i = 0; i < rs->scene->n_lights; i++) {
    const pn_light *light = rs->scene->lights[i];
    pn_vec3 l;
    if (!light_visible(rs, light, p, n, &l, ctx)) continue;
    col = pn_rgb_add(col, light_term(f, pig, light->color, n, l, d));
  }
  return col;
}
