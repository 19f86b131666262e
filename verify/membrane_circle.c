/* membrane_circle.c -- verification case "membrane-circle": Laplace's law for a
 * pressurised circular membrane on a 2-D slab.
 *
 * Problem. A circle of radius R = 1/4 in the triply periodic box [0,1]^2 x
 * [0, 4h] (a 2-D slab: four cells in z, fewer than the IB_5 support, so the
 * kernel wraps) is a membrane of 2 Nz rings of markers, h/2 apart in z and
 * about h/2 apart around the circle, joined by linear springs of rest length
 * zero. The fluid (rho = 1, mu = 0.1, Navier-Stokes) starts at rest.
 *
 * Exact solution. The membrane in equilibrium with a fluid at rest: u = 0 and
 * a pressure jump across it given by Laplace's law  [p] = T/R, T the tension
 * (force per length). The springs are scaled so that T = 1 dyn/cm at R = 1/4:
 * [p] = 4 dyn/cm^2. Zero-rest-length springs have tension proportional to
 * length, so as the membrane leaks and shrinks T and R shrink together and
 * T/R stays 4 exactly; the reference is the analytic 4, not the polygon's
 * virtual-work jump sum tau L / (2V) (~ T/(R cos(pi/n_theta)), printed as
 * dp_polygon), whose own polygon error an order check would only measure.
 *
 * What is measured, at t = 0.2 s (dt = 2e-3 s), for IB_4 and IB_5 and
 * h = 1/32, 1/64, 1/128:
 *   [p]   mean pressure of cells more than 3h inside minus the mean of cells
 *         more than 3h outside (the band hides the smeared jump);
 *   |u|   the largest spurious velocity (the exact one is 0);
 *   drift the enclosed-area change per unit time, (A(t) - A(0))/(A(0) t):
 *         the IB membrane leaks because the interpolated velocity field is
 *         not exactly divergence-free.
 * Expected and asserted: [p] = T/R to 2e-4 relative on every grid. The jump
 * error does not converge with h (measured 5.6e-5, 1e-7, 6.5e-6 for IB_4 and
 * 2.2e-5, 9.0e-6, 8.8e-6 for IB_5: a floor set by the unfinished relaxation
 * at t = 0.2 s, not by h), so no order is asserted for it. Spurious velocity
 * and drift are first order in h (the IB method's known O(h) error at a sharp
 * interface; Peskin 2002, Mori 2008): measured slopes 0.81-0.87 (|u|) and
 * 0.96-0.97 (drift); asserted >= 0.7 over the three grids, and the drift on
 * the finest grid <= 1e-3 /s.
 *
 * Output: verify/results/membrane-circle.dat
 *   kernel N h dp dp_exact rel_err umax area_drift_per_s wall_s dp_polygon */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#include "ib/forces.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ibcase.h"

typedef struct circle {
  double xc, yc, R;
} circle;

static double circle_sdf(const double x[3], const void *ctx) {
  const circle *c = ctx;
  return hypot(x[0] - c->xc, x[1] - c->yc) - c->R;
}

typedef struct result {
  double dp, dp_exact, dp_polygon, umax, drift, wall;
} result;

