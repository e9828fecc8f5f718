/* eval_scene.c — scene blocks: objects and their modifiers, transformations, camera, lights,
 * global_settings, background; and the top-level statements. */
#include <math.h>
#include <string.h>
#include "arena.h"
#include "diag.h"
#include "eval.h"

/* ---- transformations */

pn_xform *pn_eval_transform_block(pn_eval *ev, const pn_ast *block) {
  pn_xform *t = pn_arena_alloc(sizeof *t);
  pn_xform_identity(t);
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    pn_xform x;
    if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_TRANSFORM) pn_xform_then(t, it.val.ptr);
    else if (it.kind == PN_ITEM_WORD && it.kw == PN_KW_INVERSE) pn_xform_invert(t);
    else if (pn_eval_transform_item(ev, &c, &it, &x)) pn_xform_then(t, &x);
    else pn_eval_unexpected(ev, &it, "a transform");
  }
  pn_cursor_done(&c);
  return t;
}

bool pn_eval_transform_item(pn_eval *ev, pn_cursor *c, const pn_item *it, pn_xform *out) {
  if (it->kind == PN_ITEM_BLOCK && it->kw == PN_KW_TRANSFORM) {
    *out = *pn_eval_transform_block(ev, it->node);
    return true;
  }
  if (it->kind != PN_ITEM_WORD) return false;
  switch (it->kw) {
  case PN_KW_TRANSLATE: pn_xform_translate(out, pn_cursor_vector(c, "a translation")); return true;
  case PN_KW_ROTATE: pn_xform_rotate(out, pn_cursor_vector(c, "a rotation")); return true;
  case PN_KW_SCALE: {
    pn_item at = pn_cursor_peek(c);
    pn_vec3 s = pn_cursor_vector(c, "a scale");
    if (s.x == 0 || s.y == 0 || s.z == 0) {
      pn_diag_warning(at.loc, "scaling by zero; using 1 for that component, as POV-Ray does");
      if (s.x == 0) s.x = 1;
      if (s.y == 0) s.y = 1;
      if (s.z == 0) s.z = 1;
    }
    pn_xform_scale(out, s);
    return true;
  }
  case PN_KW_MATRIX: {
    pn_item at = pn_cursor_peek(c);
    pn_value v = pn_cursor_value(c, "a matrix <12 values>");
    if (v.type != PN_V_MATRIX) pn_eval_fail(ev, at.loc, "matrix needs a vector of 12 values");
    if (!pn_xform_from_pov_matrix(out, v.ptr)) pn_eval_fail(ev, at.loc, "this matrix cannot be inverted");
    return true;
  }
  case PN_KW_TRANSFORM: {
    pn_item at = pn_cursor_peek(c);
    pn_value v = pn_cursor_value(c, "a transform");
    if (v.type != PN_V_TRANSFORM)
      pn_eval_fail(ev, at.loc, "expected a transform, found a %s", pn_value_type_name(v.type));
    *out = *(pn_xform *)v.ptr;
    return true;
  }
  default:
    return false;
  }
}

/* ---- objects */

static void object_transform(pn_object *o, const pn_xform *t) {
  pn_xform_then(&o->xform, t);
  o->has_xform = !pn_xform_is_identity(&o->xform);
  if (o->texture) pn_texture_transform(o->texture, t);
}

static pn_texture *own_texture(pn_eval *ev, pn_object *o) {
  if (!o->texture) o->texture = pn_texture_copy(ev->default_texture);
  return o->texture;
}

static void object_modifier(pn_eval *ev, pn_cursor *c, const pn_item *it, pn_object *o,
                            const char *what) {
  pn_xform t;
  if (pn_eval_transform_item(ev, c, it, &t)) { object_transform(o, &t); return; }
  if (it->kind == PN_ITEM_BLOCK) {
    switch (it->kw) {
    case PN_KW_TEXTURE: o->texture = pn_eval_texture(ev, it->node, o->texture); return;
    case PN_KW_PIGMENT: {
      pn_texture *tx = own_texture(ev, o);
      tx->pigment = pn_eval_pigment(ev, it->node, tx->pigment);
      return;
    }
    case PN_KW_FINISH: {
      pn_texture *tx = own_texture(ev, o);
      tx->finish = pn_eval_finish(ev, it->node, tx->finish);
      return;
    }
    default: break;
    }
  } else if (it->kind == PN_ITEM_VALUE && it->val.type == PN_V_TEXTURE) {
    o->texture = pn_texture_copy(it->val.ptr);
    return;
  } else if (it->kind == PN_ITEM_WORD) {
    unsigned flag = 0;
    switch (it->kw) {
    case PN_KW_NO_SHADOW: flag = PN_OBJ_NO_SHADOW; break;
    case PN_KW_NO_IMAGE: flag = PN_OBJ_NO_IMAGE; break;
    case PN_KW_NO_REFLECTION: flag = PN_OBJ_NO_REFLECTION; break;
    case PN_KW_HOLLOW: flag = PN_OBJ_HOLLOW; break;
    case PN_KW_INVERSE: o->flags ^= PN_OBJ_INVERSE; return;
    default: break;
    }
    if (flag) {
      bool on = pn_cursor_optional_bool(c);
      o->flags = on ? o->flags | flag : o->flags & ~flag;
      return;
    }
  }
  if ((it->kind == PN_ITEM_WORD || it->kind == PN_ITEM_BLOCK) &&
      pn_keyword_class(it->kw) != PN_KWC_UNSUPPORTED) {
    switch (it->kw) {
    case PN_KW_INTERIOR: case PN_KW_NORMAL: case PN_KW_BOUNDED_BY: case PN_KW_CLIPPED_BY:
    case PN_KW_OPEN: case PN_KW_STURM: case PN_KW_MOTION: case PN_KW_DOUBLE_ILLUMINATE:
      pn_eval_fail(ev, it->loc, "'%s' on objects is not supported by penumbra yet", pn_keyword_name(it->kw));
    default: break;
    }
  }
  pn_eval_unexpected(ev, it, what);
}

