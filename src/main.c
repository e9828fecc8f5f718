/* main.c — the penumbra program: options → scene → render → image file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "arena.h"
#include "ast.h"
#include "config.h"
#include "crosscheck.h"
#include "diag.h"
#include "eval.h"
#include "image.h"
#include "options.h"
#include "render.h"
#include "scene.h"
#include "shade.h"
#include "source.h"

enum { EXIT_USAGE = 1, EXIT_SCENE = 2, EXIT_IO = 3 };

/* POV-Ray 3.7's output transfer: with assumed_gamma G the working values are taken as encoded
 * with gamma G, so linear light is v^G; PNG/PPM get the sRGB curve, EXR linear light. Scenes
 * older than #version 3.7 without assumed_gamma get no gamma handling, as in POV-Ray 3.6. */
static void output_transfer(const pn_scene *scene, pn_image *img, pn_write_opts *w) {
  double g = scene->globals.assumed_gamma;
  if (g == 0.0 && scene->version < 3.7) {
    w->gamma = 1.0;
    return;
  }
  if (g == 0.0) g = 1.0;
  w->gamma = 0.0;
  if (g == 1.0) return;
  size_t n = (size_t)img->width * (size_t)img->height;
  for (size_t i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) {
      float *v = &img->rgba[i * 4 + (size_t)k];
      *v = *v > 0 ? (float)pow(*v, g) : 0.0f;
    }
}

static void cleanup(pn_options *opt, pn_scene *scene) {
  if (scene) pn_scene_free(scene);
  pn_options_free(opt);
  pn_ast_free_all();
  pn_arena_free_all();
  pn_source_free_all();
}

int main(int argc, char **argv) {
  pn_options opt;
  char err[1024];
  pn_options_init(&opt);
  if (pn_options_parse(&opt, argc, argv, err, sizeof err) != 0) {
    fprintf(stderr, "penumbra: %s\n", err);
    cleanup(&opt, NULL);
    return EXIT_USAGE;
  }
  if (opt.help) { pn_options_usage(stdout); cleanup(&opt, NULL); return 0; }
  if (opt.version) { printf("penumbra %s\n", PACKAGE_VERSION); cleanup(&opt, NULL); return 0; }
  if (pn_options_finish(&opt, err, sizeof err) != 0) {
    fprintf(stderr, "penumbra: %s\n", err);
    cleanup(&opt, NULL);
    return EXIT_USAGE;
  }

  pn_eval_opts eo = {0};
  eo.include_paths = (const char *const *)opt.include_paths;
  eo.n_include_paths = opt.n_include_paths;
  eo.image_width = opt.width;
  eo.image_height = opt.height;
  eo.max_loop_iterations = opt.max_loop_iterations;
  eo.max_macro_depth = opt.max_macro_depth;
  eo.dump_ast = opt.dump_ast;
  eo.defines = (const char *const *)opt.defines;
  eo.n_defines = opt.n_defines;

  if (opt.crosscheck) {
    int rc = pn_crosscheck(opt.input, opt.width, opt.height, (const char *const *)opt.include_paths,
                           opt.n_include_paths, argv[0], stdout);
    cleanup(&opt, NULL);
    return rc;
  }
  if (opt.parse_only && !opt.dump_scene) {
    int rc = pn_eval_parse_only(opt.input, opt.dump_ast);
    cleanup(&opt, NULL);
    return rc;
  }

  pn_scene scene;
  pn_scene_init(&scene);
  if (pn_eval_scene(opt.input, &eo, &scene) != 0) {
    cleanup(&opt, &scene);
    return EXIT_SCENE;
  }
  if (opt.dump_scene) pn_scene_dump(&scene, stdout);
  if (opt.parse_only || opt.dump_scene) {
    cleanup(&opt, &scene);
    return 0;
  }

  pn_image *img = pn_image_new(opt.width, opt.height);
  if (!img) {
    fprintf(stderr, "penumbra: out of memory for a %dx%d image\n", opt.width, opt.height);
    cleanup(&opt, &scene);
    return EXIT_IO;
  }
  pn_render_opts ro = {0};
  ro.threads = opt.threads;
  ro.tile_size = 32;
  ro.quiet = opt.quiet;
  ro.sampler = opt.sampler;           /* distributed ray tracing (render.h) */
  ro.spp = (uint32_t)opt.samples;
  ro.min_spp = (uint32_t)opt.min_samples;
  ro.max_spp = (uint32_t)opt.max_samples;
  ro.seed = opt.seed;
  ro.antialias = opt.antialias;
  ro.aa_threshold = opt.aa_threshold;
  ro.aa_confidence = opt.aa_confidence;
  ro.aa_depth = opt.aa_depth;
  ro.filter = opt.filter;
  pn_render_stats stats;
  int rc = 0;
  pn_shade_warn_unrendered(&scene);
  int rerr = pn_render(&scene, &ro, img, &stats);
  if (rerr != 0) {
    fprintf(stderr, "penumbra: rendering '%s' failed: %s\n", opt.input, pn_render_strerror(rerr));
    rc = EXIT_IO;
  }
  if (rc == 0) {
    pn_write_opts w = opt.write;
    output_transfer(&scene, img, &w);
    if (pn_image_write(img, opt.output, &w, err, sizeof err) != 0) {
      fprintf(stderr, "penumbra: %s\n", err);
      rc = EXIT_IO;
    } else if (!opt.quiet) {
      pn_render_stats_print(&stats, stderr);
      fprintf(stderr, "penumbra: wrote %s\n", opt.output);
    }
  }
  pn_image_free(img);
  cleanup(&opt, &scene);
  return rc;
}
