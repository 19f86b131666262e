/* kernels.c -- verification case "kernels": the regularised deltas and the
 * spreading/interpolation pair built on them.
 *
 * What is verified, for every kernel phi of kernel.h (IB_3, IB_4, IB_5, IB_6,
 * B-splines of order 3-6), over many random shifts s (d = s - j):
 *   sum_j phi(d) = 1,  sum_j d phi(d) = 0                  (all kernels)
 *   sum_j d^2 phi(d) = m2,  sum_j phi(d)^2 = C              (where constant:
 *       IB_5: m2 = K = (38 - sqrt 69)/60 = 0.494890, C = 0.392548  [paper/model.md §S4];
 *       IB_6: m2 = 59/60 - sqrt(29)/20, C from continuity;  IB_4: C = 3/8;
 *       IB_3: C = 1/2;  B-spline of order n: m2 = n/12)
 *   phi(-r) = phi(r) and phi = 0 for |r| >= w/2.
 * Non-constant moments are tabulated as their range over s: that range is
 * the kernel's departure from translation invariance at that order.
 * Then, on a 12 x 10 x 14 grid with no-slip walls in x, y and periodic z
 * (the paper's layout) and on a 3-cell slab in z:
 *   adjointness  |<J u, F> - h^3 <u, S F>| / sum |U F|  for random u, F;
 *   linear exactness  max |J u - u(X)|  for u linear, markers inside;
 *   conservation  |h^3 sum S F - sum F|  on a periodic box.
 * Failure: any identity above off by more than 1e-12 (1e-6 for the printed
 * 6-digit IB_5 constant), or any spreading identity off by more than 1e-12
 * relative.
 *
 * Output: verify/results/kernels.dat, one row per kernel. */
#include <math.h>
#include <stdlib.h>

#include "harness.h"
#include "ib/kernel.h"
#include "ib/spread.h"

static double urand(unsigned *s) {
  *s = *s * 1664525u + 1013904223u;
  return (*s >> 8) / 16777216.0;
}

typedef struct moments {
  double e0, e1, m2lo, m2hi, sqlo, sqhi, sym, supp;
} moments;

static moments kernel_moments(const ibv_kernel *k, int nshift) {
  moments r = {0, 0, 1e300, -1e300, 1e300, -1e300, 0, 0};
  unsigned seed = 1u;
  for (int t = 0; t < nshift; t++) {
    double s = 200.0 * urand(&seed) - 100.0;
    int f;
    double w[IBV_KERNEL_MAXW], m0 = 0, m1 = 0, m2 = 0, sq = 0;
    ibv_kernel_weights(k, s, &f, w);
    for (int m = 0; m < k->width; m++) {
      double d = s - (f + m);
      m0 += w[m];
      m1 += d * w[m];
      m2 += d * d * w[m];
      sq += w[m] * w[m];
      r.sym = vh_max(r.sym, fabs(ibv_kernel_phi(k, d) - ibv_kernel_phi(k, -d)));
    }
    r.supp = vh_max(r.supp, fabs(ibv_kernel_phi(k, s - (f - 1))) + fabs(ibv_kernel_phi(k, s - (f + k->width))));
    r.e0 = vh_max(r.e0, fabs(m0 - 1.0));
    r.e1 = vh_max(r.e1, fabs(m1));
    r.m2lo = vh_min(r.m2lo, m2);
    r.m2hi = vh_max(r.m2hi, m2);
    r.sqlo = vh_min(r.sqlo, sq);
    r.sqhi = vh_max(r.sqhi, sq);
  }
  return r;
}

