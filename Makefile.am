## Makefile.am — the whole build in one non-recursive file.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_builddir) -I$(srcdir)/src -I$(builddir) -D_POSIX_C_SOURCE=200809L \
	-DPN_POV_INCLUDE_DIR='"/usr/share/povray-3.7/include"'
AM_CFLAGS = $(WARN_CFLAGS) $(SAN_CFLAGS) $(PTHREAD_CFLAGS) $(PNG_CFLAGS) $(OPENEXR_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)
LDADD = libpenumbra.a $(PNG_LIBS) $(OPENEXR_LIBS) $(PTHREAD_LIBS) -lm

bin_PROGRAMS = src/penumbra src/penumbra-compare
noinst_LIBRARIES = libpenumbra.a
dist_man_MANS = man/penumbra.1 man/penumbra-compare.1

# --- the front end: scanner, parser, syntax tree, evaluator
FRONT = \
	\
	src/source.c src/source.h src/diag.c src/diag.h \
	src/keyword.c src/keyword.h src/keywords.def \
	src/ast.c src/ast.h src/parse.c src/parse.h \
	src/arena.c src/arena.h src/value.c src/value.h src/eval.h src/eval.c src/eval_expr.c src/eval_func.c \
	src/eval_scene.c src/eval_object.c src/eval_mesh.c src/eval_texture.c \
	src/include.c src/include.h

# --- scene entities
CORE = src/vec.h src/xform.c src/xform.h src/color.h src/scene.c src/scene.h src/scene_dump.c \
	src/mem.c src/mem.h src/pool.c src/pool.h

# --- geometry and acceleration (issue 4): shapes, CSG, BVH, ray queries
GEOM = \
	src/shape.h src/shape_sphere.c src/shape_plane.c src/shape_box.c \
	src/shape_cylinder.c src/shape_cone.c src/shape_torus.c src/shape_disc.c \
	src/shape_triangle.c src/shape_polygon.c src/shape_mesh.c src/shape_quadric.c \
	src/roots.c src/roots.h src/shape_poly.c src/ttf.c src/ttf.h src/shape_text.c \
	src/spline2d.c src/spline2d.h src/shape_prism.c src/shape_superellipsoid.c \
	src/shape_lathe.c src/shape_sor.c \
	src/csg.c src/csg.h src/bvh.c src/bvh.h src/trace.c src/trace.h

# --- shading (issue 5): patterns, textures, lighting
SHADING = \
	src/texture.c src/texture.h src/shade.c src/shade.h \
	src/noise.c src/noise.h src/noise_perm.inc src/pattern.c src/pattern.h \
	src/normal.c src/normal.h src/crosscheck.c src/crosscheck.h

# --- sampling and the render loop (issue 6)
SAMPLING = \
	src/camera.c src/camera.h src/sampler.c src/sampler.h \
	src/render.c src/render.h src/progress.c src/progress.h \
	src/motion.c src/motion.h src/film.c src/film.h src/filter.c src/filter.h \
	src/light_sample.c src/light_sample.h src/gloss.c src/gloss.h

# --- images in and out
IMAGE = \
	src/image.c src/image.h src/write_png.c src/write_exr.c src/write_ppm.c \
	src/read_image.c src/compare.c src/compare.h

libpenumbra_a_SOURCES = $(FRONT) $(CORE) $(GEOM) $(SHADING) $(SAMPLING) $(IMAGE) \
	src/options.c src/options.h
nodist_libpenumbra_a_SOURCES = grammar/parser.c grammar/parser.h grammar/scanner.c

src_penumbra_SOURCES = src/main.c
src_penumbra_compare_SOURCES = src/compare_main.c

# Generated front end. Explicit rules (not automake's ylwrap) keep bison's own names.
BUILT_SOURCES = grammar/parser.c grammar/parser.h grammar/scanner.c
CLEANFILES = $(BUILT_SOURCES) grammar/parser.output
grammar/parser.h: grammar/parser.c
grammar/parser.c: $(srcdir)/grammar/parser.y
	$(AM_V_GEN)$(MKDIR_P) grammar && \
	$(BISON) -Wall -Werror -d -o grammar/parser.c $(srcdir)/grammar/parser.y
