/* eval_texture.c — pigment, finish and texture blocks. */
#include <string.h>
#include "arena.h"
#include "eval.h"

static pn_pigment *solid(const double c[5], pn_loc loc) {
  pn_pigment *p = pn_arena_alloc(sizeof *p);
  p->pattern = PN_PATTERN_SOLID;
  memcpy(p->color.c, c, sizeof p->color.c);
  pn_xform_identity(&p->xform);
  p->loc = loc;
  return p;
}

pn_pigment *pn_pigment_copy(const pn_pigment *p) {
  pn_pigment *n = pn_arena_alloc(sizeof *n);
  *n = *p;
  for (int i = 0; i < 2; i++)
    if (p->sub[i]) n->sub[i] = pn_pigment_copy(p->sub[i]);
  return n;
}

void pn_pigment_transform(pn_pigment *p, const pn_xform *t) {
  pn_xform_then(&p->xform, t);
  p->has_xform = true;
  for (int i = 0; i < 2; i++)
    if (p->sub[i]) pn_pigment_transform(p->sub[i], t);
}

pn_texture *pn_texture_copy(const pn_texture *t) {
  pn_texture *n = pn_arena_alloc(sizeof *n);
  *n = *t;
  n->pigment = pn_pigment_copy(t->pigment);
  n->finish = pn_arena_alloc(sizeof *n->finish);
  *n->finish = *t->finish;
  return n;
}

void pn_texture_transform(pn_texture *t, const pn_xform *x) {
  pn_pigment_transform(t->pigment, x);
}

pn_texture *pn_texture_default(void) {
  static const double black[5] = {0, 0, 0, 0, 0};
  pn_loc none = {NULL, 0, 0};
  pn_texture *t = pn_arena_alloc(sizeof *t);
  t->pigment = solid(black, none);
  t->finish = pn_arena_alloc(sizeof *t->finish);
  pn_finish_default(t->finish);
  return t;
}

/* One entry of a checker: a colour or a pigment block. */
static pn_pigment *list_pigment(pn_eval *ev, pn_cursor *c, const double dflt[5], pn_loc loc) {
  pn_item it = pn_cursor_peek(c);
  double col[5];
  if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_PIGMENT) {
    pn_cursor_next(c);
    return pn_pigment_copy(it.val.ptr);
  }
  if (it.kind == PN_ITEM_VALUE && pn_value_to_color(&it.val, col)) {
    pn_cursor_next(c);
    return solid(col, it.loc);
  }
  if (it.kind == PN_ITEM_BLOCK && it.kw == PN_KW_PIGMENT) {
    pn_cursor_next(c);
    return pn_eval_pigment(ev, it.node, NULL);
  }
  return solid(dflt, loc);
}

pn_pigment *pn_eval_pigment(pn_eval *ev, const pn_ast *block, const pn_pigment *base) {
  static const double black[5] = {0}, blue[5] = {0, 0, 1, 0, 0}, green[5] = {0, 1, 0, 0, 0};
  pn_pigment *p = base ? pn_pigment_copy(base) : solid(black, block->loc);
  p->loc = block->loc;
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    pn_xform t;
    double col[5];
    if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_PIGMENT) {
      p = pn_pigment_copy(it.val.ptr);
    } else if (it.kind == PN_ITEM_VALUE && pn_value_to_color(&it.val, col)) {
      p = solid(col, it.loc);
    } else if (it.kind == PN_ITEM_WORD && it.kw == PN_KW_CHECKER) {
      pn_pigment *a = list_pigment(ev, &c, blue, it.loc);
      pn_pigment *b = list_pigment(ev, &c, green, it.loc);
      p->pattern = PN_PATTERN_CHECKER;
      p->sub[0] = a;
      p->sub[1] = b;
      p->has_xform = false;
      pn_xform_identity(&p->xform);
    } else if (pn_eval_transform_item(ev, &c, &it, &t)) {
      pn_pigment_transform(p, &t);
    } else if (it.kind == PN_ITEM_WORD || it.kind == PN_ITEM_BLOCK) {
      pn_eval_fail(ev, it.loc, "'%s' in a pigment is not supported by penumbra yet", pn_keyword_name(it.kw));
    } else {
      pn_eval_unexpected(ev, &it, "a pigment");
    }
  }
  pn_cursor_done(&c);
  return p;
}

