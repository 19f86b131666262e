/* translation_invariance.c -- verification case "translation-invariance".
 *
 * Problem. On the triply periodic slab [0,1]^2 x [0, 4h], h = 1/32, an
 * elliptical membrane (semi-axes 0.3 and 0.2, zero-rest-length linear
 * springs, tension about 1 dyn/cm, markers about h/2 apart, 8 rings in z)
 * relaxes towards a circle in a fluid with rho = 1, mu = 0.1, for 40 steps of
 * dt = 2e-3 s. The same run is repeated with the whole structure shifted by
 * a vector d.
 *
 * Exact statement. The continuous problem is translation invariant, and so
 * is the discrete one for d a whole number of cells along periodic axes: the
 * grid, the operators and the kernel weights all map onto themselves, so
 *     X_d(t) - d = X_0(t)   to round-off.
 * For fractional shifts the discrete problem is not invariant: the kernel's
 * weights depend on where a marker sits within a cell (the moments that are
 * not constant, kernels.dat), and the difference
 *     D(d) = max_m |X_d(t) - d - X_0(t)| / h
 * measures the kernel's departure from translation invariance. It is
 * tabulated per kernel, maximised over ten fractional shifts; kernels with
 * a constant sum of squares and more moment conditions (IB_5, IB_6) are
 * expected to do better than IB_3 and the B-splines. The spread of the final
 * enclosed area over the fractional shifts is tabulated beside D (not
 * asserted).
 * Failure: D > 1e-9 for an integer shift (any kernel), or D > 0.05 for a
 * fractional one (a gross error, not a property).
 *
 * Output: verify/results/translation-invariance.dat
 *   kernel D_integer D_fractional_max area_spread_rel wall_s */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ibcase.h"

enum { NTH = 120, NZ = 8 };

/* Run from the ellipse shifted by d; X (NTH*NZ x 3) receives X(t) - d, *area the mean ring area. */
static int run(const ibv_kernel *k, const double d[3], double *X, double *area) {
  int N = 32;
  double h = 1.0 / N, dt = 2e-3, a = 0.3, b = 0.2, T = 1.0;
  ibv_grid g;
  int n[3] = {N, N, 4}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, 1.0, 0.1, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  ibv_structure s;
  double dz = 0.5 * h, L = 2 * IBV_PI * 0.25 / NTH;
  if (ibv_shape_rings(&s, 0.5, 0.5, 1.0, NTH, NZ, 0.3 * h, dz, T * dz / L, 0.0, &err)) return 1;
  for (size_t m = 0; m < s.n; m++) { /* unit circle -> ellipse, then shift */
    s.X[3 * m] = 0.5 + 0.013 + a * (s.X[3 * m] - 0.5) + d[0];
    s.X[3 * m + 1] = 0.5 + 0.007 + b * (s.X[3 * m + 1] - 0.5) + d[1];
    s.X[3 * m + 2] += d[2];
  }
  ibv_ib *ib;
  if (ibv_ib_create(&ib, fl, &s, k, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  for (int t = 0; t < 40; t++)
    if (ibv_ib_step(ib, dt, NULL, &err)) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
  const double *Y = ibv_ib_positions(ib);
  for (size_t m = 0; m < s.n; m++)
    for (int c = 0; c < 3; c++) X[3 * m + c] = Y[3 * m + c] - d[c];
  *area = 0;
  for (int l = 0; l < NZ; l++) *area += ibv_shape_ring_area(X, NTH, l) / NZ;
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  return 0;
}

static double maxdiff(const double *A, const double *B, double h) {
  double m = 0;
  for (int q = 0; q < 3 * NTH * NZ; q++) m = vh_max(m, fabs(A[q] - B[q]) / h);
  return m;
}

int main(void) {
  ibc_threads();
  const char *cs = "translation-invariance";
  const double h = 1.0 / 32;
  FILE *tab = vh_table_open(cs, "kernel D_integer D_fractional_max area_spread_rel wall_s");
  int ok = 1;
  double *X0 = malloc(3 * NTH * NZ * sizeof(double)), *X1 = malloc(3 * NTH * NZ * sizeof(double));
  printf("%-10s %12s %14s %14s %7s\n", "kernel", "D_integer", "D_frac_max", "area_spread", "wall_s");
  for (int id = 0; id < IBV_KERNEL_COUNT; id++) {
    double t0 = vh_now();
    ibv_kernel k;
    ibv_kernel_from_id(id, &k, NULL);
    double zero[3] = {0, 0, 0}, A0, A1;
    if (run(&k, zero, X0, &A0)) return 1;
    double di[3] = {3 * h, -5 * h, 1 * h};
    if (run(&k, di, X1, &A1)) return 1;
    double Dint = maxdiff(X0, X1, h), Dfrac = 0, Amin = A0, Amax = A0;
    for (int q = 1; q <= 10; q++) { /* fractional shifts along x, and along a diagonal */
      double f = 0.1 * q - 0.05;
      double df[3] = {f * h, (q % 2 ? 0.37 * f : 0.0) * h, (q % 3 ? 0.0 : 0.5) * h};
      if (run(&k, df, X1, &A1)) return 1;
      Dfrac = vh_max(Dfrac, maxdiff(X0, X1, h));
      Amin = vh_min(Amin, A1);
      Amax = vh_max(Amax, A1);
    }
    double wall = vh_now() - t0, Asp = (Amax - Amin) / A0;
    printf("%-10s %12.3e %14.3e %14.3e %7.2f\n", k.name, Dint, Dfrac, Asp, wall);
    if (tab) fprintf(tab, "%s %.4e %.4e %.4e %.3f\n", k.name, Dint, Dfrac, Asp, wall);
    char q[96];
    snprintf(q, sizeof q, "%s integer shift max|dX|/h", k.name);
    ok &= vh_check(cs, q, Dint, "<= 1e-9", Dint <= 1e-9, wall);
    snprintf(q, sizeof q, "%s fractional shift max|dX|/h", k.name);
    ok &= vh_check(cs, q, Dfrac, "<= 0.05 (tabulated)", Dfrac <= 0.05, wall);
  }
  free(X0);
  free(X1);
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
