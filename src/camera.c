/* camera.c — primary ray generation for the perspective camera. */
#include "camera.h"

void pn_camera_setup(pn_camera_rig *rig, const pn_camera *cam, int width, int height) {
  rig->location = cam->location;
  rig->direction = cam->direction;
  rig->right = cam->right;
  rig->up = cam->up;
  rig->inv_width = width > 0 ? 1.0 / width : 0.0;
  rig->inv_height = height > 0 ? 1.0 / height : 0.0;
}

pn_ray pn_camera_ray(const pn_camera_rig *rig, double sx, double sy, double time) {
  double u = sx * rig->inv_width - 0.5;
  double v = 0.5 - sy * rig->inv_height;
  pn_vec3 d = pn_v3_madd(pn_v3_madd(rig->direction, rig->right, u), rig->up, v);
  pn_ray ray = {rig->location, pn_v3_norm(d), time};
  return ray;
}
