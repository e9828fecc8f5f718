/* motion.h — evaluating a motion { } block at a time of the exposure.
 *
 * s is the fraction of the exposure, 0 at the shutter's opening and 1 at its closing (the ray's
 * `time`). At s the block's transformations are applied that far: translate v moves by s·v,
 * rotate v turns by s·v degrees (x, then y, then z), scale v scales by v^s per axis (a negative
 * or zero component blends linearly, 1 + s·(v-1), kept away from 0), matrix m is
 * (1-s)·I + s·m. Everything here is allocation-free and a pure function of its arguments.
 */
#ifndef PN_MOTION_H
#define PN_MOTION_H

#include <stdbool.h>
#include "scene.h"
#include "vec.h"
#include "xform.h"

/* true when m is NULL or moves nothing (no ops, or all of them identities). */
bool pn_motion_is_static(const pn_motion *m);

/* M(s): the block's own transformations at s, in the block's space (before `after`). */
void pn_motion_local(const pn_motion *m, double s, pn_xform *out);

/* W(s) = after ∘ M(s) ∘ after⁻¹: the world-space motion at s. A thing whose static world
 * transform is X (an object's xform, which is after ∘ … already) is at W(s) ∘ X at time s; a
 * world point p (a light's pos, the camera's location) is at W(s)(p). Textures that stay with
 * the object are evaluated at W(s)⁻¹(p). W(0) is the identity. NULL m: identity. */
void pn_motion_world(const pn_motion *m, double s, pn_xform *out);

/* Conservative world bounds of the box [lo, hi] (already in world space, i.e. under X) moved by
 * W(s) for every s in [0, 1]: the union of the moved box at 33 times, grown by the longest
 * step any corner makes between two of them (which bounds how far the path between those
 * times strays from its chord for these motions). */
void pn_motion_bounds(const pn_motion *m, pn_vec3 lo, pn_vec3 hi, pn_vec3 *out_lo,
                      pn_vec3 *out_hi);
#endif