/* The three spreading identities on one grid for one kernel. */
static void spread_identities(const ibv_kernel *k, const ibv_grid *g, double *adj, double *lin,
                              double *cons) {
  unsigned seed = 3u;
  enum { NM = 400 };
  double *u[3], *f[3], X[3 * NM], F[3 * NM], U[3 * NM];
  for (int c = 0; c < 3; c++) {
    u[c] = malloc(ibv_grid_size(g, c) * sizeof(double));
    f[c] = calloc(ibv_grid_size(g, c), sizeof(double));
    for (size_t q = 0; q < ibv_grid_size(g, c); q++) u[c][q] = 2 * urand(&seed) - 1;
  }
  for (int m = 0; m < 3 * NM; m++) {
    int d = m % 3;
    X[m] = g->lo[d] + g->n[d] * g->h * urand(&seed);
    F[m] = 2 * urand(&seed) - 1;
  }
  ibv_interp_velocity(g, k, (const double *const *)u, NM, X, U, NULL);
  ibv_spread_force(g, k, NM, X, F, f, NULL);
  double lhs = 0, rhs = 0, sc = 0, h3 = g->h * g->h * g->h;
  for (int m = 0; m < 3 * NM; m++) {
    lhs += U[m] * F[m];
    sc += fabs(U[m] * F[m]);
  }
  for (int c = 0; c < 3; c++)
    for (size_t q = 0; q < ibv_grid_size(g, c); q++) rhs += u[c][q] * f[c][q] * h3;
  *adj = fabs(lhs - rhs) / sc;
  /* linear field, markers with the support inside (needs n > w + 2 along walls) */
  *lin = 0;
  for (int c = 0; c < 3; c++)
    for (int kk = 0; kk < ibv_grid_count(g, c, 2); kk++)
      for (int j = 0; j < ibv_grid_count(g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(g, c, 0); i++)
          u[c][ibv_grid_index(g, c, i, j, kk)] = 1.0 + c + 2.0 * ibv_grid_coord(g, c, 0, i) -
                                                 ibv_grid_coord(g, c, 1, j) +
                                                 0.5 * ibv_grid_coord(g, c, 2, kk);
  int inside = 1;
  for (int d = 0; d < 3; d++) inside &= g->n[d] >= 2 * 3 + 2;
  if (inside) {
    for (int m = 0; m < 3 * NM; m++) {
      int d = m % 3;
      X[m] = g->lo[d] + (3.0 + (g->n[d] - 6.0) * urand(&seed)) * g->h;
    }
    ibv_interp_velocity(g, k, (const double *const *)u, NM, X, U, NULL);
    for (int m = 0; m < NM; m++)
      for (int c = 0; c < 3; c++)
        *lin = vh_max(*lin, fabs(U[3 * m + c] - (1.0 + c + 2.0 * X[3 * m] - X[3 * m + 1] +
                                               0.5 * X[3 * m + 2])));
  }
  /* conservation on the same grid made periodic */
  ibv_grid gp = *g;
  for (int d = 0; d < 3; d++) gp.periodic[d] = 1;
  double *fp[3], tot[3] = {0, 0, 0};
  for (int c = 0; c < 3; c++) fp[c] = calloc(ibv_grid_size(&gp, c), sizeof(double));
  for (int m = 0; m < 3 * NM; m++) tot[m % 3] += F[m];
  ibv_spread_force(&gp, k, NM, X, F, fp, NULL);
  *cons = 0;
  for (int c = 0; c < 3; c++) {
    double s = 0;
    for (size_t q = 0; q < ibv_grid_size(&gp, c); q++) s += fp[c][q] * h3;
    *cons = vh_max(*cons, fabs(s - tot[c]));
    free(fp[c]);
    free(u[c]);
    free(f[c]);
  }
}

int main(void) {
  const char *cs = "kernels";
  int nshift = vh_full_scale() ? 200000 : 20000;
  FILE *tab = vh_table_open(cs, "kernel width sum1_err mom1_err m2_min m2_max sumsq_min sumsq_max "
                                "sym_err adj_box adj_slab lin_err cons_err wall_s");
  int ok = 1;
  ibv_grid box, slab;
  int nb[3] = {12, 10, 14}, ns[3] = {12, 10, 3}, per[3] = {0, 0, 1};
  double lo[3] = {-0.6, -0.5, 0.0};
  ibv_grid_init(&box, nb, 0.1, lo, per, NULL);
  ibv_grid_init(&slab, ns, 0.1, lo, per, NULL);
  for (int id = 0; id < IBV_KERNEL_COUNT; id++) {
    double t0 = vh_now();
    ibv_kernel k;
    ibv_kernel_from_id(id, &k, NULL);
    ibv_kernel_info in = ibv_kernel_get_info(&k);
    moments r = kernel_moments(&k, nshift);
    double adj_b, adj_s, lin, cons, lin_s, cons_s;
    spread_identities(&k, &box, &adj_b, &lin, &cons);
    spread_identities(&k, &slab, &adj_s, &lin_s, &cons_s);
    double wall = vh_now() - t0;
    if (tab)
      fprintf(tab, "%s %d %.3e %.3e %.12f %.12f %.12f %.12f %.3e %.3e %.3e %.3e %.3e %.3f\n",
              k.name, k.width, r.e0, r.e1, r.m2lo, r.m2hi, r.sqlo, r.sqhi, r.sym, adj_b, adj_s,
              lin, vh_max(cons, cons_s), wall);
    char q[128];
    snprintf(q, sizeof q, "%s sum phi - 1", k.name);
    ok &= vh_check(cs, q, r.e0, "<= 1e-13", r.e0 <= 1e-13, wall);
    snprintf(q, sizeof q, "%s first moment", k.name);
    ok &= vh_check(cs, q, r.e1, "<= 1e-13", r.e1 <= 1e-13, wall);
    if (!isnan(in.m2)) {
      double e = vh_max(fabs(r.m2lo - in.m2), fabs(r.m2hi - in.m2));
      snprintf(q, sizeof q, "%s second moment - %.6f", k.name, in.m2);
      ok &= vh_check(cs, q, e, "<= 1e-12", e <= 1e-12, wall);
    }
    if (!isnan(in.sumsq)) {
      double e = vh_max(fabs(r.sqlo - in.sumsq), fabs(r.sqhi - in.sumsq));
      double tol = id == IBV_KERNEL_IB5 ? 1e-6 : 1e-12;
      snprintf(q, sizeof q, "%s sum phi^2 - %.6f", k.name, in.sumsq);
      ok &= vh_check(cs, q, e, tol == 1e-6 ? "<= 1e-6" : "<= 1e-12", e <= tol, wall);
    }
    snprintf(q, sizeof q, "%s symmetry+support", k.name);
    ok &= vh_check(cs, q, r.sym + r.supp, "<= 1e-14", r.sym + r.supp <= 1e-14, wall);
    double adj = vh_max(adj_b, adj_s);
    snprintf(q, sizeof q, "%s adjoint <Ju,F>-h^3<u,SF>", k.name);
    ok &= vh_check(cs, q, adj, "<= 1e-13 rel", adj <= 1e-13, wall);
    snprintf(q, sizeof q, "%s linear field exact", k.name);
    ok &= vh_check(cs, q, lin, "<= 1e-12", lin <= 1e-12, wall);
    snprintf(q, sizeof q, "%s h^3 sum SF - sum F", k.name);
    ok &= vh_check(cs, q, vh_max(cons, cons_s), "<= 1e-12", vh_max(cons, cons_s) <= 1e-12, wall);
  }
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
