/* noise.c — a gradient lattice noise (improved-Perlin style quintic fade, 12 edge gradients)
 * with a fixed permutation, remapped to POV-Ray's 0..1 convention, and its fractal sums. */
#include <math.h>
#include "noise.h"

#define TABLE 256
/* Scales the signed noise so that its deviation over a plane matches POV-Ray 3.7's noise
 * (0.115 around 0.5, measured with bozo). */
#define NOISE_AMP 0.88

/* The permutation: a shuffle of 0..255 made once by a seeded LCG (noise_perm.inc), fixed in
 * the source so every run and thread sees the same lattice. */
static const unsigned char perm[TABLE] = {
#include "noise_perm.inc"
};

static inline int hash3(int x, int y, int z) {
  return perm[(perm[(perm[x & 255] + y) & 255] + z) & 255];
}

static inline double fade(double t) { return t * t * (3.0 - 2.0 * t); }

/* Dot of one of the 12 cube-edge gradients with (x, y, z). */
static inline double grad(int h, double x, double y, double z) {
  switch (h % 12) {
  case 0: return x + y;
  case 1: return -x + y;
  case 2: return x - y;
  case 3: return -x - y;
  case 4: return x + z;
  case 5: return -x + z;
  case 6: return x - z;
  case 7: return -x - z;
  case 8: return y + z;
  case 9: return -y + z;
  case 10: return y - z;
  default: return -y - z;
  }
}

static inline double lerp(double t, double a, double b) { return a + t * (b - a); }

/* Signed gradient noise, roughly -1..1, zero at lattice points. */
static double perlin(double x, double y, double z) {
  double fx = floor(x), fy = floor(y), fz = floor(z);
  int X = (int)fmod(fx, 256.0), Y = (int)fmod(fy, 256.0), Z = (int)fmod(fz, 256.0);
  if (X < 0) X += 256;
  if (Y < 0) Y += 256;
  if (Z < 0) Z += 256;
  x -= fx; y -= fy; z -= fz;
  double u = fade(x), v = fade(y), w = fade(z);
  double c000 = grad(hash3(X, Y, Z), x, y, z);
  double c100 = grad(hash3(X + 1, Y, Z), x - 1, y, z);
  double c010 = grad(hash3(X, Y + 1, Z), x, y - 1, z);
  double c110 = grad(hash3(X + 1, Y + 1, Z), x - 1, y - 1, z);
  double c001 = grad(hash3(X, Y, Z + 1), x, y, z - 1);
  double c101 = grad(hash3(X + 1, Y, Z + 1), x - 1, y, z - 1);
  double c011 = grad(hash3(X, Y + 1, Z + 1), x, y - 1, z - 1);
  double c111 = grad(hash3(X + 1, Y + 1, Z + 1), x - 1, y - 1, z - 1);
  return lerp(w, lerp(v, lerp(u, c000, c100), lerp(u, c010, c110)),
              lerp(v, lerp(u, c001, c101), lerp(u, c011, c111)));
}

double pn_noise_noise(pn_vec3 p) {
  if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z)) return 0.5;
  /* POV-Ray's noise spans about 0..1 with most values in 0.25..0.75 */
  double v = 0.5 + 0.5 * NOISE_AMP * perlin(p.x, p.y, p.z);
  return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

pn_vec3 pn_noise_dnoise(pn_vec3 p) {
  if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z)) return pn_v3(0, 0, 0);
  /* three samples at far-apart offsets: decorrelated components */
  double a = perlin(p.x, p.y, p.z);
  double b = perlin(p.x + 31.416, p.y - 47.853, p.z + 12.793);
  double c = perlin(p.x - 61.337, p.y + 19.171, p.z - 83.119);
  return pn_v3(a, b, c);
}

/* The noise the fractal sum adds up: POV-Ray 3.7's turbulence sees a noise of twice bozo's
 * deviation, clipped to 0..1 (measured through marble on a plane of constant x: one octave has
 * mean 0.50, deviation 0.24, range 0..1; six octaves mean 0.99, deviation 0.28). */
#define TURB_GAIN 2.05

double pn_noise_tnoise(pn_vec3 p) {
  double v = 0.5 + TURB_GAIN * (pn_noise_noise(p) - 0.5);
  return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

double pn_noise_turbulence(pn_vec3 p, int octaves, double omega, double lambda) {
  double sum = pn_noise_tnoise(p), o = 1.0, l = 1.0;
  for (int i = 1; i < octaves; i++) {
    o *= omega;
    l *= lambda;
    sum += o * pn_noise_tnoise(pn_v3_scale(p, l));
  }
  return sum;
}

pn_vec3 pn_noise_dturbulence(pn_vec3 p, int octaves, double omega, double lambda) {
  pn_vec3 sum = pn_noise_dnoise(p);
  double o = 1.0, l = 1.0;
  for (int i = 1; i < octaves; i++) {
    o *= omega;
    l *= lambda;
    sum = pn_v3_madd(sum, pn_noise_dnoise(pn_v3_scale(p, l)), o);
  }
  return sum;
}
