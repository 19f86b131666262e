/* bench_ib.c -- throughput of IB_5 spreading + interpolation (markers per second).
 *
 * On the paper's coarse (48 x 48 x 96) and fine (96 x 96 x 192) grids, box
 * [-2.25, 2.25]^2 x [-4, 5], walls in x and y, periodic z (paper/model.md §S1), with a
 * valve-sized marker count (90k coarse, 320k fine) laid out like the valve's
 * structure: most markers on the flat partition (three layers near z = 0),
 * the rest on a cylinder scaffold of radius 1.25 above it, stored in mesh
 * order. One "pass" is the
 * three-component interpolation J u plus the three-component spreading S F,
 * i.e. what one explicit midpoint IB step does twice (J) and once (S).
 * Threads: 1 and 2 (OMP). No reference value: the ratio column is blank.
 *
 * Second table: one full explicit midpoint IB step (ibstep.h) against one
 * fluid step alone on the same grid, 2 threads, with a valve-sized structure
 * (three target-point partition layers at z = 0 and a spring cylinder
 * scaffold), FFTW_ESTIMATE plans. The IB part is (IB step) - (fluid step);
 * the reference is the fluid step, so ratio <= 1 meets the target
 * ("the IB part costs no more than the fluid part"). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "cardio/boxforce.h"
#include "harness.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ib/spread.h"
#include "valve/h5io.h"
#include "valve/valve.h"

static double urand(unsigned *s) {
  *s = *s * 1664525u + 1013904223u;
  return (*s >> 8) / 16777216.0;
}

static void run(const char *label, int N, size_t nm) {
  ibv_grid g;
  int n[3] = {N, N, 2 * N}, per[3] = {0, 0, 1};
  double L = 2.25, lo[3] = {-L, -L, -4.0};
  ibv_grid_init(&g, n, 2 * L / N, lo, per, NULL);
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  double *u[3], *f[3];
  unsigned seed = 1u;
  for (int c = 0; c < 3; c++) {
    u[c] = malloc(ibv_grid_size(&g, c) * sizeof(double));
    f[c] = calloc(ibv_grid_size(&g, c), sizeof(double));
    for (size_t q = 0; q < ibv_grid_size(&g, c); q++) u[c][q] = urand(&seed);
  }
  double *X = malloc(3 * nm * sizeof(double)), *F = malloc(3 * nm * sizeof(double)),
         *U = malloc(3 * nm * sizeof(double));
  /* Three quarters of the markers on a lattice partition (three layers 0.5h
   * apart, row by row as the design writes them), the rest on a cylinder
   * (ring by ring): neighbours in memory are neighbours in space, as in the
   * exported structure. */
  size_t npart = 3 * nm / 4, per_layer = npart / 3, side = (size_t)sqrt((double)per_layer);
  double ds = (2 * L - 0.02) / side;
  size_t m = 0;
  for (int layer = 0; layer < 3; layer++)
    for (size_t j = 0; j < side; j++)
      for (size_t i = 0; i < side && m < npart; i++, m++) {
        X[3 * m] = -L + 0.01 + (i + 0.5) * ds;
        X[3 * m + 1] = -L + 0.01 + (j + 0.5) * ds;
        X[3 * m + 2] = -0.5 * g.h * layer;
      }
  size_t ncyl = nm - m, nth = 512, nz = ncyl / nth + 1;
  for (size_t q = 0; m < nm; q++, m++) {
    double th = 6.283185307179586 * (double)(q % nth) / nth;
    X[3 * m] = 1.25 * cos(th);
    X[3 * m + 1] = 1.25 * sin(th);
    X[3 * m + 2] = 1.3 * (double)(q / nth) / nz;
  }
  for (size_t q = 0; q < 3 * nm; q++) F[q] = urand(&seed) - 0.5;
  for (int th = 1; th <= 2; th++) {
    omp_set_num_threads(th);
    int reps = 0;
    double t0 = vh_now(), t;
    do {
      ibv_interp_velocity(&g, &k, (const double *const *)u, nm, X, U, NULL);
      ibv_spread_force(&g, &k, nm, X, F, f, NULL);
      reps++;
      t = vh_now() - t0;
    } while (t < 1.0 || reps < 2);
    char name[128];
    snprintf(name, sizeof name, "ib5_spread+interp_%s_%zuk_%dthr", label, nm / 1000, th);
    vh_bench(name, (double)nm * reps / t, "markers/s", 0);
  }
  for (int c = 0; c < 3; c++) {
    free(u[c]);
    free(f[c]);
  }
  free(X);
  free(F);
  free(U);
}

/* A valve-sized structure: 3/4 of nm as target points on three partition
 * layers (spacing about h/2), 1/4 on a cylinder of rings joined by springs. */
