/* design_loaded.c -- verification of the predicted loaded configuration.
 *
 * The model valve's loaded shape solves, at every unknown mesh point,
 *
 *   0 = p (X_u x X_v) + d/du( S X_u/|X_u| ) + d/dv( T X_v/|X_v| ),
 *   S = alpha |X_u|^2/(|X_u|^2 + a^2),  T = beta |X_v|^2/(|X_v|^2 + b^2),
 *
 * the paper's equilibrium PDE with its decreasing-tension law, discretised by
 * centred differences on [0,1] x [0,1/6] with the annulus and commissures
 * fixed and a tension-free free edge (src/valve/equilibrium.h). We check three
 * things.
 *
 * Case design-jacobian. Newton's method is only quadratic if the Jacobian
 * is the exact derivative of the residual. For a random direction Z the
 * Taylor remainder |F(X + eps Z) - F(X) - eps J Z| must fall like eps^2;
 * a wrong entry anywhere leaves an O(eps) term and the slope drops to 1.
 *
 * Case design-loaded. We solve the standard valve (alpha = 1.6, beta = 0.055
 * times p/0.00477, a = 36 -> 91.6, b = 24, p = 60 mmHg) at N = 48, 96, 192
 * (and 384 with SCALE=full) and compare the Newton iteration counts, the
 * loaded free-edge length and leaflet height, and the link-tension statistics
 * with the independent re-computation in verify/data/
 * model_reference_numbers.txt (copied below). We also check that the last
 * Newton steps converge quadratically: with residuals r_{n-1}, r_n, r_{n+1}
 * near the tolerance, q = log(r_{n+1}/r_n) / log(r_n/r_{n-1}) should be 2.
 *
 * Finally the self-convergence of X: the coarse point (j,k) is the fine
 * point (2j, 2k); the differences between successive N fall at first order
 * (the one-sided free-edge stencil and the kinks at the commissures limit it;
 * paper/model.md §V), which we report and require (order >= 0.8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "valve/equilibrium.h"
#include "valve/loaded.h"

/* Reference numbers (model_reference_numbers.txt). 0 = not given. */
typedef struct reference {
  int N, iterations;
  double free_edge, height;
  double circ[3], radial[3]; /* min, max, mean link force, dyn */
} reference;

static const reference refs[] = {
    {48, 8, 0, 0, {0}, {0}},
    {96, 8, 3.5115, 1.7373, {0}, {0}},
    {192, 9, 3.5044, 1.7387, {1.6490e3, 2.0777e4, 3.9611e3}, {4.6111e1, 2.8438e3, 5.6369e2}},
    {384, 9, 3.5006, 1.7429, {8.1544e2, 1.3025e4, 2.0241e3}, {1.3384e1, 1.5592e3, 2.8100e2}},
};

/* Reference self-convergence differences (L1 du^2, L2 du, Linf) for N -> 2N. */
static const double ref_selfconv[3][4] = {
    {48, 3.373e-3, 6.096e-3, 2.192e-2},
    {96, 1.525e-3, 2.727e-3, 1.037e-2},
    {192, 6.735e-4, 1.301e-3, 5.382e-3},
};

static int check_rel(const char *cs, const char *what, double got, double want, double tol, double wall) {
  char bound[64];
  snprintf(bound, sizeof bound, "rel <= %g vs %.5g", tol, want);
  double rel = fabs(got - want) / fabs(want);
  return vh_check(cs, what, got, bound, rel <= tol, wall);
}

