/* shape_torus.c — the torus primitive: p[0] major radius R, p[1] minor radius r, in the x-z
 * plane about the y axis: (|P|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2).
 *
 * The ray is first clipped to the bounding sphere of radius R + r and its origin moved to the
 * entry point (small coefficients, no cancellation for distant rays); the quartic's real roots
 * are then isolated on that interval by recursion on derivatives: the roots of the derivative
 * split the interval into monotone pieces, each holding at most one root, found by safeguarded
 * Newton-bisection. That is exact up to rounding of the polynomial's value, so there are no
 * holes or speckles at grazing angles; `sturm` (PN_OBJ_STURM) takes the same, robust, path. */
#include <math.h>
#include "shape.h"

static double poly_eval(const double *c, int deg, double x) {
  double v = c[deg];
  for (int i = deg - 1; i >= 0; i--) v = v * x + c[i];
  return v;
}

/* The root of the polynomial in [a, b], where it is monotone and changes sign. */
static double poly_bracketed_root(const double *c, int deg, double a, double b, double fa) {
  double x = 0.5 * (a + b);
  for (int it = 0; it < 200; it++) {
    double fx = poly_eval(c, deg, x);
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (fa < 0.0)) { a = x; fa = fx; } else b = x;
    double d = 0.0;                                /* Newton's step, when it stays inside */
    for (int i = deg; i >= 1; i--) d = d * x + i * c[i];
    double nx = d != 0.0 ? x - fx / d : a - 1.0;
    if (!(nx > a && nx < b)) nx = 0.5 * (a + b);
    if (nx == x || b - a <= 4.0 * DBL_EPSILON * fmax(fabs(a), fabs(b))) return nx;
    x = nx;
  }
  return x;
}

/* The real roots of sum c[i] x^i (deg <= 4) in [a, b], ascending; returns how many. */
static int poly_roots(const double *c, int deg, double a, double b, double *out) {
  while (deg > 0 && c[deg] == 0.0) deg--;
  if (deg == 0) return 0;
  if (deg == 1) {
    double x = -c[0] / c[1];
    if (!(x >= a && x <= b)) return 0;
    out[0] = x;
    return 1;
  }
  double dc[4] = {0, 0, 0, 0}, pts[6];
  for (int i = 0; i < deg; i++) dc[i] = (i + 1) * c[i + 1];
  int nc = poly_roots(dc, deg - 1, a, b, pts + 1);
  pts[0] = a;
  pts[nc + 1] = b;
  int n = 0;
  double f0 = poly_eval(c, deg, a);
  for (int i = 0; i <= nc; i++) {
    double x0 = pts[i], x1 = pts[i + 1], f1 = poly_eval(c, deg, x1);
    if (f0 == 0.0) {
      if (n == 0 || out[n - 1] != x0) out[n++] = x0;
    } else if (f1 != 0.0 && (f0 < 0.0) != (f1 < 0.0)) {
      out[n++] = poly_bracketed_root(c, deg, x0, x1, f0);
    }
    f0 = f1;
  }
  if (f0 == 0.0 && (n == 0 || out[n - 1] != b)) out[n++] = b;
  return n;
}

static void torus_bounds(const pn_object *obj, pn_vec3 *lo, pn_vec3 *hi) {
  double R = fabs(obj->p[0]), r = fabs(obj->p[1]);
  *lo = pn_v3(-(R + r), -r, -(R + r));
  *hi = pn_v3(R + r, r, R + r);
}

static bool torus_intersect(const pn_object *obj, const void *data, const pn_ray *ray,
                            double tmin, double tmax, pn_hit *hit) {
  (void)data;
  double R = obj->p[0], r = obj->p[1];
  double len = pn_v3_len(ray->dir);
  if (!(len > 0.0)) return false;
  pn_vec3 u = pn_v3_scale(ray->dir, 1.0 / len);
  /* the bounding sphere's interval, in unit-length distances s = t len */
  double rb = fabs(R) + fabs(r), s0, s1;
  double b = pn_v3_dot(ray->org, u);
  pn_vec3 perp = pn_v3_madd(ray->org, u, -b);
  double disc = rb * rb - pn_v3_dot(perp, perp);
  if (disc < 0.0) return false;
  double h = sqrt(disc);
  s0 = fmax(-b - h, tmin * len);
  s1 = fmin(-b + h, tmax * len);
  if (!(s0 <= s1)) return false;
  pn_vec3 o = pn_ray_at(&(pn_ray){ray->org, u, 0.0}, s0);
  double e = pn_v3_dot(o, o) + R * R - r * r, f = pn_v3_dot(o, u), R4 = 4.0 * R * R;
  double c[5] = {
    e * e - R4 * (o.x * o.x + o.z * o.z),
    4.0 * e * f - 2.0 * R4 * (o.x * u.x + o.z * u.z),
    4.0 * f * f + 2.0 * e - R4 * (u.x * u.x + u.z * u.z),
    4.0 * f,
    1.0,
  };
  double roots[4];
  int n = poly_roots(c, 4, 0.0, s1 - s0, roots);
  for (int i = 0; i < n; i++) {
    double t = (s0 + roots[i]) / len;
    if (!(t > tmin && t < tmax)) continue;
    pn_vec3 p = pn_ray_at(ray, t);
    double q = sqrt(p.x * p.x + p.z * p.z);
    pn_vec3 ring = q > 0.0 ? pn_v3(p.x * R / q, 0.0, p.z * R / q) : pn_v3(0, 0, 0);
    pn_shape_set_hit(hit, obj, t, p, pn_v3_sub(p, ring));
    hit->err = PN_SHAPE_REL_ERR * 16.0 * (fabs(R) + fabs(r) + pn_v3_len(o));
    return true;
  }
  return false;
}

static bool torus_inside(const pn_object *obj, const void *data, pn_vec3 p) {
  (void)data;
  double R = obj->p[0], r = obj->p[1];
  double q = sqrt(p.x * p.x + p.z * p.z) - R;
  return q * q + p.y * p.y < r * r;
}

const pn_shape_ops pn_shape_torus_ops = {
  .name = "torus",
  .bounds = torus_bounds,
  .intersect = torus_intersect,
  .inside = torus_inside,
};
