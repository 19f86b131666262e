/* fluid_common.h -- small helpers shared by the fluid verification programs (header only).
 *
 * An exact solution is a function  exact(x[3], t, u[3], &p, ctx)  returning velocity (cm/s)
 * and pressure (dyn/cm^2) at a point. The helpers sample it on the staggered grid
 * (each velocity component at its own faces, pressure at cell centres) and measure the
 * maximum-norm error of a fluid state; the pressure error ignores the additive constant
 * (both means are removed, the mean of the exact pressure over the cell centres). */
#ifndef IBV_FLUID_COMMON_H
#define IBV_FLUID_COMMON_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fluid/fluid.h"
#include "harness.h"

typedef void (*fc_exact_fn)(const double x[3], double t, double u[3], double *p, void *ctx);

static inline void fc_point(const ibv_grid *g, int c, int i, int j, int k, double x[3]) {
  x[0] = ibv_grid_coord(g, c, 0, i);
  x[1] = ibv_grid_coord(g, c, 1, j);
  x[2] = ibv_grid_coord(g, c, 2, k);
}

/* Set the fluid's velocity (and, if set_p, pressure at time tp) from the exact solution. */
static inline void fc_set(ibv_fluid *fl, fc_exact_fn f, void *ctx, double t, int set_p, double tp) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  for (int c = 0; c <= IBV_CELL; c++) {
    if (c == IBV_CELL && !set_p) break;
    double *a = c < 3 ? ibv_fluid_velocity(fl, c) : ibv_fluid_pressure(fl);
    for (int k = 0; k < ibv_grid_count(g, c, 2); k++)
      for (int j = 0; j < ibv_grid_count(g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(g, c, 0); i++) {
          double x[3], u[3], p;
          fc_point(g, c, i, j, k, x);
          f(x, c < 3 ? t : tp, u, &p, ctx);
          int ic = c < 3 ? (c == 0 ? i : c == 1 ? j : k) : -1;
          int wall = c < 3 && !g->periodic[c] && (ic == 0 || ic == g->n[c]);
          a[ibv_grid_index(g, c, i, j, k)] = c < 3 ? (wall ? 0 : u[c]) : p;
        }
  }
}

/* Max-norm errors: eu = max over components and faces of |u - u_exact(t)|,
 * ep = max |(p - mean p) - (p_exact(tp) - mean p_exact)|. */
static inline void fc_errors(ibv_fluid *fl, fc_exact_fn f, void *ctx, double t, double tp, double *eu, double *ep) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  double e = 0;
  for (int c = 0; c < 3; c++) {
    const double *a = ibv_fluid_velocity(fl, c);
    for (int k = 0; k < ibv_grid_count(g, c, 2); k++)
      for (int j = 0; j < ibv_grid_count(g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(g, c, 0); i++) {
          double x[3], u[3], p;
          fc_point(g, c, i, j, k, x);
          f(x, t, u, &p, ctx);
          e = vh_max(e, fabs(a[ibv_grid_index(g, c, i, j, k)] - u[c]));
        }
  }
  *eu = e;
  const double *pp = ibv_fluid_pressure(fl);
  size_t np = ibv_grid_size(g, IBV_CELL);
  double *pe = malloc(np * sizeof *pe);
  double m = 0, me = 0;
  for (int k = 0; k < g->n[2]; k++)
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++) {
        double x[3], u[3], p;
        fc_point(g, IBV_CELL, i, j, k, x);
        f(x, tp, u, &p, ctx);
        size_t id = ibv_grid_index(g, IBV_CELL, i, j, k);
        pe[id] = p;
        me += p;
        m += pp[id];
      }
  m /= (double)np;
  me /= (double)np;
  e = 0;
  for (size_t id = 0; id < np; id++) e = vh_max(e, fabs((pp[id] - m) - (pe[id] - me)));
  free(pe);
  *ep = e;
}

/* Defaults for a verification run: FFTW_ESTIMATE planning (deterministic plans, no planning
 * time on the many small grids) and $IBV_THREADS threads (default 1: the verification grids
 * are small, and one thread gives reproducible timings on a shared machine; `make bench`
 * measures the threaded speed). */
static inline void fc_params(ibv_fluid_params *p, double rho, double mu, int convection) {
  ibv_fluid_params_default(p);
  p->rho = rho;
  p->mu = mu;
  p->convection = convection;
  const char *th = getenv("IBV_THREADS");
  p->threads = th && atoi(th) > 0 ? atoi(th) : 1;
  p->fft_estimate = 1;
}

/* Die with a message (verification programs only). */
static inline void fc_ok(int st, const ibv_err *err) {
  if (st) {
    fprintf(stderr, "error: %s\n", err->msg);
    exit(2);
  }
}
#endif
