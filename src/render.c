/* render.c — the tile scheduler: a pthreads pool taking tiles from a shared counter, each
 * pixel averaged over the sampler's samples; the main thread drives the progress display. */
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "camera.h"
#include "progress.h"
#include "render.h"
#include "sampler.h"
#include "shade.h"

#define DEFAULT_TILE 32
#define MAX_THREADS 1024

/* What all workers share. Only the atomics and the mutex-protected counter change. */
typedef struct job {
  const pn_render_scene *rs;
  pn_camera_rig cam;
  const pn_sampler *sampler;
  pn_image *out;
  int tile, tiles_x, n_tiles;
  atomic_int next_tile;            /* the queue: index of the next tile to take */
  atomic_uint_fast64_t pixels_done;
  pthread_mutex_t mu;              /* guards running, with cv */
  pthread_cond_t cv;               /* signalled when a worker finishes */
  int running;                     /* workers not yet finished */
} job;

typedef struct worker {
  job *job;
  pthread_t thread;
  pn_shade_ctx ctx;                /* this worker's counters: touched by it alone */
  atomic_uint_fast64_t rays_seen;  /* its ray count, published once per tile for progress */
} worker;

static void render_tile(job *jb, pn_shade_ctx *ctx, int index) {
  int x0 = (index % jb->tiles_x) * jb->tile, y0 = (index / jb->tiles_x) * jb->tile;
  int x1 = x0 + jb->tile < jb->out->width ? x0 + jb->tile : jb->out->width;
  int y1 = y0 + jb->tile < jb->out->height ? y0 + jb->tile : jb->out->height;
  const pn_sampler *smp = jb->sampler;
  double inv_spp = 1.0 / smp->spp;
  for (int y = y0; y < y1; y++) {
    for (int x = x0; x < x1; x++) {
      uint32_t px = (uint32_t)x, py = (uint32_t)y;
      pn_rgb sum = pn_rgb_make(0, 0, 0);
      ctx->px = px;
      ctx->py = py;
      for (uint32_t s = 0; s < smp->spp; s++) {
        ctx->sample = s;
        double sx = x + pn_sampler_get(smp, px, py, s, PN_DIM_PIXEL_X);
        double sy = y + pn_sampler_get(smp, px, py, s, PN_DIM_PIXEL_Y);
        double time = pn_sampler_get(smp, px, py, s, PN_DIM_TIME);
        pn_ray ray = pn_camera_ray(&jb->cam, sx, sy, time);
        sum = pn_rgb_add(sum, pn_shade_ray(jb->rs, &ray, ctx));
      }
      float *o = &jb->out->rgba[((size_t)y * (size_t)jb->out->width + (size_t)x) * 4];
      o[0] = (float)(sum.r * inv_spp);
      o[1] = (float)(sum.g * inv_spp);
      o[2] = (float)(sum.b * inv_spp);
      o[3] = 1.0f;
    }
  }
  atomic_fetch_add_explicit(&jb->pixels_done, (uint64_t)(x1 - x0) * (uint64_t)(y1 - y0),
                            memory_order_relaxed);
}

static void *worker_main(void *arg) {
  worker *w = arg;
  job *jb = w->job;
  for (;;) {
    int t = atomic_fetch_add_explicit(&jb->next_tile, 1, memory_order_relaxed);
    if (t >= jb->n_tiles) break;
    render_tile(jb, &w->ctx, t);
    atomic_store_explicit(&w->rays_seen, w->ctx.stats.camera_rays + w->ctx.stats.shadow_rays,
                          memory_order_relaxed);
  }
  pthread_mutex_lock(&jb->mu);
  jb->running--;
  pthread_cond_signal(&jb->cv);
  pthread_mutex_unlock(&jb->mu);
  return NULL;
}

static uint64_t rays_so_far(worker *w, int n) {
  uint64_t r = 0;
  for (int i = 0; i < n; i++) r += atomic_load_explicit(&w[i].rays_seen, memory_order_relaxed);
  return r;
}

