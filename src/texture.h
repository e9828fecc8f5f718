/* texture.h — pigment evaluation: the colour of a pigment at a point. */
#ifndef PN_TEXTURE_H
#define PN_TEXTURE_H

#include "color.h"
#include "scene.h"
#include "vec.h"

/* POV-Ray's checker evaluates floor(coordinate + PN_CHECKER_OFFSET) per axis, so that surfaces
 * lying on integer coordinates (a plane at y = 0, a box face at x = 1) land on one cell
 * rather than flickering with rounding error. Measured against POV-Ray 3.7: the offset is
 * 1e-10 (a point at y = -1e-10 is in cell 0, y = -1.001e-10 in cell -1). */
#define PN_CHECKER_OFFSET 1e-10

/* The colour (r, g, b, filter, transmit) of pig at a world-space point.
 * A pigment with has_xform maps the world point to its pattern space with the inverse of its
 * xform. A CHECKER's sub-pigments are evaluated at the same world point with their own xform:
 * as in POV-Ray, transforming a pigment also transforms its sub-pigments (the evaluator's
 * pn_pigment_transform does this), so each sub-pigment's xform already holds the parent's.
 * sub[0] fills the cells where floor(x)+floor(y)+floor(z) is even, sub[1] the odd ones.
 * A missing pigment (NULL) is black. Pure function: no allocation, safe from any thread. */
pn_color5 pn_pigment_eval(const pn_pigment *pig, pn_vec3 world_point);
#endif
