/* drt-tool.c — small image helpers for scripts/bench-drt:
 *   drt-tool mean OUT.exr IN.exr...   the mean of images in linear light (POV-Ray's clock
 *                                     frames averaged into one motion-blurred image)
 *   drt-tool error REF IMG            one line: rmse relmse psnr nonfinite outliers, of IMG
 *                                     against REF (errorlog.h; EXR linear, PNG sRGB-decoded) */
#include <stdio.h>
#include <string.h>
#include "errorlog.h"
#include "image.h"

static int mean(int n, char **files, const char *out) {
  char err[1024];
  pn_image *acc = NULL;
  for (int i = 0; i < n; i++) {
    pn_image *img = pn_image_read(files[i], 0.0, err, sizeof err);
    if (!img) { fprintf(stderr, "drt-tool: %s\n", err); return 3; }
    if (!acc) acc = pn_image_new(img->width, img->height);
    if (!acc || acc->width != img->width || acc->height != img->height) {
      fprintf(stderr, "drt-tool: %s: size differs\n", files[i]);
      return 3;
    }
    for (size_t k = 0; k < (size_t)img->width * (size_t)img->height * 4; k++)
      acc->rgba[k] += img->rgba[k] / (float)n;
    pn_image_free(img);
  }
  if (!acc) return 1;
  pn_write_opts w = {PN_FORMAT_EXR, 8, true, 0.0, false};
  int rc = pn_image_write(acc, out, &w, err, sizeof err);
  if (rc != 0) fprintf(stderr, "drt-tool: %s\n", err);
  pn_image_free(acc);
  return rc ? 3 : 0;
}

static int error(const char *ref_path, const char *img_path) {
  char err[1024];
  pn_image *ref = pn_image_read(ref_path, 0.0, err, sizeof err);
  pn_image *img = ref ? pn_image_read(img_path, 0.0, err, sizeof err) : NULL;
  int rc = 0;
  pn_error_figures e;
  if (!img) {
    fprintf(stderr, "drt-tool: %s\n", err);
    rc = 3;
  } else if (pn_errorlog_measure(img, ref, &e) != 0) {
    fprintf(stderr, "drt-tool: sizes differ\n");
    rc = 1;
  } else {
    printf("%.9g %.9g %.4f %llu %llu\n", e.rmse, e.relmse, e.psnr,
           (unsigned long long)e.nonfinite, (unsigned long long)e.outliers);
  }
  if (img) pn_image_free(img);
  if (ref) pn_image_free(ref);
  return rc;
}

int main(int argc, char **argv) {
  if (argc >= 4 && strcmp(argv[1], "mean") == 0) return mean(argc - 3, argv + 3, argv[2]);
  if (argc == 4 && strcmp(argv[1], "error") == 0) return error(argv[2], argv[3]);
  fputs("usage: drt-tool mean OUT.exr IN.exr... | drt-tool error REF IMG\n", stderr);
  return 1;
}