static int valve_like(ibv_structure *s, size_t nm, double h) {
  ibv_structure sheet, rings;
  ibv_err err;
  size_t per_layer = 3 * nm / 4 / 3, side = (size_t)sqrt((double)per_layer);
  double L = 2.25, ds = (2 * L - 0.02) / side;
  if (ibv_shape_sheet(&sheet, -L + 0.01 + 0.5 * ds, -L + 0.01 + 0.5 * ds, (int)side, (int)side, ds, 0.0, 3, -0.5 * h,
                      5.8e4, &err))
    return 1;
  int nth = 512, nz = (int)((nm - sheet.n) / nth);
  if (ibv_shape_rings(&rings, 0.0, 0.0, 1.25, nth, nz, 0.02, 1.28 / nz, 7e5, 2 * 3.14159 * 1.25 / nth, &err)) return 1;
  if (ibv_structure_alloc(s, sheet.n + rings.n, rings.ns, sheet.nt, &err)) return 1;
  for (size_t q = 0; q < 3 * sheet.n; q++) s->X[q] = sheet.X[q];
  for (size_t q = 0; q < 3 * rings.n; q++) s->X[3 * sheet.n + q] = rings.X[q];
  for (size_t e = 0; e < rings.ns; e++) {
    s->ends[2 * e] = rings.ends[2 * e] + (int)sheet.n;
    s->ends[2 * e + 1] = rings.ends[2 * e + 1] + (int)sheet.n;
    s->kappa[e] = rings.kappa[e];
    s->rest[e] = rings.rest[e];
    s->law[e] = rings.law[e];
  }
  for (size_t t = 0; t < sheet.nt; t++) {
    s->tindex[t] = sheet.tindex[t];
    s->tkappa[t] = sheet.tkappa[t];
    for (int d = 0; d < 3; d++) s->tX[3 * t + d] = sheet.tX[3 * t + d];
  }
  ibv_structure_free(&sheet);
  ibv_structure_free(&rings);
  return 0;
}