grammar/scanner.c: $(srcdir)/grammar/scanner.l grammar/parser.h
	$(AM_V_GEN)$(MKDIR_P) grammar && $(LEX) -o grammar/scanner.c $(srcdir)/grammar/scanner.l
# flex's skeleton: keep our warnings, minus what its generated code cannot avoid
grammar/libpenumbra_a-scanner.$(OBJEXT): CFLAGS += -Wno-unused-function -Wno-sign-compare

# --- tests
# unit tests, by area (each area adds its own programs to its line)
FRONT_TESTS = tests/unit/test_options
CORE_TESTS = tests/unit/test_math
GEOM_TESTS = tests/unit/test_render tests/unit/test_shapes tests/unit/test_bvh \
	tests/unit/test_motion_trace tests/unit/test_poly tests/unit/test_ttf tests/unit/test_sweep
SHADING_TESTS = tests/unit/test_shading tests/unit/test_patterns
SAMPLING_TESTS = tests/unit/test_sampler tests/unit/test_drt tests/unit/test_stats
IMAGE_TESTS = tests/unit/test_image
check_PROGRAMS = $(FRONT_TESTS) $(CORE_TESTS) $(GEOM_TESTS) $(SHADING_TESTS) \
	$(SAMPLING_TESTS) $(IMAGE_TESTS)
tests_unit_test_math_SOURCES = tests/unit/test_math.c tests/unit/check.h
tests_unit_test_image_SOURCES = tests/unit/test_image.c tests/unit/check.h
tests_unit_test_options_SOURCES = tests/unit/test_options.c tests/unit/check.h
tests_unit_test_sampler_SOURCES = tests/unit/test_sampler.c tests/unit/check.h
tests_unit_test_drt_SOURCES = tests/unit/test_drt.c tests/unit/check.h
tests_unit_test_stats_SOURCES = tests/unit/test_stats.c tests/unit/check.h
tests_unit_test_render_SOURCES = tests/unit/test_render.c tests/unit/check.h
tests_unit_test_shapes_SOURCES = tests/unit/test_shapes.c tests/unit/check.h
tests_unit_test_bvh_SOURCES = tests/unit/test_bvh.c tests/unit/check.h
tests_unit_test_motion_trace_SOURCES = tests/unit/test_motion_trace.c tests/unit/check.h
tests_unit_test_poly_SOURCES = tests/unit/test_poly.c tests/unit/check.h
tests_unit_test_sweep_SOURCES = tests/unit/test_sweep.c tests/unit/check.h
tests_unit_test_ttf_SOURCES = tests/unit/test_ttf.c tests/unit/check.h
tests_unit_test_shading_SOURCES = tests/unit/test_shading.c tests/unit/check.h
tests_unit_test_patterns_SOURCES = tests/unit/test_patterns.c tests/unit/check.h

SCRIPT_TESTS = tests/cli.sh tests/parse.sh tests/includes.sh tests/render.sh tests/output.sh \
	tests/geometry.sh tests/crosscheck.sh tests/samples.sh tests/drt.sh tests/stability.sh
TESTS = $(check_PROGRAMS) $(SCRIPT_TESTS)
TEST_EXTENSIONS = .sh
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = \
	PENUMBRA='$(abs_top_builddir)/src/penumbra'; \
	PENUMBRA_COMPARE='$(abs_top_builddir)/src/penumbra-compare'; \
	POVRAY='$(POVRAY)'; top_srcdir='$(abs_top_srcdir)'; \
	export PENUMBRA PENUMBRA_COMPARE POVRAY top_srcdir;

EXTRA_DIST = grammar/parser.y grammar/scanner.l $(SCRIPT_TESTS) tests/lib.sh tests/samples.list tests/lang tests/scenes docs \
	scenes README.md quickstart .ci/run scripts

