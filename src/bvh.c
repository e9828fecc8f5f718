/* bvh.c — building (binned SAH into a binary tree, then collapsed to four children per node)
 * and traversing (SSE slab tests of four boxes, children visited near to far, a separate
 * any-hit path) the 4-wide BVH; plus its triangle-mesh specialisation. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "bvh.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#define N_BINS 16
#define MAX_SAH_DEPTH 48     /* deeper than this: split in halves (bounds the stack) */
#define STACK_SIZE 256       /* >= 3 * depth + 1 */
#define ROBUST_FAR 1.0000005f  /* slab exits grow by a few float ulps (Ize 2013) */

/* min and max as single instructions (fminf/fmaxf are library calls for their NaN rules) */
static inline float minf(float a, float b) { return a < b ? a : b; }
static inline float maxf(float a, float b) { return a > b ? a : b; }

/* ---- building */

typedef struct rec {          /* a primitive while building */
  float lo[3], hi[3];         /* box (rounded outwards) */
  uint32_t id;                /* primitive index */
} rec;

typedef struct bnode {        /* binary node */
  float lo[3], hi[3];
  uint32_t a, b;              /* inner: children; leaf: first, count | PN_BVH_LEAF */
} bnode;

typedef struct range {        /* a run of records and its bounds */
  size_t first, count;
  float lo[3], hi[3], clo[3], chi[3];   /* box; bounds of the centroids (lo + hi) */
} range;

typedef struct builder {
  rec *r;
  bnode *nodes;
  size_t n_nodes;
  int max_leaf;
} builder;

typedef struct bin {
  float lo[3], hi[3], clo[3], chi[3];
  size_t n;
} bin;

static void bin_clear(bin *b) {
  for (int a = 0; a < 3; a++) {
    b->lo[a] = b->clo[a] = INFINITY;
    b->hi[a] = b->chi[a] = -INFINITY;
  }
  b->n = 0;
}

static void bin_add_rec(bin *b, const rec *r) {
  for (int a = 0; a < 3; a++) {
    float c = r->lo[a] + r->hi[a];
    b->lo[a] = minf(b->lo[a], r->lo[a]);
    b->hi[a] = maxf(b->hi[a], r->hi[a]);
    b->clo[a] = minf(b->clo[a], c);
    b->chi[a] = maxf(b->chi[a], c);
  }
  b->n++;
}

static float half_area(const float lo[3], const float hi[3]) {
  float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  if (!(dx >= 0 && dy >= 0 && dz >= 0)) return 0.0f;
  return dx * dy + dy * dz + dz * dx;
}

static void range_from_bin(range *g, size_t first, const bin *b) {
  g->first = first;
  g->count = b->n;
  memcpy(g->lo, b->lo, sizeof g->lo);
  memcpy(g->hi, b->hi, sizeof g->hi);
  memcpy(g->clo, b->clo, sizeof g->clo);
  memcpy(g->chi, b->chi, sizeof g->chi);
}

/* Bounds of a run of records, recomputed. */
static void range_bounds(const builder *bd, range *g, size_t first, size_t count) {
  bin b;
  bin_clear(&b);
  for (size_t i = 0; i < count; i++) bin_add_rec(&b, &bd->r[first + i]);
  range_from_bin(g, first, &b);
}

static int bin_of(float c, float cmin, float scale, int nb) {
  int k = (int)((c - cmin) * scale);
  return k < 0 ? 0 : k >= nb ? nb - 1 : k;
}

/* The best SAH split of g: axis, first bin of the right side, the bin scale, and its cost
 * (sum of area x count over both sides); false when no axis has any centroid extent. */