static void step_cost(const char *label, int N, size_t nm) {
  omp_set_num_threads(2);
  ibv_grid g;
  int n[3] = {N, N, 2 * N}, per[3] = {0, 0, 1};
  double L = 2.25, lo[3] = {-L, -L, -4.0};
  ibv_err err;
  ibv_grid_init(&g, n, 2 * L / N, lo, per, NULL);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.threads = 2;
  ibv_fluid *fl;
  if (ibv_fluid_create(&fl, &g, &p, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return;
  }
  ibv_structure s;
  if (valve_like(&s, nm, g.h)) return;
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  ibv_ib *ib;
  if (ibv_ib_create(&ib, fl, &s, &k, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return;
  }
  double dt = 5e-6, body[3] = {0, 0, 100.0};
  /* the fluid alone gets a (zero) face force too, so it does the same work */
  double *fz[3];
  for (int c = 0; c < 3; c++) fz[c] = calloc(ibv_grid_size(&g, c), sizeof(double));
  ibv_fluid_forcing fo = {{0, 0, 100.0}, {fz[0], fz[1], fz[2]}};
  ibv_ib_step(ib, dt, body, &err); /* warm-up (first step is the two-pass start) */
  ibv_fluid_step(fl, dt, &fo, &err);
  /* alternate the two and keep the fastest of three: the machine is shared */
  double tf = 1e300, tib = 1e300;
  for (int r = 0; r < 3; r++) {
    double t0 = vh_now();
    ibv_fluid_step(fl, dt, &fo, &err);
    double t1 = vh_now();
    if (ibv_ib_step(ib, dt, body, &err)) fprintf(stderr, "%s\n", err.msg);
    double t2 = vh_now();
    tf = fmin(tf, t1 - t0);
    tib = fmin(tib, t2 - t1);
  }
  for (int c = 0; c < 3; c++) free(fz[c]);
  char name[128];
  snprintf(name, sizeof name, "fluid_step_%s_2thr", label);
  vh_bench(name, tf, "s", 0);
  snprintf(name, sizeof name, "ib_part_of_step_%s_%zuk_2thr", label, s.n / 1000);
  vh_bench(name, tib - tf, "s", tf);
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
}

/* The IB phases of the real FSI step: the design pipeline's valve (N = 192,
 * partition, scaffold and targets, as `ibvalve design` writes it) on the
 * coarse grid with the fsi scene's fluid (straightener, flux meter), IB_5,
 * 2 threads, a constant drive (P_lv - P_ao)/H at t = 0. After `warm` steps
 * from rest, `steps` steps are timed phase by phase (ibv_ib_get_times);
 * each row is seconds per step. The whole run is repeated with the one-shot
 * path (ibv_ib_set_oneshot: the operators of spread.h recomputing the kernel
 * weights for each use), so the pair before/after comes from the same
 * machine state; the reference of each new-path row is its one-shot value,
 * and the IB part's reference is the fluid step (target ratio <= 1). */
static void valve_phases(int Nvalve, int nx, int warm, int steps) {
  ibv_valve_params vp;
  ibv_valve_params_default(&vp);
  vp.loaded.N = Nvalve;
  ibv_valve v;
  ibv_err e;
  char path[1024];
  const char *dir = getenv("IBV_RESULTS");
  snprintf(path, sizeof path, "%s/bench-valve-N%d.h5", dir && *dir ? dir : "verify/results", Nvalve);
  ibv_structure s;
  if (ibv_valve_design(&v, &vp, &e) || ibv_h5_write_valve(path, &v, &e) || ibv_structure_read(path, &s, &e)) {
    fprintf(stderr, "bench_ib valve: %s\n", e.msg);
    return;
  }
  ibv_valve_free(&v);
  remove(path);
  omp_set_num_threads(2);
  ibv_grid g;
  int n[3] = {nx, nx, 2 * nx}, per[3] = {0, 0, 1};
  double L = 2.25, lo[3] = {-L, -L, -4.0};
  ibv_grid_init(&g, n, 2 * L / nx, lo, per, NULL);
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  /* drive at t = 0: P_lv 21 mmHg against P_ao 120 mmHg over H = 9 cm */
  double body[3] = {0, 0, (21.06 - 120.0) * 1333.22 / 9.0}, dt = 2.4e-5;
  ibv_ib_times tm[2];
  for (int path_old = 1; path_old >= 0; path_old--) {
    ibv_fluid_params p;
    ibv_fluid_params_default(&p);
    p.fft_estimate = 1;
    p.threads = 2;
    ibv_fluid *fl;
    ibv_ib *ib;
    ibv_box_params bp;
    ibv_box_params_default(&bp);
    bp.straightener = 1;
    bp.meter = 1;
    ibv_box box;
    if (ibv_fluid_create(&fl, &g, &p, &e) || ibv_box_init(&box, &bp, fl, &e) || ibv_ib_create(&ib, fl, &s, &k, &e)) {
      fprintf(stderr, "bench_ib valve: %s\n", e.msg);
      return;
    }
    ibv_fluid_set_state_force(fl, ibv_box_state_force, &box);
    ibv_ib_set_oneshot(ib, path_old);
    for (int q = 0; q < warm + steps; q++) {
      if (q == warm) ibv_ib_reset_times(ib);
      if (ibv_ib_step(ib, dt, body, &e)) {
        fprintf(stderr, "bench_ib valve: %s\n", e.msg);
        break;
      }
      ibv_box_measure(&box, fl);
    }
    ibv_ib_get_times(ib, &tm[path_old]);
    ibv_ib_free(ib);
    ibv_fluid_free(fl);
  }
  const char *names[7] = {"interp_Xn", "forces", "weights_Xh", "spread", "fluid_step", "guard_uavg", "interp_Xh"};
  double ph[2][7], ib_part[2];
  for (int o = 0; o < 2; o++) {
    double *t = ph[o], sn = (double)(tm[o].steps > 0 ? tm[o].steps : 1);
    t[0] = tm[o].interp_n / sn, t[1] = tm[o].forces / sn, t[2] = tm[o].weights / sn, t[3] = tm[o].spread / sn;
    t[4] = tm[o].fluid / sn, t[5] = tm[o].guard / sn, t[6] = tm[o].interp_h / sn;
    ib_part[o] = t[0] + t[1] + t[2] + t[3] + t[5] + t[6];
  }
  char name[160];
  for (int q = 0; q < 7; q++) {
    snprintf(name, sizeof name, "ib_phase_%s_valve%d_%d_oneshot_2thr", names[q], Nvalve, nx);
    vh_bench(name, ph[1][q], "s/step", 0);
    snprintf(name, sizeof name, "ib_phase_%s_valve%d_%d_2thr", names[q], Nvalve, nx);
    vh_bench(name, ph[0][q], "s/step", ph[1][q]);
  }
  snprintf(name, sizeof name, "ib_part_valve%d_%d_%zuk_oneshot_2thr", Nvalve, nx, s.n / 1000);
  vh_bench(name, ib_part[1], "s/step", ph[1][4]);
  snprintf(name, sizeof name, "ib_part_valve%d_%d_%zuk_2thr", Nvalve, nx, s.n / 1000);
  vh_bench(name, ib_part[0], "s/step", ph[0][4]);
  ibv_structure_free(&s);
}

int main(void) {
  const char *only = getenv("IBV_BENCH_IB_VALVE_ONLY"); /* 1: just the valve phases */
  valve_phases(192, 48, 20, 30);
  if (only && *only == '1') return 0;
  run("coarse48", 48, 90000);
  run("fine96", 96, 320000);
  step_cost("coarse48", 48, 90000);
  step_cost("fine96", 96, 320000);
  return 0;
}