# `make bench-parse`: the front end's 1,000,000-triangle mesh2 against POV-Ray (a report)
bench-parse: src/penumbra
	$(SHELL) $(srcdir)/scripts/bench-parse src/penumbra
.PHONY: bench-parse

# `make demo`: render the demo scene
demo: src/penumbra
	src/penumbra $(srcdir)/scenes/demo.pov +W640 +H480 -o demo.png
.PHONY: demo

# `make crosscheck`: every scene in scenes/, scenes/bench/ and tests/scenes/ plus the POV-Ray
# 3.7 sample scenes listed in scripts/crosscheck-samples (Debian's povray-examples), rendered with
# penumbra and POV-Ray and compared; HTML report in crosscheck-report/index.html.
# Thresholds: 35 dB, or what a scene's "// crosscheck: threshold=DB OPTION..." line says
# (noise-based scenes: 12 dB; DRT scenes are compared with Declare=Effects=0).
CROSSCHECK_SCENES = $(srcdir)/scenes/*.pov $(srcdir)/scenes/bench/*.pov $(srcdir)/tests/scenes/*.pov
crosscheck: src/penumbra src/penumbra-compare
	PENUMBRA=$(abs_builddir)/src/penumbra PENUMBRA_COMPARE=$(abs_builddir)/src/penumbra-compare \
	  $(SHELL) $(srcdir)/scripts/crosscheck -o crosscheck-report \
	  $(CROSSCHECK_SCENES) \
	  $$(sed -n 's/^\([^#].*\.pov\)$$/\1/p' $(srcdir)/scripts/crosscheck-samples | \
	       while read s; do [ -f "$$s" ] && echo "$$s"; done)
.PHONY: crosscheck

# --- `make bench` (issue 4): penumbra's BVH against Embree 3 when configure found it
EXTRA_PROGRAMS = bench/penumbra-bench
bench_penumbra_bench_SOURCES = bench/bench.c
bench_penumbra_bench_CFLAGS = $(AM_CFLAGS) $(EMBREE_CFLAGS)
bench_penumbra_bench_LDADD = $(LDADD) $(EMBREE_LIBS)
CLEANFILES += bench/penumbra-bench
bench: bench/penumbra-bench
	bench/penumbra-bench
.PHONY: bench

# --- speed against accuracy (issue 7): error logs, statistics layers, `make bench-drt`
libpenumbra_a_SOURCES += src/errorlog.c src/errorlog.h
EXTRA_PROGRAMS += bench/drt-tool
bench_drt_tool_SOURCES = bench/drt-tool.c
CLEANFILES += bench/drt-tool
# error-vs-time curves of penumbra's samplers and POV-Ray 3.7 on scenes/bench/, stability
# sweeps; CSV, gnuplot charts and bench-drt/index.html. BENCH_DRT_FLAGS=--quick: smaller.
bench-drt: src/penumbra src/penumbra-compare bench/drt-tool
	PENUMBRA=$(abs_builddir)/src/penumbra PENUMBRA_COMPARE=$(abs_builddir)/src/penumbra-compare \
	  DRT_TOOL=$(abs_builddir)/bench/drt-tool \
	  $(SHELL) $(srcdir)/scripts/bench-drt -o bench-drt $(BENCH_DRT_FLAGS) $(srcdir)
	$(STABILITY_REPORT) -o bench-drt/stability $(BENCH_DRT_FLAGS) $(srcdir)
# the degradation report alone: parameter sweeps per effect, figures and pictures
bench-stability: src/penumbra src/penumbra-compare bench/drt-tool
	$(STABILITY_REPORT) -o bench-stability $(BENCH_DRT_FLAGS) $(srcdir)
STABILITY_REPORT = PENUMBRA=$(abs_builddir)/src/penumbra \
	  PENUMBRA_COMPARE=$(abs_builddir)/src/penumbra-compare \
	  DRT_TOOL=$(abs_builddir)/bench/drt-tool $(SHELL) $(srcdir)/scripts/stability-report
.PHONY: bench-drt bench-stability
