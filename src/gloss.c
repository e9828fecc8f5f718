/* gloss.c — importance-sampled glossy perturbation of reflected and refracted rays (see
 * gloss.h for the definition). */
#include <math.h>
#include "gloss.h"

#define NEWTON_STEPS 40

double pn_gloss_F(double x, double y) {
  return x * asinh(y / sqrt(1.0 + x * x)) + y * asinh(x / sqrt(1.0 + y * y)) -
         atan(x * y / sqrt(1.0 + x * x + y * y));
}

/* x in [-h, h] with F(x, h) = target (F increasing in x), by safeguarded Newton. */
static double invert_marginal(double h, double target) {
  double lo = -h, hi = h, x = target / fmax(asinh(h), 1e-300);
  if (!(x > lo && x < hi)) x = 0.0;
  for (int i = 0; i < NEWTON_STEPS; i++) {
    double g = pn_gloss_F(x, h) - target;
    if (g > 0.0) hi = x; else lo = x;
    double d = asinh(h / sqrt(1.0 + x * x));
    double nx = x - g / d;
    if (!(nx > lo && nx < hi)) nx = 0.5 * (lo + hi);
    if (fabs(nx - x) <= 1e-15 * fmax(1.0, fabs(x))) return nx;
    x = nx;
  }
  return x;
}

void pn_gloss_square(double a, double u, double v, double *x, double *y) {
  double h = 0.5 * a;
  if (!(h > 0.0)) {
    *x = *y = 0.0;
    return;
  }
  double total = pn_gloss_F(h, h);
  *x = invert_marginal(h, (2.0 * u - 1.0) * total);
  double c = sqrt(1.0 + *x * *x);
  *y = c * sinh((2.0 * v - 1.0) * asinh(h / c));
}

pn_vec3 pn_gloss_dir(pn_vec3 dir, pn_vec3 side, double a, double u, double v) {
  if (!(a > 0.0)) return dir;
  /* an orthonormal basis about dir (Duff et al. 2017) */
  double sg = dir.z >= 0.0 ? 1.0 : -1.0;
  double k = -1.0 / (sg + dir.z), b = dir.x * dir.y * k;
  pn_vec3 U = pn_v3(1.0 + sg * dir.x * dir.x * k, sg * b, -sg * dir.x);
  pn_vec3 V = pn_v3(b, sg + dir.y * dir.y * k, -dir.y);
  double x, y;
  pn_gloss_square(a, u, v, &x, &y);
  pn_vec3 d = pn_v3_norm(pn_v3_madd(pn_v3_madd(dir, U, x), V, y));
  double s = pn_v3_dot(d, side);
  if (s < 0.0) d = pn_v3_norm(pn_v3_madd(d, side, -2.0 * s));
  return d;
}