static bool best_split(const builder *bd, const range *g, int *axis, int *split, float *scale_out,
                       float *cost) {
  int nb = g->count < N_BINS ? (int)g->count : N_BINS;
  float blo[3][N_BINS][3], bhi[3][N_BINS][3];
  uint32_t bn[3][N_BINS];
  float scale[3];
  /* only along the widest centroid extent: a third of the work, nearly the same trees */
  int wide = 0;
  for (int a = 1; a < 3; a++)
    if (g->chi[a] - g->clo[a] > g->chi[wide] - g->clo[wide]) wide = a;
  for (int a = 0; a < 3; a++) {
    float ext = g->chi[a] - g->clo[a];
    scale[a] = ext > 0.0f && a == wide ? (float)nb * (1.0f - 1e-6f) / ext : 0.0f;
    for (int k = 0; k < nb; k++) {
      bn[a][k] = 0;
      for (int c = 0; c < 3; c++) { blo[a][k][c] = INFINITY; bhi[a][k][c] = -INFINITY; }
    }
  }
  for (size_t i = 0; i < g->count; i++) {
    const rec *r = &bd->r[g->first + i];
    for (int a = 0; a < 3; a++) {
      if (scale[a] == 0.0f) continue;
      int k = bin_of(r->lo[a] + r->hi[a], g->clo[a], scale[a], nb);
      bn[a][k]++;
      for (int c = 0; c < 3; c++) {
        blo[a][k][c] = minf(blo[a][k][c], r->lo[c]);
        bhi[a][k][c] = maxf(bhi[a][k][c], r->hi[c]);
      }
    }
  }
  bool found = false;
  *cost = INFINITY;
  for (int a = 0; a < 3; a++) {
    if (scale[a] == 0.0f) continue;
    float rc[N_BINS], lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY,
                                                                        -INFINITY};
    uint32_t n = 0;
    for (int k = nb - 1; k >= 1; k--) {   /* right sides: bins k..nb-1 */
      n += bn[a][k];
      for (int c = 0; c < 3; c++) { lo[c] = minf(lo[c], blo[a][k][c]); hi[c] = maxf(hi[c], bhi[a][k][c]); }
      rc[k] = n ? half_area(lo, hi) * (float)n : -1.0f;
    }
    for (int c = 0; c < 3; c++) { lo[c] = INFINITY; hi[c] = -INFINITY; }
    n = 0;
    for (int k = 1; k < nb; k++) {       /* left sides: bins 0..k-1 */
      n += bn[a][k - 1];
      for (int c = 0; c < 3; c++) {
        lo[c] = minf(lo[c], blo[a][k - 1][c]);
        hi[c] = maxf(hi[c], bhi[a][k - 1][c]);
      }
      if (n == 0 || rc[k] < 0.0f) continue;
      float c = half_area(lo, hi) * (float)n + rc[k];
      if (c < *cost) { *cost = c; *axis = a; *split = k; *scale_out = scale[a]; found = true; }
    }
  }
  return found;
}

static uint32_t new_leaf(builder *bd, const range *g) {
  uint32_t i = (uint32_t)bd->n_nodes++;
  bnode *n = &bd->nodes[i];
  memcpy(n->lo, g->lo, sizeof n->lo);
  memcpy(n->hi, g->hi, sizeof n->hi);
  n->a = (uint32_t)g->first;
  n->b = (uint32_t)g->count | PN_BVH_LEAF;
  return i;
}

