/* texture.c — pigment evaluation: solid colours and POV-Ray's 3-D checker. */
#include <math.h>
#include <string.h>
#include "texture.h"
#include "xform.h"

/* 0 or 1: the parity of the checker cell holding the pattern-space point p. */
static int checker_cell(pn_vec3 p) {
  double s = floor(p.x + PN_CHECKER_OFFSET) + floor(p.y + PN_CHECKER_OFFSET) +
             floor(p.z + PN_CHECKER_OFFSET);
  return fmod(fabs(s), 2.0) >= 1.0;   /* NaN (a point at infinity) falls to cell 0 */
}

pn_color5 pn_pigment_eval(const pn_pigment *pig, pn_vec3 world_point) {
  /* iterate down the checker tree instead of recursing */
  while (pig && pig->pattern == PN_PATTERN_CHECKER) {
    pn_vec3 p = pig->has_xform ? pn_xform_inv_point(&pig->xform, world_point) : world_point;
    pig = pig->sub[checker_cell(p)];
  }
  if (!pig) {
    pn_color5 black;
    memset(&black, 0, sizeof black);
    return black;
  }
  return pig->color;   /* SOLID: the colour, whatever the transform */
}
