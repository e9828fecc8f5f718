/* gloss.c — importance-sampled glossy perturbation of reflected and refracted rays (see
 * gloss.h for the definition). */
#include <math.h>
#include <stdbool.h>
#include "gloss.h"

#define NEWTON_STEPS 40

double pn_gloss_F(double x, double y) {
  return x * asinh(y / sqrt(1.0 + x * x)) + y * asinh(x / sqrt(1.0 + y * y)) -
         atan(x * y / sqrt(1.0 + x * x + y * y));
}

/* F(x, h) and its derivative ∂F/∂x = asinh(h / √(1 + x²)), which is F's first term's factor:
 * the same expressions as pn_gloss_F, so the value is the same to the bit; sh = √(1 + h²). */
static double marginal(double x, double h, double sh, double *dfdx) {
  double a1 = asinh(h / sqrt(1.0 + x * x));
  *dfdx = a1;
  return x * a1 + h * asinh(x / sh) - atan(x * h / sqrt(1.0 + x * x + h * h));
}

/* x in [-h, h] with F(x, h) = target (F increasing in x), by safeguarded Newton; ash =
 * asinh(h). The start: F(x, h) ≈ asinh(h) asinh(x), since ∂F/∂x ≈ asinh(h) / √(1 + x²) for
 * small h. A Newton step s leaves an error of about M s², M = max|F''| / (2 min F') ≤ 1.5 for
 * any h (≈ h/2 for small h), so after a Newton step under 1e-8 h the error is below 2e-16 h
 * and no evaluation is spent to confirm it. Evaluations of F per inversion: 1.9 at blur 0.2,
 * 2.8 at 2, 5.2 at 50 (3.2, 7.3, 14 when a step under 1e-15 was required and confirmed).
 * An exact root (g = 0) ends it: it used to fail the bracket test and be bisected away. */
static double invert_marginal(double h, double ash, double target) {
  double lo = -h, hi = h, x = sinh(target / fmax(ash, 1e-300)), sh = sqrt(1.0 + h * h);
  if (!(x > lo && x < hi)) x = 0.0;
  for (int i = 0; i < NEWTON_STEPS; i++) {
    double d, g = marginal(x, h, sh, &d) - target;
    if (g == 0.0) return x;
    if (g > 0.0) hi = x; else lo = x;
    double nx = x - g / d;
    bool newton = nx > lo && nx < hi;
    if (!newton) nx = 0.5 * (lo + hi);   /* outside the bracket: bisect */
    if (newton ? fabs(nx - x) <= 1e-8 * h : hi - lo <= 1e-15 * h) return nx;
    x = nx;
  }
  return x;
}

/* The constants of the last side sampled on this thread (a scene has few blur values, and
 * each costs four transcendental functions): half side, F(h, h), asinh(h). */
static _Thread_local struct { double h, total, ash; } lobe = {-1.0, 0.0, 0.0};

void pn_gloss_square(double a, double u, double v, double *x, double *y) {
  double h = 0.5 * a;
  if (!(h > 0.0)) {
    *x = *y = 0.0;
    return;
  }
  if (lobe.h != h) {
    lobe.h = h;
    lobe.total = pn_gloss_F(h, h);
    lobe.ash = asinh(h);
  }
  *x = invert_marginal(h, lobe.ash, (2.0 * u - 1.0) * lobe.total);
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