/* Wait for the workers, redrawing the progress display in between. */
static void wait_workers(job *jb, worker *w, int n, pn_progress *prog) {
  pthread_mutex_lock(&jb->mu);
  while (jb->running > 0) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    ts.tv_nsec += 200 * 1000000L;
    if (ts.tv_nsec >= 1000000000L) { ts.tv_sec++; ts.tv_nsec -= 1000000000L; }
    pthread_cond_timedwait(&jb->cv, &jb->mu, &ts);
    if (jb->running == 0) break;
    pthread_mutex_unlock(&jb->mu);
    pn_progress_update(prog, atomic_load(&jb->pixels_done), rays_so_far(w, n));
    pthread_mutex_lock(&jb->mu);
  }
  pthread_mutex_unlock(&jb->mu);
  for (int i = 0; i < n; i++) pthread_join(w[i].thread, NULL);
}

static int thread_count(const pn_render_opts *o, int n_tiles) {
  long n = o->threads;
  if (n <= 0) n = sysconf(_SC_NPROCESSORS_ONLN);
  if (n <= 0) n = 1;
  if (n > MAX_THREADS) n = MAX_THREADS;
  if (n > n_tiles) n = n_tiles;
  return (int)n;
}

static int job_init(job *jb, const pn_render_scene *rs, const pn_sampler *smp, pn_image *out,
                    int tile) {
  memset(jb, 0, sizeof *jb);
  jb->rs = rs;
  jb->sampler = smp;
  jb->out = out;
  jb->tile = tile;
  jb->tiles_x = (out->width + tile - 1) / tile;
  jb->n_tiles = jb->tiles_x * ((out->height + tile - 1) / tile);
  pn_camera_setup(&jb->cam, &rs->scene->camera, out->width, out->height);
  atomic_init(&jb->next_tile, 0);
  atomic_init(&jb->pixels_done, 0);
  pthread_condattr_t ca;
  if (pthread_condattr_init(&ca) != 0) return -1;
  pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
  int err = pthread_cond_init(&jb->cv, &ca);
  pthread_condattr_destroy(&ca);
  if (err != 0) return -1;
  if (pthread_mutex_init(&jb->mu, NULL) != 0) {
    pthread_cond_destroy(&jb->cv);
    return -1;
  }
  return 0;
}

static void job_destroy(job *jb) {
  pthread_cond_destroy(&jb->cv);
  pthread_mutex_destroy(&jb->mu);
}

/* Start up to n workers; returns how many started. */
static int start_workers(job *jb, worker *w, int n) {
  int started = 0;
  pthread_mutex_lock(&jb->mu);
  for (int i = 0; i < n; i++) {
    w[i].job = jb;
    atomic_init(&w[i].rays_seen, 0);
    memset(&w[i].ctx, 0, sizeof w[i].ctx);
    w[i].ctx.sampler = jb->sampler;
    if (pthread_create(&w[i].thread, NULL, worker_main, &w[i]) != 0) break;
    started++;
    jb->running++;
  }
  pthread_mutex_unlock(&jb->mu);
  return started;
}

static void fill_stats(pn_render_stats *st, const worker *w, int n, const job *jb,
                       double seconds) {
  memset(st, 0, sizeof *st);
  for (int i = 0; i < n; i++) {
    st->camera_rays += w[i].ctx.stats.camera_rays;
    st->shadow_rays += w[i].ctx.stats.shadow_rays;
  }
  st->total_rays = st->camera_rays + st->shadow_rays;
  st->wall_seconds = seconds;
  st->rays_per_second = seconds > 0.0 ? (double)st->total_rays / seconds : 0.0;
  st->pixels = (uint64_t)jb->out->width * (uint64_t)jb->out->height;
  st->spp = jb->sampler->spp;
  st->samples = st->pixels * st->spp;
  st->threads = n;
  st->tiles = jb->n_tiles;
}