static pn_object *new_object(pn_shape_kind k, pn_loc loc) {
  pn_object *o = pn_arena_alloc(sizeof *o);
  o->shape = k;
  o->loc = loc;
  pn_xform_identity(&o->xform);
  return o;
}

static pn_object *copy_object(const pn_object *src, pn_loc loc) {
  pn_object *o = pn_arena_alloc(sizeof *o);
  *o = *src;
  if (src->texture) o->texture = pn_texture_copy(src->texture);
  o->loc = loc;
  return o;
}

static pn_object *eval_object(pn_eval *ev, const pn_ast *block) {
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  pn_object *o = NULL;
  const char *what = pn_keyword_name(block->kw);
  switch (block->kw) {
  case PN_KW_SPHERE: {
    o = new_object(PN_SHAPE_SPHERE, block->loc);
    pn_vec3 ctr = pn_cursor_vector(&c, "the centre of the sphere");
    o->p[0] = ctr.x; o->p[1] = ctr.y; o->p[2] = ctr.z;
    o->p[3] = pn_cursor_float(&c, "the radius of the sphere");
    break;
  }
  case PN_KW_PLANE: {
    o = new_object(PN_SHAPE_PLANE, block->loc);
    pn_item at = pn_cursor_peek(&c);
    pn_vec3 n = pn_cursor_vector(&c, "the normal of the plane");
    if (pn_v3_len(n) == 0) pn_eval_fail(ev, at.loc, "the plane's normal is a zero vector");
    double len = pn_v3_len(n);
    n = pn_v3_scale(n, 1.0 / len);
    o->p[0] = n.x; o->p[1] = n.y; o->p[2] = n.z;
    o->p[3] = pn_cursor_float(&c, "the plane's distance from the origin");
    break;
  }
  case PN_KW_BOX: {
    o = new_object(PN_SHAPE_BOX, block->loc);
    pn_vec3 a = pn_cursor_vector(&c, "the first corner of the box");
    pn_vec3 b = pn_cursor_vector(&c, "the second corner of the box");
    o->p[0] = fmin(a.x, b.x); o->p[1] = fmin(a.y, b.y); o->p[2] = fmin(a.z, b.z);
    o->p[3] = fmax(a.x, b.x); o->p[4] = fmax(a.y, b.y); o->p[5] = fmax(a.z, b.z);
    break;
  }
  case PN_KW_OBJECT: {
    pn_item it = pn_cursor_next(&c);
    if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_OBJECT) o = copy_object(it.val.ptr, block->loc);
    else if (it.kind == PN_ITEM_BLOCK) {
      pn_value v = pn_eval_block(ev, it.node);
      if (v.type != PN_V_OBJECT) pn_eval_fail(ev, it.loc, "object { } needs an object, found a %s",
                                              pn_value_type_name(v.type));
      o = v.ptr;
    } else if (it.kind == PN_ITEM_VALUE) {
      pn_eval_fail(ev, it.loc, "object { } needs an object identifier, found a %s",
                   pn_value_type_name(it.val.type));
    } else {
      pn_eval_fail(ev, it.loc, "object { } needs an object identifier");
    }
    break;
  }
  default:
    pn_cursor_done(&c);
    if (pn_keyword_class(block->kw) == PN_KWC_UNSUPPORTED)
      pn_eval_fail(ev, block->loc, "'%s' is not supported by penumbra", what);
    pn_eval_fail(ev, block->loc, "'%s' is not supported by penumbra yet", what);
  }
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c))
    object_modifier(ev, &c, &it, o, what);
  pn_cursor_done(&c);
  return o;
}