static int run(const char *kname, int N, result *r) {
  double t0 = vh_now(), h = 1.0 / N, dt = 2e-3, tend = 0.2, R = 0.25, T = 1.0;
  int nzc = 4, nz = 2 * nzc;
  ibv_grid g;
  int n[3] = {N, N, nzc}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, 1.0, 0.1, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  /* a generic position: centre off the grid lines */
  circle c = {0.5 + 0.1 * h, 0.5 + 0.3 * h, R};
  int nth = (int)ceil(2 * IBV_PI * R / (0.5 * h));
  double dz = 0.5 * h, L = 2 * R * sin(IBV_PI / nth);
  ibv_structure s;
  if (ibv_shape_rings(&s, c.xc, c.yc, R, nth, nz, 0.25 * h, dz, T * dz / L, 0.0, &err)) return 1;
  ibv_ib *ib = ibc_ib(fl, &s, kname);
  if (!ib) return 1;
  double A0 = ibv_shape_ring_area(s.X, nth, 0);
  if (ibc_run(ib, dt, (int)lround(tend / dt), NULL, NULL, NULL)) return 1;
  const double *X = ibv_ib_positions(ib);
  double A = 0;
  for (int l = 0; l < nz; l++) A += ibv_shape_ring_area(X, nth, l) / nz;
  /* virtual work: [p] = sum tau L / (2 V) = E / V for zero-rest-length springs */
  double E, *F = malloc(3 * s.n * sizeof(double));
  ibv_structure_forces(&s, X, IBV_FORCE_SPRINGS, F, &E, NULL);
  free(F);
  /* the polygon's own virtual-work jump (printed beside, not the reference) */
  r->dp_polygon = 2.0 * E / (2.0 * A * nzc * h);
  /* the reference: Laplace's law T/R with the initial T and R. Zero-rest-length springs have
   * tension proportional to length, so when the membrane shrinks (area drift) T and R shrink
   * together and T(t)/R(t) = T/R0 exactly. */
  r->dp_exact = T / R;
  c.R = sqrt(A / IBV_PI);
  r->dp = ibc_pressure_jump(fl, circle_sdf, &c, 3 * h);
  r->umax = ibc_umax(fl);
  r->drift = (A - A0) / (A0 * tend);
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  r->wall = vh_now() - t0;
  return 0;
}

int main(void) {
  ibc_threads();
  const char *cs = "membrane-circle";
  int full = vh_full_scale();
  int Ns[4] = {32, 64, 128, 256}, nN = full ? 4 : 3;
  const char *kernels[2] = {"IB_4", "IB_5"};
  FILE *tab = vh_table_open(cs, "kernel N h dp dp_exact rel_err umax area_drift_per_s wall_s dp_polygon");
  int ok = 1;
  printf("%-5s %5s %10s %12s %12s %10s %10s %11s %7s\n", "kern", "N", "h", "dp", "dp_exact", "rel_err", "umax",
         "drift/s", "wall_s");
  for (int kk = 0; kk < 2; kk++) {
    double hs[4], um[4], dr[4], worst = 0, wall = 0;
    for (int q = 0; q < nN; q++) {
      result r;
      if (run(kernels[kk], Ns[q], &r)) return 1;
      double rel = fabs(r.dp / r.dp_exact - 1);
      hs[q] = 1.0 / Ns[q];
      um[q] = r.umax;
      dr[q] = fabs(r.drift);
      worst = vh_max(worst, rel);
      wall += r.wall;
      printf("%-5s %5d %10.6f %12.8f %12.8f %10.3e %10.3e %11.3e %7.2f\n", kernels[kk], Ns[q], hs[q], r.dp, r.dp_exact,
             rel, r.umax, r.drift, r.wall);
      if (tab)
        fprintf(tab, "%s %d %.8f %.10f %.10f %.4e %.4e %.4e %.3f %.10f\n", kernels[kk], Ns[q], hs[q], r.dp, r.dp_exact,
                rel, r.umax, r.drift, r.wall, r.dp_polygon);
    }
    char q[96];
    snprintf(q, sizeof q, "%s |[p] R/T - 1| (max over h)", kernels[kk]);
    ok &= vh_check(cs, q, worst, "<= 2e-4", worst <= 2e-4, wall);
    double su = vh_loglog_slope(hs, um, nN), sd = vh_loglog_slope(hs, dr, nN);
    snprintf(q, sizeof q, "%s spurious |u| order", kernels[kk]);
    ok &= vh_check(cs, q, su, ">= 0.7 (first order)", su >= 0.7, wall);
    snprintf(q, sizeof q, "%s area drift order", kernels[kk]);
    ok &= vh_check(cs, q, sd, ">= 0.7 (first order)", sd >= 0.7, wall);
    snprintf(q, sizeof q, "%s area drift/s finest", kernels[kk]);
    ok &= vh_check(cs, q, dr[nN - 1], "<= 1e-3 /s", dr[nN - 1] <= 1e-3, wall);
  }
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