static pn_rgb color_arg(pn_cursor *c, const char *what) {
  pn_item it = pn_cursor_peek(c);
  pn_value v = pn_cursor_value(c, what);
  double col[5];
  if (v.type == PN_V_FLOAT) return pn_rgb_make(v.v[0], v.v[0], v.v[0]);
  if (!pn_value_to_color(&v, col))
    pn_eval_fail(c->ev, it.loc, "expected %s (a float or colour), found a %s", what, pn_value_type_name(v.type));
  return pn_rgb_make(col[0], col[1], col[2]);
}

pn_finish *pn_eval_finish(pn_eval *ev, const pn_ast *block, const pn_finish *base) {
  pn_finish *f = pn_arena_alloc(sizeof *f);
  if (base) *f = *base; else pn_finish_default(f);
  f->loc = block->loc;
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_FINISH) {
      *f = *(pn_finish *)it.val.ptr;
      continue;
    }
    if (it.kind != PN_ITEM_WORD) pn_eval_unexpected(ev, &it, "a finish");
    switch (it.kw) {
    case PN_KW_AMBIENT: f->ambient = color_arg(&c, "an ambient value"); break;
    case PN_KW_EMISSION: f->emission = color_arg(&c, "an emission value"); break;
    case PN_KW_DIFFUSE: f->diffuse = pn_cursor_float(&c, "a diffuse value"); break;
    case PN_KW_BRILLIANCE: f->brilliance = pn_cursor_float(&c, "a brilliance value"); break;
    case PN_KW_PHONG: f->phong = pn_cursor_float(&c, "a phong value"); break;
    case PN_KW_PHONG_SIZE: f->phong_size = pn_cursor_float(&c, "a phong_size value"); break;
    case PN_KW_SPECULAR: f->specular = pn_cursor_float(&c, "a specular value"); break;
    case PN_KW_ROUGHNESS: {
      pn_item at = pn_cursor_peek(&c);
      f->roughness = pn_cursor_float(&c, "a roughness value");
      if (f->roughness <= 0) pn_eval_fail(ev, at.loc, "roughness must be greater than 0");
      break;
    }
    default:
      pn_eval_fail(ev, it.loc, "'%s' in a finish is not supported by penumbra yet", pn_keyword_name(it.kw));
    }
  }
  pn_cursor_done(&c);
  return f;
}

pn_texture *pn_eval_texture(pn_eval *ev, const pn_ast *block, const pn_texture *base) {
  pn_texture *t = pn_texture_copy(base ? base : ev->default_texture);
  t->loc = block->loc;
  pn_cursor c;
  pn_cursor_init(&c, ev, block->a);
  for (pn_item it = pn_cursor_next(&c); it.kind != PN_ITEM_END; it = pn_cursor_next(&c)) {
    pn_xform x;
    if (it.kind == PN_ITEM_VALUE && it.val.type == PN_V_TEXTURE) {
      t = pn_texture_copy(it.val.ptr);
    } else if (it.kind == PN_ITEM_BLOCK && it.kw == PN_KW_PIGMENT) {
      t->pigment = pn_eval_pigment(ev, it.node, t->pigment);
    } else if (it.kind == PN_ITEM_BLOCK && it.kw == PN_KW_FINISH) {
      t->finish = pn_eval_finish(ev, it.node, t->finish);
    } else if (pn_eval_transform_item(ev, &c, &it, &x)) {
      pn_texture_transform(t, &x);
    } else if (it.kind == PN_ITEM_BLOCK || it.kind == PN_ITEM_WORD) {
      pn_eval_fail(ev, it.loc, "'%s' in a texture is not supported by penumbra yet", pn_keyword_name(it.kw));
    } else {
      pn_eval_unexpected(ev, &it, "a texture");
    }
  }
  pn_cursor_done(&c);
  return t;
}
