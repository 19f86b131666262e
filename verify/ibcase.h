/* ibcase.h -- small helpers shared by the IB verification programs (header only).
 *
 * ibc_threads()     one OpenMP thread unless OMP_NUM_THREADS is set: the CI
 *                   budget is two cores shared with other programs, and the
 *                   small grids here gain nothing from threads;
 * ibc_fluid()       a fluid on a given grid with FFTW_ESTIMATE planning;
 * ibc_ib()          the IB coupling of a structure to a fluid with a named
 *                   kernel (NULL after a message on stderr);
 * ibc_run()         `steps` IB steps of dt under a constant body force (may
 *                   be NULL), calling each(ctx, t) (may be NULL) after step t;
 *                   0, or 1 after a message on stderr;
 * ibc_umax()        max |u| over the stored faces;
 * ibc_pressure_jump()  mean pressure of the cells farther than `band` inside a
 *                   closed surface minus the mean of those farther than `band`
 *                   outside it, for a surface given by a signed distance
 *                   function (negative inside). */
#ifndef IBV_IBCASE_H
#define IBV_IBCASE_H
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/ibv.h"
#include "fluid/fluid.h"
#include "harness.h"
#include "ib/ibstep.h"
#include "ib/kernel.h"

static inline void ibc_threads(void) {
  if (!getenv("OMP_NUM_THREADS")) omp_set_num_threads(1);
}

static inline ibv_fluid *ibc_fluid(const ibv_grid *g, double rho, double mu, int convection) {
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.rho = rho;
  p.mu = mu;
  p.convection = convection;
  p.fft_estimate = 1;
  p.threads = 1;
  ibv_fluid *fl;
  ibv_err err;
  if (ibv_fluid_create(&fl, g, &p, &err)) {
    fprintf(stderr, "fluid: %s\n", err.msg);
    return NULL;
  }
  return fl;
}

static inline ibv_ib *ibc_ib(ibv_fluid *fl, const ibv_structure *s, const char *kernel) {
  ibv_kernel k;
  ibv_kernel_from_name(kernel, &k, NULL);
  ibv_ib *ib;
  ibv_err err;
  if (ibv_ib_create(&ib, fl, s, &k, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return NULL;
  }
  return ib;
}

static inline int ibc_run(ibv_ib *ib, double dt, int steps, const double body[3], void (*each)(void *ctx, int t),
                          void *ctx) {
  ibv_err err;
  for (int t = 0; t < steps; t++) {
    if (ibv_ib_step(ib, dt, body, &err)) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
    if (each) each(ctx, t);
  }
  return 0;
}

static inline double ibc_umax(ibv_fluid *fl) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  double m = 0;
  for (int c = 0; c < 3; c++) {
    const double *u = ibv_fluid_velocity(fl, c);
    for (size_t q = 0; q < ibv_grid_size(g, c); q++) m = vh_max(m, fabs(u[q]));
  }
  return m;
}

typedef double (*ibc_sdf)(const double x[3], const void *ctx);

static inline double ibc_pressure_jump(ibv_fluid *fl, ibc_sdf phi, const void *ctx, double band) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  const double *p = ibv_fluid_pressure(fl);
  double si = 0, so = 0;
  long ni = 0, no = 0;
  for (int k = 0; k < g->n[2]; k++)
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++) {
        double x[3] = {ibv_grid_coord(g, IBV_CELL, 0, i), ibv_grid_coord(g, IBV_CELL, 1, j),
                       ibv_grid_coord(g, IBV_CELL, 2, k)};
        double d = phi(x, ctx), v = p[ibv_grid_index(g, IBV_CELL, i, j, k)];
        if (d < -band) {
          si += v;
          ni++;
        } else if (d > band) {
          so += v;
          no++;
        }
      }
  return (ni && no) ? si / ni - so / no : NAN;
}
#endif