static uint32_t build_rec(builder *bd, const range *g, int depth) {
  if (g->count <= 1) return new_leaf(bd, g);
  int axis = 0, split = 0;
  float cost = INFINITY, scale = 0.0f;
  static const float trav = 2.0f;   /* cost of a node visit, in triangle tests */
  bool ok = depth < MAX_SAH_DEPTH && best_split(bd, g, &axis, &split, &scale, &cost);
  float area = half_area(g->lo, g->hi);
  if (g->count <= (size_t)bd->max_leaf &&
      (!ok || area <= 0.0f || (float)g->count <= trav + cost / area))
    return new_leaf(bd, g);
  range lg, rg;
  size_t nl = 0;
  if (ok) {   /* partition, gathering both sides' bounds on the way */
    int nb = g->count < N_BINS ? (int)g->count : N_BINS;
    bin L, R;
    bin_clear(&L);
    bin_clear(&R);
    size_t i = g->first, j = g->first + g->count;
    while (i < j) {
      rec *r = &bd->r[i];
      if (bin_of(r->lo[axis] + r->hi[axis], g->clo[axis], scale, nb) < split) {
        bin_add_rec(&L, r);
        i++;
        continue;
      }
      bin_add_rec(&R, r);
      rec t = bd->r[--j];
      bd->r[j] = *r;
      *r = t;
    }
    nl = i - g->first;
    range_from_bin(&lg, g->first, &L);
    range_from_bin(&rg, i, &R);
  }
  if (nl == 0 || nl == g->count) {   /* no usable split: halves, in record order */
    nl = g->count / 2;
    range_bounds(bd, &lg, g->first, nl);
    range_bounds(bd, &rg, g->first + nl, g->count - nl);
  }
  uint32_t me = (uint32_t)bd->n_nodes++;
  uint32_t a = build_rec(bd, &lg, depth + 1);
  uint32_t b = build_rec(bd, &rg, depth + 1);
  bnode *n = &bd->nodes[me];
  memcpy(n->lo, g->lo, sizeof n->lo);
  memcpy(n->hi, g->hi, sizeof n->hi);
  n->a = a;
  n->b = b;
  return me;
}

static bool bnode_leaf(const bnode *n) { return (n->b & PN_BVH_LEAF) != 0; }

/* Emit the 4-wide node for binary inner node bi; returns its index. */
static uint32_t collapse(const builder *bd, pn_bvh *out, uint32_t bi) {
  uint32_t me = (uint32_t)out->n_nodes++;
  uint32_t kids[4] = {bd->nodes[bi].a, bd->nodes[bi].b, 0, 0};
  int nk = 2;
  while (nk < 4) {   /* open the inner child with the largest area */
    int pick = -1;
    float best = -1.0f;
    for (int k = 0; k < nk; k++) {
      const bnode *c = &bd->nodes[kids[k]];
      if (bnode_leaf(c)) continue;
      float a = half_area(c->lo, c->hi);
      if (a > best) { best = a; pick = k; }
    }
    if (pick < 0) break;
    uint32_t opened = kids[pick];
    kids[pick] = bd->nodes[opened].a;
    kids[nk++] = bd->nodes[opened].b;
  }
  for (int k = 0; k < 4; k++) {
    pn_bvh_node *n = &out->nodes[me];
    if (k >= nk) {
      for (int a = 0; a < 3; a++) { n->b[a][k] = INFINITY; n->b[a + 3][k] = -INFINITY; }
      n->child[k] = PN_BVH_EMPTY;
      continue;
    }
    const bnode *c = &bd->nodes[kids[k]];
    for (int a = 0; a < 3; a++) { n->b[a][k] = c->lo[a]; n->b[a + 3][k] = c->hi[a]; }
    if (bnode_leaf(c)) {
      n->child[k] = PN_BVH_LEAF | (c->a << 3) | ((c->b & ~PN_BVH_LEAF) - 1);
    } else {
      uint32_t sub = collapse(bd, out, kids[k]);
      out->nodes[me].child[k] = sub;
    }
  }
  return me;
}

/* Round a double box outwards to floats, padded against the float slab test's rounding. */
static void round_box(rec *r, const double *box) {
  double m = 0.0;
  for (int a = 0; a < 6; a++) m = fmax(m, fabs(box[a]));
  double pad = 1e-6 * m + FLT_MIN;
  for (int a = 0; a < 3; a++) {
    float lo = (float)(box[a] - pad), hi = (float)(box[a + 3] + pad);
    r->lo[a] = (double)lo > box[a] - pad ? nextafterf(lo, -INFINITY) : lo;
    r->hi[a] = (double)hi < box[a + 3] + pad ? nextafterf(hi, INFINITY) : hi;
  }
}

