/* camera.h — primary ray generation: POV-Ray 3.7's perspective camera. */
#ifndef PN_CAMERA_H
#define PN_CAMERA_H

#include "scene.h"
#include "vec.h"

/* A camera prepared for one image size. */
typedef struct pn_camera_rig {
  pn_vec3 location;    /* ray origin */
  pn_vec3 direction;   /* to the image centre */
  pn_vec3 right;       /* full image width */
  pn_vec3 up;          /* full image height */
  double inv_width;    /* 1 / image width in pixels */
  double inv_height;   /* 1 / image height in pixels */
} pn_camera_rig;

void pn_camera_setup(pn_camera_rig *rig, const pn_camera *cam, int width, int height);

/* The camera ray through film position (sx, sy), in pixels: continuous, origin at the top-left
 * corner of the image, +y down. Pixel (x, y) covers [x, x+1) x [y, y+1); POV-Ray without
 * anti-aliasing shoots its single ray through the pixel centre (x + 0.5, y + 0.5) (verified
 * against povray 3.7 with sharp edges placed 0.45 and 0.55 px into a pixel).
 * u = sx/width - 0.5, v = 0.5 - sy/height, direction = normalize(D + u R + v U).
 * The direction is unit length, so t along camera rays is a distance. */
pn_ray pn_camera_ray(const pn_camera_rig *rig, double sx, double sy, double time);
#endif