/* ---- camera: placement keywords are gathered, then applied in POV-Ray's order */

static pn_camera *eval_camera(pn_eval *ev, const pn_ast *block) {
  pn_camera *cam = pn_arena_alloc(sizeof *cam);
  pn_camera_default(cam);
  cam->loc = block->loc;
  pn_vec3 sky = pn_v3(0, 1, 0), look_at = pn_v3(0, 0, 0);
  bool has_look_at = false;
  double angle = 0;
  pn_xform xf;
  pn_xform_identity(&xf);
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    pn_xform t;
    if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_CAMERA) { *cam = *(pn_camera *)it.val.ptr; continue; }
    if (pn_eval_transform_item(ev, &c, &it, &t)) { pn_xform_then(&xf, &t); continue; }
    if (it.kind != PN_ITEM_WORD) pn_eval_unexpected(ev, &it, "a camera");
    switch (it.kw) {
    case PN_KW_PERSPECTIVE: break;
    case PN_KW_LOCATION: cam->location = pn_cursor_vector(&c, "the camera location"); break;
    case PN_KW_LOOK_AT: look_at = pn_cursor_vector(&c, "the point to look at"); has_look_at = true; break;
    case PN_KW_DIRECTION: cam->direction = pn_cursor_vector(&c, "the camera direction"); break;
    case PN_KW_RIGHT: cam->right = pn_cursor_vector(&c, "the camera's right vector"); break;
    case PN_KW_UP: cam->up = pn_cursor_vector(&c, "the camera's up vector"); break;
    case PN_KW_SKY: sky = pn_cursor_vector(&c, "the sky vector"); break;
    case PN_KW_ANGLE: {
      pn_item at = pn_cursor_peek(&c);
      angle = pn_cursor_float(&c, "the viewing angle");
      if (angle <= 0 || angle >= 180) pn_eval_fail(ev, at.loc, "the camera angle must be between 0 and 180 degrees");
      break;
    }
    default:
      if (pn_keyword_class(it.kw) == PN_KWC_WORD)
        pn_eval_fail(ev, it.loc, "'%s' in a camera is not supported by penumbra yet", pn_keyword_name(it.kw));
      pn_eval_unexpected(ev, &it, "a camera");
    }
  }
  pn_cursor_done(&c);
  if (angle > 0) {
    double len = 0.5 * pn_v3_len(cam->right) / tan(angle * M_PI / 360.0);
    cam->direction = pn_v3_scale(pn_v3_norm(cam->direction), len);
  }
  if (has_look_at) {
    double dl = pn_v3_len(cam->direction), ul = pn_v3_len(cam->up), rl = pn_v3_len(cam->right);
    double hand = pn_v3_dot(pn_v3_cross(cam->up, cam->direction), cam->right);
    pn_vec3 d = pn_v3_norm(pn_v3_sub(look_at, cam->location));
    pn_vec3 r = pn_v3_cross(sky, d);
    if (pn_v3_len(r) == 0) pn_eval_fail(ev, block->loc, "the camera looks along its sky vector");
    r = pn_v3_norm(r);
    pn_vec3 u = pn_v3_cross(d, r);
    cam->direction = pn_v3_scale(d, dl);
    cam->right = pn_v3_scale(r, hand > 0 ? rl : -rl);
    cam->up = pn_v3_scale(u, ul);
  }
  cam->location = pn_xform_point(&xf, cam->location);
  cam->direction = pn_xform_vector(&xf, cam->direction);
  cam->right = pn_xform_vector(&xf, cam->right);
  cam->up = pn_xform_vector(&xf, cam->up);
  return cam;
}

/* ---- lights and settings */

static pn_light *eval_light(pn_eval *ev, const pn_ast *block) {
  pn_light *l = pn_arena_alloc(sizeof *l);
  l->loc = block->loc;
  l->color = pn_rgb_make(1, 1, 1);
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  pn_item first = pn_cursor_peek(&c);
  if (first.kind == PN_ITEM_VALUE && first.val.type == PN_V_LIGHT) {
    pn_cursor_next(&c);
    *l = *(pn_light *)first.val.ptr;
  } else {
    l->pos = pn_cursor_vector(&c, "the light's position");
  }
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    pn_xform t;
    double col[5];
    if (it.kind == PN_ITEM_VALUE && pn_value_to_color(&it.val, col)) {
      l->color = pn_rgb_make(col[0], col[1], col[2]);
    } else if (pn_eval_transform_item(ev, &c, &it, &t)) {
      l->pos = pn_xform_point(&t, l->pos);
    } else if ((it.kind == PN_ITEM_WORD || it.kind == PN_ITEM_BLOCK) &&
               pn_keyword_class(it.kw) == PN_KWC_WORD) {
      pn_eval_fail(ev, it.loc, "'%s' in a light_source is not supported by penumbra yet", pn_keyword_name(it.kw));
    } else {
      pn_eval_unexpected(ev, &it, "a light_source");
    }
  }
  pn_cursor_done(&c);
  return l;
}