int pn_bvh_build(pn_bvh *bvh, const double *box, size_t n, int max_leaf) {
  memset(bvh, 0, sizeof *bvh);
  bvh->root = PN_BVH_EMPTY;
  for (int a = 0; a < 3; a++) { bvh->lo[a] = INFINITY; bvh->hi[a] = -INFINITY; }
  if (n == 0) return 0;
  if (n >= (1u << 28)) return -1;
  if (max_leaf < 1) max_leaf = 1;
  if (max_leaf > PN_BVH_MAX_LEAF) max_leaf = PN_BVH_MAX_LEAF;
  builder bd = {malloc(n * sizeof(rec)), malloc(2 * n * sizeof(bnode)), 0, max_leaf};
  bvh->prims = malloc(n * sizeof *bvh->prims);
  if (!bd.r || !bd.nodes || !bvh->prims) goto fail;
  for (size_t i = 0; i < n; i++) {
    round_box(&bd.r[i], box + 6 * i);
    bd.r[i].id = (uint32_t)i;
    for (int a = 0; a < 3; a++) {
      bvh->lo[a] = fmin(bvh->lo[a], box[6 * i + a]);
      bvh->hi[a] = fmax(bvh->hi[a], box[6 * i + 3 + a]);
    }
  }
  range root;
  range_bounds(&bd, &root, 0, n);
  uint32_t top = build_rec(&bd, &root, 0);
  for (size_t i = 0; i < n; i++) bvh->prims[i] = bd.r[i].id;
  bvh->n_prims = n;
  if (bnode_leaf(&bd.nodes[top])) {
    bvh->root = PN_BVH_LEAF | ((uint32_t)(bd.nodes[top].b & ~PN_BVH_LEAF) - 1);
  } else {
    size_t inner = 0;
    for (size_t i = 0; i < bd.n_nodes; i++) inner += !bnode_leaf(&bd.nodes[i]);
    size_t bytes = (inner * sizeof(pn_bvh_node) + 63) / 64 * 64;
    bvh->nodes = aligned_alloc(64, bytes);
    if (!bvh->nodes) goto fail;
    bvh->root = collapse(&bd, bvh, top);
  }
  free(bd.r);
  free(bd.nodes);
  return 0;
fail:
  free(bd.r);
  free(bd.nodes);
  pn_bvh_free(bvh);
  return -1;
}

void pn_bvh_free(pn_bvh *bvh) {
  free(bvh->nodes);
  free(bvh->prims);
  bvh->nodes = NULL;
  bvh->prims = NULL;
  bvh->n_nodes = bvh->n_prims = 0;
  bvh->root = PN_BVH_EMPTY;
}

size_t pn_bvh_bytes(const pn_bvh *bvh) {
  return bvh->n_nodes * sizeof(pn_bvh_node) + (bvh->prims ? bvh->n_prims * sizeof(uint32_t) : 0);
}

/* ---- traversal */

void pn_bvh_ray_init(pn_bvh_ray *r, const pn_ray *ray) {
  r->ray = *ray;
  const double d[3] = {ray->dir.x, ray->dir.y, ray->dir.z}, o[3] = {ray->org.x, ray->org.y,
                                                                      ray->org.z};
  for (int a = 0; a < 3; a++) {
    float df = (float)d[a];
    if (fabsf(df) < 1e-30f) df = copysignf(1e-30f, (float)d[a]);   /* no 0 * inf */
    r->inv[a] = 1.0f / df;
    r->org[a] = (float)o[a];
    r->near[a] = df >= 0.0f ? a : a + 3;
    r->far[a] = df >= 0.0f ? a + 3 : a;
  }
  r->inv[3] = r->org[3] = 0.0f;
}

/* Slab test of a node's four boxes against (tmin, tmax): a bit mask of the hit children, and
 * their entry distances. */
