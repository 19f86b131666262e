/* grid_artifact_layers.c -- verification case "grid-artifact-layers": why the
 * valve's rigid partition is three layers thick.
 *
 * Problem. A duct with no-slip walls at x = 0 and x = 1, periodic in y (a
 * 4-cell slab) and in z (length 2), is closed by a flat membrane spanning it
 * at z = 1, which lies on a grid plane (the grid-aligned case, as the
 * valve's partition is). The membrane is a lattice of markers h/2 apart,
 * each tied to its own position by a target spring. A uniform body force
 * f_z = dp / L_z drives the fluid; on a z-periodic domain it is the same as a
 * pressure difference dp = 10 dyn/cm^2 across the membrane (paper/model.md §S5), which
 * the membrane must hold. Fluid rho = 0.1, mu = 1 (a fast viscous time
 * W^2 rho/mu = 0.1 s), IB_5, dt = 2e-4 s, to t = 0.3 s.
 *
 * Compared: one layer with target stiffness kt per marker, and three layers
 * 0.5h apart (z = 1, 1 - h/2, 1 - h) with kt/3 each (the stiffness split, as
 * in the valve model: paper/model.md §C8 divides every stiffness by 3).
 *
 * Measured. The leak is the flux through the membrane relative to the
 * membrane: Q_leak = Q - A dZ/dt, Q the volume flux through a plane of
 * w-faces far from the membrane (the same through every plane: the domain is
 * periodic and incompressible), Z the mean marker displacement and A the
 * duct cross-section; averaged over the last 10% of the run. It is reported
 * also relative to the unobstructed Poiseuille flux Q_P = f_z W^3 / (12 mu)
 * per unit width. The spurious velocity is max |u| at the end (an ideal
 * impermeable membrane would leave u -> 0 everywhere).
 * Expected: the leak falls with h, and three layers leak less than one
 * (Q_leak(3)/Q_leak(1) < 1 at every h) -- the check. A leak far below Q_P
 * (< 1e-2 Q_P) shows the membrane holds the pressure at all.
 *
 * Output: verify/results/grid-artifact-layers.dat
 *   N h layers leak_flux leak_over_poiseuille umax max_disp_over_h wall_s */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ibcase.h"

typedef struct result {
  double leak, leak_rel, umax, disp, wall;
} result;

/* The leak measurement after every step: the flux Q through the plane
 * z = N/2 h and the mean marker displacement Z; over the last 10% of the
 * steps the flux relative to the membrane is integrated. */
typedef struct leak_meter {
  ibv_fluid *fl;
  ibv_ib *ib;
  const ibv_grid *g;
  const ibv_structure *s;
  int N, Ny, steps;
  double h, dt, A, Zprev, Qint, tint;
} leak_meter;

static void measure_leak(void *ctx, int t) {
  leak_meter *m = ctx;
  const double *w = ibv_fluid_velocity(m->fl, 2), *X = ibv_ib_positions(m->ib);
  double Q = 0, Z = 0, h = m->h;
  for (int j = 0; j < m->Ny; j++)
    for (int i = 0; i < m->N; i++) Q += w[ibv_grid_index(m->g, 2, i, j, m->N / 2)] * h * h;
  for (size_t q = 0; q < m->s->n; q++) Z += (X[3 * q + 2] - m->s->X[3 * q + 2]) / m->s->n;
  if (t >= m->steps - m->steps / 10) {
    m->Qint += Q * m->dt - m->A * (Z - m->Zprev);
    m->tint += m->dt;
  }
  m->Zprev = Z;
}

static int run(int N, int layers, result *r) {
  double t0 = vh_now(), h = 1.0 / N, dt = 2e-4, tend = 0.3, mu = 1.0, dp = 10.0, kt = 20.0;
  int Ny = 4;
  ibv_grid g;
  int n[3] = {N, Ny, 2 * N}, per[3] = {0, 1, 1};
  double lo[3] = {0, 0, 0}, Lz = 2.0, W = 1.0, A = W * Ny * h;
  ibv_err err;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, 0.1, mu, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  double ds = 0.5 * h;
  ibv_structure s;
  if (ibv_shape_sheet(&s, 0.5 * ds, 0.5 * ds, 2 * N, 2 * Ny, ds, 1.0, layers, -0.5 * h, kt / layers, &err)) return 1;
  ibv_ib *ib = ibc_ib(fl, &s, "IB_5");
  if (!ib) return 1;
  double body[3] = {0, 0, dp / Lz};
  leak_meter lm = {fl, ib, &g, &s, N, Ny, (int)lround(tend / dt), h, dt, A, 0, 0, 0};
  if (ibc_run(ib, dt, lm.steps, body, measure_leak, &lm)) return 1;
  const double *X = ibv_ib_positions(ib);
  r->disp = 0;
  for (size_t m = 0; m < s.n; m++) r->disp = vh_max(r->disp, fabs(X[3 * m + 2] - s.X[3 * m + 2]) / h);
  r->leak = lm.Qint / lm.tint;
  r->leak_rel = r->leak / ((dp / Lz) * W * W * W / (12 * mu) * Ny * h);
  r->umax = ibc_umax(fl);
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  r->wall = vh_now() - t0;
  return 0;
}

int main(void) {
  ibc_threads();
  const char *cs = "grid-artifact-layers";
  int Ns[3] = {16, 32, 64}, nN = vh_full_scale() ? 3 : 2;
  FILE *tab = vh_table_open(cs, "N h layers leak_flux leak_over_poiseuille umax max_disp_over_h wall_s");
  int ok = 1;
  printf("%4s %9s %6s %12s %12s %10s %10s %7s\n", "N", "h", "layers", "leak", "leak/Q_P", "umax", "disp/h", "wall_s");
  for (int q = 0; q < nN; q++) {
    result r[2];
    int L[2] = {1, 3};
    for (int v = 0; v < 2; v++) {
      if (run(Ns[q], L[v], &r[v])) return 1;
      printf("%4d %9.6f %6d %12.4e %12.4e %10.3e %10.3e %7.2f\n", Ns[q], 1.0 / Ns[q], L[v], r[v].leak, r[v].leak_rel,
             r[v].umax, r[v].disp, r[v].wall);
      if (tab)
        fprintf(tab, "%d %.8f %d %.6e %.6e %.6e %.6e %.3f\n", Ns[q], 1.0 / Ns[q], L[v], r[v].leak, r[v].leak_rel,
                r[v].umax, r[v].disp, r[v].wall);
    }
    char name[96];
    double ratio = r[1].leak / r[0].leak, wall = r[0].wall + r[1].wall;
    snprintf(name, sizeof name, "N=%d leak 3 layers / 1 layer", Ns[q]);
    ok &= vh_check(cs, name, ratio, "< 1, both leaks > 0", ratio < 1.0 && r[0].leak > 0 && r[1].leak > 0, wall);
    snprintf(name, sizeof name, "N=%d umax 3 layers / 1 layer", Ns[q]);
    vh_check(cs, name, r[1].umax / r[0].umax, "(reported)", 1, wall);
    snprintf(name, sizeof name, "N=%d leak/Poiseuille 1 layer", Ns[q]);
    ok &= vh_check(cs, name, r[0].leak_rel, "in (0, 1e-2)", r[0].leak_rel > 0 && r[0].leak_rel < 1e-2, wall);
  }
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