static void eval_global_settings(pn_eval *ev, const pn_ast *block) {
  pn_globals *g = &ev->scene->globals;
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    if (it.kind != PN_ITEM_WORD && it.kind != PN_ITEM_BLOCK) pn_eval_unexpected(ev, &it, "global_settings");
    switch (it.kw) {
    case PN_KW_ASSUMED_GAMMA: {
      pn_item at = pn_cursor_peek(&c);
      g->assumed_gamma = pn_cursor_float(&c, "a gamma value");
      if (g->assumed_gamma <= 0) pn_eval_fail(ev, at.loc, "assumed_gamma must be positive");
      break;
    }
    case PN_KW_MAX_TRACE_LEVEL: {
      pn_item at = pn_cursor_peek(&c);
      double v = pn_cursor_float(&c, "a trace level");
      if (v < 1 || v > 256) pn_eval_fail(ev, at.loc, "max_trace_level must be between 1 and 256");
      g->max_trace_level = (int)v;
      break;
    }
    case PN_KW_AMBIENT_LIGHT: {
      pn_item at = pn_cursor_peek(&c);
      pn_value v = pn_cursor_value(&c, "an ambient light colour");
      double col[5];
      if (!pn_value_to_color(&v, col)) pn_eval_fail(ev, at.loc, "expected a colour");
      g->ambient_light = pn_rgb_make(col[0], col[1], col[2]);
      break;
    }
    default:
      if (pn_keyword_class(it.kw) == PN_KWC_UNSUPPORTED)
        pn_eval_fail(ev, it.loc, "'%s' is not supported by penumbra", pn_keyword_name(it.kw));
      pn_eval_fail(ev, it.loc, "'%s' in global_settings is not supported by penumbra yet", pn_keyword_name(it.kw));
    }
  }
  pn_cursor_done(&c);
}

static void eval_background(pn_eval *ev, const pn_ast *block) {
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  pn_item at = pn_cursor_peek(&c);
  pn_value v = pn_cursor_value(&c, "a background colour");
  if (!pn_value_to_color(&v, ev->scene->background.c))
    pn_eval_fail(ev, at.loc, "expected a colour, found a %s", pn_value_type_name(v.type));
  pn_item more = pn_cursor_next(&c);
  if (more.kind != PN_ITEM_END) pn_eval_unexpected(ev, &more, "background");
  pn_cursor_done(&c);
}

/* ---- blocks as values, and top-level statements */

pn_value pn_eval_block(pn_eval *ev, const pn_ast *block) {
  switch (block->kw) {
  case PN_KW_PIGMENT: return pn_value_ptr(PN_V_PIGMENT, pn_eval_pigment(ev, block, NULL));
  case PN_KW_FINISH: return pn_value_ptr(PN_V_FINISH, pn_eval_finish(ev, block, NULL));
  case PN_KW_TEXTURE: return pn_value_ptr(PN_V_TEXTURE, pn_eval_texture(ev, block, NULL));
  case PN_KW_CAMERA: return pn_value_ptr(PN_V_CAMERA, eval_camera(ev, block));
  case PN_KW_LIGHT_SOURCE: return pn_value_ptr(PN_V_LIGHT, eval_light(ev, block));
  case PN_KW_TRANSFORM: return pn_value_ptr(PN_V_TRANSFORM, pn_eval_transform_block(ev, block));
  default: return pn_value_ptr(PN_V_OBJECT, eval_object(ev, block));
  }
}

void pn_eval_statement(pn_eval *ev, const pn_item *it) {
  if (it->kind != PN_ITEM_BLOCK) pn_eval_unexpected(ev, it, "the scene");
  switch (it->kw) {
  case PN_KW_CAMERA: ev->scene->camera = *eval_camera(ev, it->node); return;
  case PN_KW_LIGHT_SOURCE: pn_scene_add_light(ev->scene, eval_light(ev, it->node)); return;
  case PN_KW_GLOBAL_SETTINGS: eval_global_settings(ev, it->node); return;
  case PN_KW_BACKGROUND: eval_background(ev, it->node); return;
  case PN_KW_PIGMENT: case PN_KW_FINISH: case PN_KW_TEXTURE: case PN_KW_TRANSFORM:
    pn_eval_fail(ev, it->loc, "a %s cannot stand alone in the scene", pn_keyword_name(it->kw));
  default: {
    pn_object *o = eval_object(ev, it->node);
    own_texture(ev, o);
    pn_scene_add_object(ev->scene, o);
  }
  }
}