static inline int node_test(const pn_bvh_node *n, const pn_bvh_ray *r, float tmin, float tmax,
                            float tnear[4]) {
#if defined(__SSE2__)
  __m128 ox = _mm_set1_ps(r->org[0]), oy = _mm_set1_ps(r->org[1]), oz = _mm_set1_ps(r->org[2]);
  __m128 ix = _mm_set1_ps(r->inv[0]), iy = _mm_set1_ps(r->inv[1]), iz = _mm_set1_ps(r->inv[2]);
  __m128 t0 = _mm_max_ps(
      _mm_max_ps(_mm_mul_ps(_mm_sub_ps(_mm_load_ps(n->b[r->near[0]]), ox), ix),
                 _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n->b[r->near[1]]), oy), iy)),
      _mm_max_ps(_mm_mul_ps(_mm_sub_ps(_mm_load_ps(n->b[r->near[2]]), oz), iz),
                 _mm_set1_ps(tmin)));
  __m128 t1 = _mm_min_ps(
      _mm_min_ps(_mm_mul_ps(_mm_sub_ps(_mm_load_ps(n->b[r->far[0]]), ox), ix),
                 _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n->b[r->far[1]]), oy), iy)),
      _mm_min_ps(_mm_mul_ps(_mm_sub_ps(_mm_load_ps(n->b[r->far[2]]), oz), iz),
                 _mm_set1_ps(tmax)));
  t1 = _mm_mul_ps(t1, _mm_set1_ps(ROBUST_FAR));
  _mm_storeu_ps(tnear, t0);
  return _mm_movemask_ps(_mm_cmple_ps(t0, t1));
#else
  int mask = 0;
  for (int k = 0; k < 4; k++) {
    float t0 = tmin, t1 = tmax;
    for (int a = 0; a < 3; a++) {
      t0 = fmaxf(t0, (n->b[r->near[a]][k] - r->org[a]) * r->inv[a]);
      t1 = fminf(t1, (n->b[r->far[a]][k] - r->org[a]) * r->inv[a]);
    }
    tnear[k] = t0;
    if (t0 <= t1 * ROBUST_FAR) mask |= 1 << k;
  }
  return mask;
#endif
}

/* float bounds of a double interval, conservative */
static inline float f_down(double x) {
  float f = (float)x;
  return (double)f > x ? nextafterf(f, -INFINITY) : f;
}
static inline float f_up(double x) {
  float f = (float)x;
  return (double)f < x ? nextafterf(f, INFINITY) : f;
}

typedef struct stack_entry {
  uint32_t code;
  float tnear;
} stack_entry;

/* Nearest-hit traversal, generic in the leaf test (inlined into its two users). */
static inline bool traverse_nearest(const pn_bvh_node *nodes, uint32_t root,
                                    const pn_bvh_ray *r, double tmin, double *tmax,
                                    bool (*leaf)(void *, uint32_t, uint32_t, const pn_bvh_ray *,
                                                 double, double *),
                                    void *ctx) {
  stack_entry stack[STACK_SIZE];
  int sp = 0;
  bool found = false;
  float ftmin = f_down(tmin);
  stack[sp++] = (stack_entry){root, ftmin};
  while (sp > 0) {
    stack_entry e = stack[--sp];
    if ((double)e.tnear > *tmax) continue;
    uint32_t code = e.code;
    while (!(code & PN_BVH_LEAF)) {
      float tn[4];
      int mask = node_test(&nodes[code], r, ftmin, f_up(*tmax), tn);
      const uint32_t *ch = nodes[code].child;
      if (mask == 0) { code = PN_BVH_EMPTY; break; }
      /* the hit children, sorted by entry distance (insertion sort of up to four) */
      stack_entry hit[4];
      int nh = 0;
      for (int k = 0; k < 4; k++) {
        if (!(mask & (1 << k))) continue;
        stack_entry x = {ch[k], tn[k]};
        int j = nh++;
        while (j > 0 && hit[j - 1].tnear > x.tnear) { hit[j] = hit[j - 1]; j--; }
        hit[j] = x;
      }
      for (int k = nh - 1; k >= 1; k--) stack[sp++] = hit[k];
      code = hit[0].code;
    }
    if (code == PN_BVH_EMPTY) continue;
    uint32_t first = (code & ~PN_BVH_LEAF) >> 3, count = (code & 7) + 1;
    if (leaf(ctx, first, count, r, tmin, tmax)) found = true;
  }
  return found;
}

