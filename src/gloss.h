/* gloss.h — glossy reflection and translucency (blur_reflect, blur_refract), the lecture's
 * definition made exact.
 *
 * About a unit direction R (the mirror or the refracted direction) with an orthonormal basis
 * (U, V, R), the perturbed directions are D(x, y) = normalize(R + x·U + y·V) for the points
 * (x, y) of the square [-a/2, a/2]² on the plane tangent to the unit sphere at R. Each is
 * weighted by the cosine lobe, cos∠(R, D) = 1 / sqrt(1 + x² + y²). The glossy colour is the
 * weighted mean  ∫∫ cos∠(R,D) L(D) dx dy / ∫∫ cos∠(R,D) dx dy  over the square.
 * It is sampled by importance: the point (x, y) is drawn with density proportional to the
 * weight (the marginal of x inverted by Newton's method on its closed-form CDF, y from its
 * conditional inverted exactly), so every sample has weight 1 and the mean of the samples
 * converges to the definition. A direction that ends up on the wrong side of the surface is
 * mirrored in the surface's tangent plane (which keeps the density: no darkening, no leak).
 * a = 0 is the mirror (or the clear refraction) exactly.
 */
#ifndef PN_GLOSS_H
#define PN_GLOSS_H

#include "vec.h"

/* The perturbed direction about unit dir for side a and sample values (u, v) in [0,1)²;
 * side is the unit normal of the side the ray must leave into (the viewer's side for
 * reflection, the far side for refraction). a <= 0 returns dir unchanged. */
pn_vec3 pn_gloss_dir(pn_vec3 dir, pn_vec3 side, double a, double u, double v);

/* The importance-sampled point (x, y) of the square of side a for (u, v) in [0,1)². */
void pn_gloss_square(double a, double u, double v, double *x, double *y);

/* ∫_0^x ∫_0^y (1 + s² + t²)^(-1/2) dt ds in closed form (odd in x and in y), for the tests. */
double pn_gloss_F(double x, double y);
#endif