static int jacobian_case(void) {
  const char *cs = "design-jacobian";
  double t0 = vh_now();
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = 48;
  ibv_leaflet lf;
  ibv_err e;
  if (ibv_leaflet_create(&lf, &p, &e)) {
    fprintf(stderr, "%s\n", e.msg);
    return 0;
  }
  int n = 3 * lf.n_unknown_points;
  long nnz = ibv_equilibrium_nnz(&lf);
  int *Ti = malloc(sizeof(int) * (size_t)nnz), *Tj = malloc(sizeof(int) * (size_t)nnz);
  double *Tx = malloc(sizeof(double) * (size_t)nnz), *x = malloc(sizeof(double) * n);
  double *z = malloc(sizeof(double) * n), *xe = malloc(sizeof(double) * n), *F = malloc(sizeof(double) * n);
  double *Fe = malloc(sizeof(double) * n), *Jz = calloc((size_t)n, sizeof(double));
  /* at the initial guess, a random direction with entries in [0,1) */
  ibv_leaflet_get_unknowns(&lf, x);
  srand(76599);
  for (int i = 0; i < n; i++) z[i] = rand() / (RAND_MAX + 1.0);
  ibv_equilibrium_residual(&lf, F);
  long nt = ibv_equilibrium_jacobian(&lf, Ti, Tj, Tx);
  for (long t = 0; t < nt; t++) Jz[Ti[t]] += Tx[t] * z[Tj[t]];
  FILE *tab = vh_table_open(cs, "eps remainder local_slope wall_s");
  printf("\n  Taylor test at N = 48 (%d unknowns)\n  %-8s %-14s %s\n", n, "eps", "remainder", "slope");
  enum { NE = 7 };
  double eps[NE], rem[NE];
  for (int q = 0; q < NE; q++) {
    eps[q] = pow(10.0, -1 - q);
    for (int i = 0; i < n; i++) xe[i] = x[i] + eps[q] * z[i];
    ibv_leaflet_set_unknowns(&lf, xe);
    ibv_equilibrium_residual(&lf, Fe);
    double s = 0;
    for (int i = 0; i < n; i++) s += pow(Fe[i] - F[i] - eps[q] * Jz[i], 2);
    rem[q] = sqrt(s);
    double slope = q ? log(rem[q - 1] / rem[q]) / log(eps[q - 1] / eps[q]) : NAN;
    printf("  %-8.0e %-14.4e %.3f\n", eps[q], rem[q], slope);
    if (tab) fprintf(tab, "%.1e %.6e %.4f %.3f\n", eps[q], rem[q], slope, vh_now() - t0);
  }
  if (tab) fclose(tab);
  double slope = vh_loglog_slope(eps, rem, NE);
  int ok = vh_check(cs, "taylor_slope_eps1e-1..1e-7", slope, "2 +- 0.1", fabs(slope - 2) <= 0.1, vh_now() - t0);
  free(Ti);
  free(Tj);
  free(Tx);
  free(x);
  free(z);
  free(xe);
  free(F);
  free(Fe);
  free(Jz);
  ibv_leaflet_free(&lf);
  return ok;
}

/* Differences between coarse N and fine 2N, coarse (j,k) = fine (2j,2k),
 * as norms of the stacked vector of coordinate differences (L1 du^2, L2 du, Linf). */
static void selfconv(const ibv_leaflet *c, const ibv_leaflet *f, double norms[3]) {
  double l1 = 0, l2 = 0, linf = 0;
  for (int k = 0; k < c->K; k++)
    for (int j = 0; j < c->N; j++) {
      const double *a = c->X + 3 * ibv_pt(c, j, k), *b = f->X + 3 * ibv_pt(f, 2 * j, 2 * k);
      for (int q = 0; q < 3; q++) {
        double d = fabs(a[q] - b[q]);
        l1 += d;
        l2 += d * d;
        linf = vh_max(linf, d);
      }
    }
  norms[0] = l1 * c->du * c->du;
  norms[1] = sqrt(l2) * c->du;
  norms[2] = linf;
}