static inline bool traverse_any(const pn_bvh_node *nodes, uint32_t root, const pn_bvh_ray *r,
                                double tmin, double tmax,
                                bool (*leaf)(void *, uint32_t, uint32_t, const pn_bvh_ray *,
                                             double, double *),
                                void *ctx) {
  uint32_t stack[STACK_SIZE];
  int sp = 0;
  float ftmin = f_down(tmin), ftmax = f_up(tmax);
  stack[sp++] = root;
  while (sp > 0) {
    uint32_t code = stack[--sp];
    if (code & PN_BVH_LEAF) {
      if (code == PN_BVH_EMPTY) continue;
      uint32_t first = (code & ~PN_BVH_LEAF) >> 3, count = (code & 7) + 1;
      double tm = tmax;
      if (leaf(ctx, first, count, r, tmin, &tm)) return true;
      continue;
    }
    float tn[4];
    int mask = node_test(&nodes[code], r, ftmin, ftmax, tn);
    const uint32_t *ch = nodes[code].child;
    for (int k = 3; k >= 0; k--)
      if (mask & (1 << k)) stack[sp++] = ch[k];
  }
  return false;
}

/* The generic leaf: each primitive through the user's callback. */
typedef struct generic_ctx {
  const pn_bvh *bvh;
  pn_bvh_leaf_fn fn;
  void *ctx;
  bool any;
} generic_ctx;

static bool generic_leaf(void *c, uint32_t first, uint32_t count, const pn_bvh_ray *r,
                         double tmin, double *tmax) {
  generic_ctx *g = c;
  bool found = false;
  for (uint32_t i = first; i < first + count; i++) {
    if (g->fn(g->ctx, g->bvh->prims[i], r, tmin, tmax)) {
      if (g->any) return true;
      found = true;
    }
  }
  return found;
}

bool pn_bvh_nearest(const pn_bvh *bvh, const pn_bvh_ray *r, double tmin, double *tmax,
                    pn_bvh_leaf_fn leaf, void *ctx) {
  if (bvh->root == PN_BVH_EMPTY) return false;
  generic_ctx g = {bvh, leaf, ctx, false};
  return traverse_nearest(bvh->nodes, bvh->root, r, tmin, tmax, generic_leaf, &g);
}

bool pn_bvh_any(const pn_bvh *bvh, const pn_bvh_ray *r, double tmin, double tmax,
                pn_bvh_leaf_fn leaf, void *ctx) {
  if (bvh->root == PN_BVH_EMPTY) return false;
  generic_ctx g = {bvh, leaf, ctx, true};
  return traverse_any(bvh->nodes, bvh->root, r, tmin, tmax, generic_leaf, &g);
}

/* ---- triangle meshes */

int pn_bvh_mesh_build(pn_bvh_mesh *m, const pn_vec3 *vert, const int *idx, size_t n) {
  memset(m, 0, sizeof *m);
  double *box = calloc((n ? n : 1) * 6, sizeof *box);
  if (!box) return -1;
  for (size_t f = 0; f < n; f++) {
    double *b = box + 6 * f;
    for (int a = 0; a < 3; a++) { b[a] = INFINITY; b[a + 3] = -INFINITY; }
    for (int k = 0; k < 3; k++) {
      pn_vec3 p = vert[idx ? idx[3 * f + k] : (int)(3 * f + k)];
      const double c[3] = {(float)p.x, (float)p.y, (float)p.z};   /* as stored */
      for (int a = 0; a < 3; a++) { b[a] = fmin(b[a], c[a]); b[a + 3] = fmax(b[a + 3], c[a]); }
    }
  }
  int err = pn_bvh_build(&m->bvh, box, n, 4);
  free(box);
  if (err) return -1;
  m->tris = malloc((n ? n : 1) * sizeof *m->tris);
  if (!m->tris) { pn_bvh_mesh_free(m); return -1; }
  for (size_t i = 0; i < n; i++) {
    uint32_t f = m->bvh.prims[i];
    for (int k = 0; k < 3; k++) {
      pn_vec3 p = vert[idx ? idx[3 * f + k] : (int)(3 * f + k)];
      m->tris[i].v[k][0] = (float)p.x;
      m->tris[i].v[k][1] = (float)p.y;
      m->tris[i].v[k][2] = (float)p.z;
    }
    m->tris[i].face = f;
  }
  free(m->bvh.prims);   /* the face index lives in the triangle */
  m->bvh.prims = NULL;
  return 0;
}

