/* bench_fluid.c -- cost of one fluid step on the paper's grids (make bench).
 *
 * Scene: the paper's box x, y in [-2.25, 2.25] (no-slip walls), z in [-4, 5] (periodic),
 * rho = 1, mu = 0.04, upwind-biased convection, the FSI box's straightener and flux meter
 * (cardio/boxforce.h) on, a uniform
 * body force along z, from rest; dt = 5e-6 s (the paper's). Grids 48 x 48 x 96 and
 * 96 x 96 x 192, 2 threads, FFTW_MEASURE plans with the wisdom cache build/fftw.wisdom.
 *
 * Reported per grid: milliseconds per step (after two warm-up steps, the best of three
 * blocks' means: load from other processes can only add time), beside the lower bound of the same step's FFTW work alone: the 8 three-dimensional
 * transforms (a forward and a backward one for each velocity component and for the
 * pressure), as FFTW's own threaded 3-D plans take them (ibv_fastsolve_opts.reference; the
 * solver itself uses plane and column plans, fastsolve.c); the ratio is step / FFT-only
 * (target <= 1.3).
 * The convection term with its rows in AVX2 (the default where the CPU has it) against SSE2,
 * alternating blocks of the same run (fluid.h's ibv_fluid_set_simd: the same bits).
 * Memory: the fluid's arrays (ibv_fluid_bytes) and the process's peak resident set
 * (target <= 1 GiB at 96 x 96 x 192). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>

#include "cardio/boxforce.h"
#include "fluid/fastsolve.h"
#include "fluid/fluid.h"
#include "harness.h"

/* One fluid step, then the meter, as the FSI loop takes them. */
static int box_step(ibv_fluid *fl, ibv_box *box, double dt, const ibv_fluid_forcing *f, ibv_err *err) {
  int st = ibv_fluid_step(fl, dt, f, err);
  if (!st) ibv_box_measure(box, fl);
  return st;
}

static int bench(int N, int steps, int threads) {
  const int n[3] = {N, N, 2 * N}, per[3] = {0, 0, 1};
  const double h = 4.5 / N, lo[3] = {-2.25, -2.25, -4.0}, dt = 5e-6;
  ibv_grid g;
  ibv_err err;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.threads = threads;
  p.wisdom_path = "build/fftw.wisdom";
  double t0 = vh_now();
  ibv_fluid *fl;
  if (ibv_fluid_create(&fl, &g, &p, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
  double t_plan = vh_now() - t0;
  ibv_box_params bp;
  ibv_box_params_default(&bp);
  bp.straightener = 1;
  bp.meter = 1;
  ibv_box box;
  if (ibv_box_init(&box, &bp, fl, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
  ibv_fluid_set_state_force(fl, ibv_box_state_force, &box);
  ibv_fluid_forcing f = {{0, 0, 10.0 * IBV_MMHG / 9.0}, {NULL, NULL, NULL}};
  for (int s = 0; s < 2; s++)
    if (box_step(fl, &box, dt, &f, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
  double t_step = 1e300; /* the best of 3 blocks of `steps` steps: a shared machine only adds */
  for (int rep = 0; rep < 3; rep++) {
    t0 = vh_now();
    for (int s = 0; s < steps; s++)
      if (box_step(fl, &box, dt, &f, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
    t_step = fmin(t_step, (vh_now() - t0) / steps);
  }
  /* the convection rows in AVX2 against SSE2 (bitwise the same fields, test_fluid.c): the
   * convection time of the same run, blocks of `steps` steps alternating, the best of 3 each */
  double t_conv[2] = {1e300, 1e300};
  const int have_avx2 = ibv_fluid_has_avx2();
  for (int rep = 0; rep < 6 && have_avx2; rep++) {
    int a = rep % 2;
    ibv_fluid_set_simd(fl, a);
    ibv_fluid_reset_times(fl);
    for (int s = 0; s < steps; s++)
      if (box_step(fl, &box, dt, &f, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
    ibv_fluid_times tm;
    ibv_fluid_get_times(fl, &tm);
    t_conv[a] = fmin(t_conv[a], tm.convection / steps);
  }
  ibv_fluid_set_simd(fl, 1);
  /* the FFT-only lower bound, on solvers planned the same way (wisdom is in memory now) */
  ibv_fastsolve_opts o;
  ibv_fastsolve_opts_default(&o);
  o.threads = threads;
  o.wisdom_path = "build/fftw.wisdom";
  o.reference = 1; /* FFTW's own threaded 3-D plans: the fixed reference of every bench */
  ibv_fastsolve *fs[4];
  for (int c = 0; c < 4; c++)
    if (ibv_fastsolve_create(&fs[c], &g, c, &o, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
  for (int c = 0; c < 4; c++) ibv_fastsolve_transforms_only(fs[c]);
  double t_fft = 1e300;
  for (int rep = 0; rep < 3; rep++) {
    t0 = vh_now();
    for (int s = 0; s < steps; s++)
      for (int c = 0; c < 4; c++) ibv_fastsolve_transforms_only(fs[c]);
    t_fft = fmin(t_fft, (vh_now() - t0) / steps);
  }
  for (int c = 0; c < 4; c++) ibv_fastsolve_free(fs[c]);
  char name[96];
  printf(
      "  %dx%dx%d, %d thread(s): plan+create %.2f s, step %.2f ms, 8 FFTs %.2f ms (best of 3 blocks), flux %.3g ml/s\n",
      N, N, 2 * N, threads, t_plan, 1e3 * t_step, 1e3 * t_fft, box.flux);
  snprintf(name, sizeof name, "fluid step %dx%dx%d %dT (ref: 8 FFTs)", N, N, 2 * N, threads);
  vh_bench(name, 1e3 * t_step, "ms", 1e3 * t_fft);
  if (have_avx2) {
    printf("  convection %.2f ms a step with the AVX2 rows, %.2f ms with SSE2's\n", 1e3 * t_conv[1], 1e3 * t_conv[0]);
    snprintf(name, sizeof name, "fluid convection %dx%dx%d %dT, AVX2 rows (ref: SSE2 rows)", N, N, 2 * N, threads);
    vh_bench(name, 1e3 * t_conv[1], "ms", 1e3 * t_conv[0]);
  }
  snprintf(name, sizeof name, "fluid arrays %dx%dx%d", N, N, 2 * N);
  vh_bench(name, ibv_fluid_bytes(fl) / 1048576.0, "MiB", 1024);
  ibv_fluid_free(fl);
  return 0;
}

int main(void) {
  printf("bench_fluid\n");
  if (bench(48, 20, 2)) return 1;
  if (bench(96, 5, 2)) return 1;
  if (bench(48, 10, 1)) return 1; /* one thread: robust to a shared machine */
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  vh_bench("fluid peak RSS (both grids)", ru.ru_maxrss / 1024.0, "MiB", 1024);
  return 0;
}