/* Render with a prepared scene and sampler. */
static int run(const pn_render_scene *rs, const pn_sampler *smp, const pn_render_opts *o,
               pn_image *out, pn_render_stats *stats, double start) {
  job jb;
  int tile = o->tile_size > 0 ? o->tile_size : DEFAULT_TILE;
  if (job_init(&jb, rs, smp, out, tile) != 0) return PN_RENDER_ENOMEM;
  int n = thread_count(o, jb.n_tiles);
  worker *w = calloc((size_t)n, sizeof *w);
  if (!w) {
    job_destroy(&jb);
    return PN_RENDER_ENOMEM;
  }
  pn_progress prog;
  pn_progress_begin(&prog, o->progress, o->quiet,
                    (uint64_t)out->width * (uint64_t)out->height);
  int started = start_workers(&jb, w, n);
  if (started == 0) {
    free(w);
    job_destroy(&jb);
    return PN_RENDER_ETHREAD;
  }
  wait_workers(&jb, w, started, &prog);
  double seconds = pn_progress_now() - start;
  pn_progress_end(&prog, atomic_load(&jb.pixels_done), rays_so_far(w, started));
  if (stats) fill_stats(stats, w, started, &jb, seconds);
  free(w);
  job_destroy(&jb);
  return PN_RENDER_OK;
}

void pn_render_opts_init(pn_render_opts *opts) { memset(opts, 0, sizeof *opts); }

int pn_render(const pn_scene *scene, const pn_render_opts *opts, pn_image *out,
              pn_render_stats *stats) {
  double start = pn_progress_now();
  pn_render_opts defaults;
  if (!opts) {
    pn_render_opts_init(&defaults);
    opts = &defaults;
  }
  if (!scene || !out || !out->rgba || out->width <= 0 || out->height <= 0) return PN_RENDER_EARG;
  pn_sampler *smp = pn_sampler_new(opts->sampler ? opts->sampler : "center", opts->spp,
                                   opts->seed);
  if (!smp) return PN_RENDER_ESAMPLER;   /* (or no memory for a few bytes) */
  pn_render_scene rs;
  if (pn_render_scene_init(&rs, scene) != 0) {
    pn_sampler_free(smp);
    return PN_RENDER_ENOMEM;
  }
  int err = run(&rs, smp, opts, out, stats, start);
  pn_render_scene_free(&rs);
  pn_sampler_free(smp);
  return err;
}

const char *pn_render_strerror(int err) {
  switch (err) {
  case PN_RENDER_OK: return "success";
  case PN_RENDER_ENOMEM: return "out of memory";
  case PN_RENDER_ESAMPLER: return "unknown sampler";
  case PN_RENDER_ETHREAD: return "cannot start a worker thread";
  case PN_RENDER_EARG: return "bad render arguments";
  }
  return "unknown error";
}

/* A count with thousands separators (12,345,678). */
static void group(char *buf, size_t len, uint64_t v) {
  char digits[32];
  int n = snprintf(digits, sizeof digits, "%llu", (unsigned long long)v);
  size_t k = 0;
  for (int i = 0; i < n && k + 2 < len; i++) {
    if (i > 0 && (n - i) % 3 == 0) buf[k++] = ',';
    buf[k++] = digits[i];
  }
  buf[k] = '\0';
}

void pn_render_stats_print(const pn_render_stats *st, FILE *f) {
  char a[40], b[40], c[40], d[40], e[40];
  group(a, sizeof a, st->pixels);
  group(b, sizeof b, st->samples);
  group(c, sizeof c, st->camera_rays);
  group(d, sizeof d, st->shadow_rays);
  group(e, sizeof e, st->total_rays);
  char t[48] = "";
  if (st->wall_seconds >= 60.0) {
    char m[32];
    pn_progress_format_time(m, sizeof m, st->wall_seconds);
    snprintf(t, sizeof t, " = %s", m);
  }
  fprintf(f, "Render time:  %15.3f s%s  (%d thread%s, %d tiles)\n", st->wall_seconds, t,
          st->threads, st->threads == 1 ? "" : "s", st->tiles);
  fprintf(f, "Pixels:       %15s  (%s samples, %u per pixel)\n", a, b, (unsigned)st->spp);
  fprintf(f, "Camera rays:  %15s\n", c);
  fprintf(f, "Shadow rays:  %15s\n", d);
  fprintf(f, "Total rays:   %15s  (%.3f Mrays/s)\n", e, st->rays_per_second * 1e-6);
}