void pn_bvh_mesh_free(pn_bvh_mesh *m) {
  pn_bvh_free(&m->bvh);
  free(m->tris);
  m->tris = NULL;
}

size_t pn_bvh_mesh_bytes(const pn_bvh_mesh *m) {
  return pn_bvh_bytes(&m->bvh) + m->bvh.n_prims * sizeof(pn_bvh_tri);
}

/* Möller-Trumbore in double on a float triangle. */
static inline bool tri_test(const pn_bvh_tri *tr, const pn_ray *ray, double tmin, double tmax,
                            double *t, double *u, double *v) {
  double ax = tr->v[0][0], ay = tr->v[0][1], az = tr->v[0][2];
  double e1x = tr->v[1][0] - ax, e1y = tr->v[1][1] - ay, e1z = tr->v[1][2] - az;
  double e2x = tr->v[2][0] - ax, e2y = tr->v[2][1] - ay, e2z = tr->v[2][2] - az;
  double dx = ray->dir.x, dy = ray->dir.y, dz = ray->dir.z;
  double px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
  double det = e1x * px + e1y * py + e1z * pz;
  if (det == 0.0) return false;
  double inv = 1.0 / det;
  double tx = ray->org.x - ax, ty = ray->org.y - ay, tz = ray->org.z - az;
  double uu = (tx * px + ty * py + tz * pz) * inv;
  if (uu < 0.0 || uu > 1.0) return false;
  double qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
  double vv = (dx * qx + dy * qy + dz * qz) * inv;
  if (vv < 0.0 || uu + vv > 1.0) return false;
  double tt = (e2x * qx + e2y * qy + e2z * qz) * inv;
  if (!(tt > tmin && tt < tmax)) return false;
  *t = tt;
  *u = uu;
  *v = vv;
  return true;
}

typedef struct mesh_ctx {
  const pn_bvh_mesh *m;
  pn_bvh_tri_hit *hit;
} mesh_ctx;

static bool mesh_leaf(void *c, uint32_t first, uint32_t count, const pn_bvh_ray *r, double tmin,
                      double *tmax) {
  mesh_ctx *mc = c;
  bool found = false;
  for (uint32_t i = first; i < first + count; i++) {
    double t, u, v;
    if (tri_test(&mc->m->tris[i], &r->ray, tmin, *tmax, &t, &u, &v)) {
      *tmax = t;
      found = true;
      if (!mc->hit) return true;
      mc->hit->t = t;
      mc->hit->u = u;
      mc->hit->v = v;
      mc->hit->tri = i;
      mc->hit->face = mc->m->tris[i].face;
    }
  }
  return found;
}

bool pn_bvh_mesh_nearest(const pn_bvh_mesh *m, const pn_bvh_ray *r, double tmin, double tmax,
                         pn_bvh_tri_hit *hit) {
  if (m->bvh.root == PN_BVH_EMPTY) return false;
  mesh_ctx c = {m, hit};
  return traverse_nearest(m->bvh.nodes, m->bvh.root, r, tmin, &tmax, mesh_leaf, &c);
}

bool pn_bvh_mesh_any(const pn_bvh_mesh *m, const pn_bvh_ray *r, double tmin, double tmax) {
  if (m->bvh.root == PN_BVH_EMPTY) return false;
  mesh_ctx c = {m, NULL};
  return traverse_any(m->bvh.nodes, m->bvh.root, r, tmin, tmax, mesh_leaf, &c);
}