static int loaded_case(void) {
  const char *cs = "design-loaded";
  int nN = vh_full_scale() ? 4 : 3, ok = 1;
  ibv_loaded d[4];
  double wall[4], t_all = vh_now();
  printf("\n  %-5s %-9s %-6s %-12s %-10s %-10s %-8s\n", "N", "unknowns", "iters", "|F| final", "free edge", "height",
         "wall s");
  for (int i = 0; i < nN; i++) {
    ibv_loaded_params p;
    ibv_loaded_params_default(&p);
    p.N = refs[i].N;
    ibv_err e;
    double t0 = vh_now();
    if (ibv_loaded_solve(&d[i], &p, NULL, &e)) {
      fprintf(stderr, "N = %d: %s\n", p.N, e.msg);
      vh_check(cs, "newton_converged", 0, "= 1", 0, vh_now() - t0);
      return 0;
    }
    wall[i] = vh_now() - t0;
    const ibv_newton_report *r = &d[i].newton;
    printf("  %-5d %-9d %-6d %-12.3e %-10.5f %-10.5f %-8.3f\n", p.N, r->n_unknowns, r->iterations,
           r->residual[r->iterations], d[i].free_edge, d[i].height, wall[i]);
  }
  FILE *tab = vh_table_open(cs,
                            "N du unknowns iterations final_residual free_edge height "
                            "L1_diff_to_2N L2_diff_to_2N Linf_diff_to_2N observed_order_L1 wall_s");
  double norms[4][3] = {{0}};
  for (int i = 0; i + 1 < nN; i++) {
    selfconv(&d[i].leaflet, &d[i + 1].leaflet, norms[i]);
    vh_error_time(cs, refs[i].N, norms[i][0], wall[i]);
  }
  printf("\n  self-convergence of X (coarse (j,k) vs fine (2j,2k))\n  %-9s %-11s %-11s %-11s %s\n", "N,2N", "L1 du^2",
         "L2 du", "Linf", "order(L1)");
  for (int i = 0; i < nN; i++) {
    const ibv_newton_report *r = &d[i].newton;
    double order = (i >= 1 && i + 1 < nN) ? log(norms[i - 1][0] / norms[i][0]) / log(2.0) : NAN;
    if (i + 1 < nN)
      printf("  %3d,%-5d %-11.4e %-11.4e %-11.4e %.3f\n", refs[i].N, 2 * refs[i].N, norms[i][0], norms[i][1],
             norms[i][2], order);
    if (tab)
      fprintf(tab, "%d %.6e %d %d %.4e %.6f %.6f %.6e %.6e %.6e %.4f %.3f\n", refs[i].N, 1.0 / refs[i].N, r->n_unknowns,
              r->iterations, r->residual[r->iterations], d[i].free_edge, d[i].height, norms[i][0], norms[i][1],
              norms[i][2], order, wall[i]);
  }
  if (tab) fclose(tab);
  /* the Newton histories, for the convergence figure */
  FILE *hist = vh_table_open("design-loaded-newton", "N iteration residual_dyn step_factor");
  for (int i = 0; hist && i < nN; i++) {
    const ibv_newton_report *r = &d[i].newton;
    for (int it = 0; it <= r->iterations; it++)
      fprintf(hist, "%d %d %.6e %g\n", refs[i].N, it, r->residual[it], it ? r->step[it - 1] : 0.0);
    fprintf(hist, "\n\n");
  }
  if (hist) fclose(hist);
  printf("\n");
  for (int i = 0; i < nN; i++) {
    const reference *rf = &refs[i];
    const ibv_newton_report *r = &d[i].newton;
    char q[96], bound[64];
    snprintf(q, sizeof q, "iterations_N%d", rf->N);
    snprintf(bound, sizeof bound, "= %d", rf->iterations);
    ok &= vh_check(cs, q, r->iterations, bound, r->iterations == rf->iterations, wall[i]);
    /* quadratic convergence: the step that first crosses the tolerance */
    int n = 1;
    while (n + 1 <= r->iterations && r->residual[n + 1] >= d[i].params.tol) n++;
    if (n + 1 <= r->iterations && n >= 1) {
      double order = log(r->residual[n + 1] / r->residual[n]) / log(r->residual[n] / r->residual[n - 1]);
      snprintf(q, sizeof q, "newton_order_N%d", rf->N);
      ok &= vh_check(cs, q, order, ">= 1.8", order >= 1.8, wall[i]);
    }
    if (rf->free_edge > 0) {
      snprintf(q, sizeof q, "free_edge_cm_N%d", rf->N);
      ok &= check_rel(cs, q, d[i].free_edge, rf->free_edge, 1e-4, wall[i]);
      snprintf(q, sizeof q, "height_cm_N%d", rf->N);
      ok &= check_rel(cs, q, d[i].height, rf->height, 1e-4, wall[i]);
    }
    if (rf->circ[0] > 0) {
      const char *names[3] = {"min", "max", "mean"};
      double c[3] = {d[i].circ_tension.min, d[i].circ_tension.max, d[i].circ_tension.mean};
      double rr[3] = {d[i].radial_tension.min, d[i].radial_tension.max, d[i].radial_tension.mean};
      for (int s = 0; s < 3; s++) {
        snprintf(q, sizeof q, "circ_tension_%s_N%d", names[s], rf->N);
        ok &= check_rel(cs, q, c[s], rf->circ[s], 1e-4, wall[i]);
        snprintf(q, sizeof q, "radial_tension_%s_N%d", names[s], rf->N);
        ok &= check_rel(cs, q, rr[s], rf->radial[s], 1e-4, wall[i]);
      }
    }
  }
  for (int i = 0; i + 1 < nN; i++) {
    char q[96];
    snprintf(q, sizeof q, "selfconv_L1_N%d_%d", refs[i].N, 2 * refs[i].N);
    ok &= check_rel(cs, q, norms[i][0], ref_selfconv[i][1], 2e-3, wall[i + 1]);
    snprintf(q, sizeof q, "selfconv_Linf_N%d_%d", refs[i].N, 2 * refs[i].N);
    ok &= check_rel(cs, q, norms[i][2], ref_selfconv[i][3], 2e-3, wall[i + 1]);
  }
  for (int i = 1; i + 1 < nN; i++) {
    double order = log(norms[i - 1][0] / norms[i][0]) / log(2.0);
    char q[96];
    snprintf(q, sizeof q, "selfconv_order_L1_N%d", refs[i].N);
    ok &= vh_check(cs, q, order, ">= 0.8 (first order)", order >= 0.8, vh_now() - t_all);
  }
  for (int i = 0; i < nN; i++) ibv_loaded_free(&d[i]);
  return ok;
}

int main(void) {
  ibv_keep_freed_memory(); /* the factorisations reuse freed memory (ibv.h) */
  int ok = jacobian_case();
  ok &= loaded_case();
  return ok ? 0 : 1;
}
