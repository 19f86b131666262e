/* kernels.c -- verification case "kernels": the regularised deltas and the
 * spreading/interpolation pair built on them.
 *
 * What is verified, for every kernel phi of kernel.h (IB_3, IB_4, IB_5, IB_6,
 * B-splines of order 3-6), over many random shifts s (d = s - j):
 *   sum_j phi(d) = 1,  sum_j d phi(d) = 0                  (all kernels)
 *   phi(-r) = phi(r) and phi = 0 for |r| >= w/2.
 * The library builds some kernels *from* their moment conditions (IB_6's
 * weights solve the six linear conditions, then the sum of squares), so a
 * moment equal to the constant the construction imposes proves little. The
 * references here are independent of the library's construction:
 *   - pointwise, against the published closed forms, written out below from
 *     the papers (not from src/ib/kernel.c):
 *       IB_4  Peskin, Acta Numerica 2002, eq. (6.27):
 *             phi = (3 - 2|r| + sqrt(1 + 4|r| - 4r^2))/8        |r| <= 1,
 *                   (5 - 2|r| - sqrt(-7 + 12|r| - 4r^2))/8      1 <= |r| <= 2;
 *       IB_6  Bao, Kaye & Peskin, JCP 316 (2016) 139, eqs. (9)-(13) (arXiv
 *             1505.07529): for r in [0,1], phi(r-3) solves
 *             28 q^2 + beta q + gamma = 0 with
 *             beta  = 9/4 - 3/2 (K + r^2) + (22/3 - 7K) r - 7/3 r^3,
 *             gamma = 1/4 [ (161/36 - 59/6 K + 5K^2) r^2/2
 *                           + (-109/24 + 5K) r^4/3 + 5/18 r^6 ],
 *             q = (-beta + sqrt(beta^2 - 112 gamma))/56 (K < 3/2), and the
 *             other five values are polynomials in q and r (kernel_ib6 below),
 *             with the published K = 59/60 - sqrt(29)/20 = 0.714075;
 *       B-spline of order n, the truncated-power form
 *             B_n(x) = sum_{k=0}^{n} (-1)^k C(n,k) (x + n/2 - k)_+^{n-1} / (n-1)!
 *             (the library uses the Cox-de Boor recursion instead);
 *     failure: any difference above 1e-13;
 *   - the moments, against the published constants, not the library's own:
 *       IB_6: sum d^2 phi = 59/60 - sqrt(29)/20, sum d^3 phi = 0, even and odd
 *             sums 1/2, sum phi^2 = C6 = (5/8 - K/4)^2 + 1/8 + 2(K/8 - 1/16)^2
 *             = 0.3257776 (the closed form at r = 0, where q = 0), and
 *             phi >= 0 everywhere (BKP: K is the smallest value for which
 *             the kernel is nonnegative, so min phi is 0 to round-off);
 *       IB_5: sum d^2 phi = (38 - sqrt 69)/60 = 0.494890 and sum phi^2 =
 *             0.392548 (Bao, Kaiser, Kaye & Peskin 2016's printed value,
 *             to its 6 digits: tolerance 1e-6), and phi >= 0;
 *       IB_4: sum phi^2 = 3/8, even and odd sums 1/2 (Peskin 2002);
 *       IB_3: sum phi^2 = 1/2 (Roma, Peskin & Berger 1999);
 *       B-spline of order n: sum d^2 phi = n/12 (the variance of n uniform
 *             variables), sum d^3 phi = 0 for n >= 4.
 * Non-constant moments are tabulated as their range over s: that range is
 * the kernel's departure from translation invariance at that order.
 * Then, on a 12 x 10 x 14 grid with no-slip walls in x, y and periodic z
 * (the paper's layout) and on a 3-cell slab in z:
 *   adjointness  |<J u, F> - h^3 <u, S F>| / sum |U F|  for random u, F;
 *   linear exactness  max |J u - u(X)|  for u linear, markers inside (on the
 *     walled grid only: the slab is too thin for a support inside it);
 *   conservation  |h^3 sum S F - sum F|  on a periodic box.
 * Failure: any identity above off by more than 1e-12 (1e-6 for the printed
 * 6-digit IB_5 constant; 1e-13 where the table says so), adjointness off by
 * more than 1e-13 relative, linear exactness or conservation by more than
 * 1e-12.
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

/* Published closed forms (see the header); NAN where the kernel has none here. */
static const double K6 = 59.0 / 60.0 - 5.385164807134504 / 20.0; /* sqrt(29) to 16 digits */

static double kernel_ib4(double r) {
  r = fabs(r);
  if (r <= 1) return (3 - 2 * r + sqrt(1 + 4 * r - 4 * r * r)) / 8;
  if (r <= 2) return (5 - 2 * r - sqrt(fmax(0.0, -7 + 12 * r - 4 * r * r))) / 8;
  return 0;
}

static double kernel_ib6(double R) {
  if (R <= -3 || R >= 3) return 0;
  double K = K6, c = ceil(R) - 1, r = R - c; /* R in (c, c+1], r in (0, 1] */
  double r2 = r * r, r3 = r2 * r, r4 = r2 * r2, r6 = r4 * r2;
  double beta = 9.0 / 4 - 1.5 * (K + r2) + (22.0 / 3 - 7 * K) * r - 7.0 / 3 * r3;
  double gamma =
      0.25 * ((161.0 / 36 - 59.0 / 6 * K + 5 * K * K) * 0.5 * r2 + (-109.0 / 24 + 5 * K) / 3 * r4 + 5.0 / 18 * r6);
  double q = (-beta + sqrt(fmax(0.0, beta * beta - 112 * gamma))) / 56; /* phi(r - 3) */
  switch ((int)c) {
    case -3: return q;
    case -2: return -3 * q - 1.0 / 16 + (K + r2) / 8 + (3 * K - 1) * r / 12 + r3 / 12;
    case -1: return 2 * q + 0.25 + (4 - 3 * K) * r / 6 - r3 / 6;
    case 0: return 2 * q + 5.0 / 8 - (K + r2) / 4;
    case 1: return -3 * q + 0.25 - (4 - 3 * K) * r / 6 + r3 / 6;
    default: return q - 1.0 / 16 + (K + r2) / 8 - (3 * K - 1) * r / 12 - r3 / 12;
  }
}

static double kernel_bspline(int n, double x) {
  double s = 0, binom = 1, fact = 1;
  for (int k = 1; k < n; k++) fact *= k;
  for (int k = 0; k <= n; k++) {
    double y = x + 0.5 * n - k;
    if (y > 0) s += (k % 2 ? -1 : 1) * binom * pow(y, n - 1);
    binom = binom * (n - k) / (k + 1);
  }
  return fabs(x) >= 0.5 * n ? 0.0 : s / fact;
}

static double closed_form(int id, double r) {
  switch (id) {
    case IBV_KERNEL_IB4: return kernel_ib4(r);
    case IBV_KERNEL_IB6: return kernel_ib6(r);
    case IBV_KERNEL_BSPLINE3: return kernel_bspline(3, r);
    case IBV_KERNEL_BSPLINE4: return kernel_bspline(4, r);
    case IBV_KERNEL_BSPLINE5: return kernel_bspline(5, r);
    case IBV_KERNEL_BSPLINE6: return kernel_bspline(6, r);
    default: return NAN;
  }
}

typedef struct moments {
  double e0, e1, m2lo, m2hi, m3, sqlo, sqhi, sym, supp, eo, cf, phimin;
} moments;

static moments kernel_moments(const ibv_kernel *k, int nshift) {
  moments r = {0, 0, 1e300, -1e300, 0, 1e300, -1e300, 0, 0, 0, 0, 1e300};
  unsigned seed = 1u;
  for (int t = 0; t < nshift; t++) {
    double s = 200.0 * urand(&seed) - 100.0;
    int f;
    double w[IBV_KERNEL_MAXW], m0 = 0, m1 = 0, m2 = 0, m3 = 0, sq = 0, ev = 0;
    ibv_kernel_weights(k, s, &f, w);
    for (int m = 0; m < k->width; m++) {
      double d = s - (f + m);
      m0 += w[m];
      m1 += d * w[m];
      m2 += d * d * w[m];
      m3 += d * d * d * w[m];
      sq += w[m] * w[m];
      if ((f + m) % 2 == 0) ev += w[m];
      double cf = closed_form(k->id, d);
      if (!isnan(cf)) r.cf = vh_max(r.cf, fabs(w[m] - cf));
      r.phimin = vh_min(r.phimin, w[m]);
      r.sym = vh_max(r.sym, fabs(ibv_kernel_phi(k, d) - ibv_kernel_phi(k, -d)));
    }
    r.supp = vh_max(r.supp, fabs(ibv_kernel_phi(k, s - (f - 1))) + fabs(ibv_kernel_phi(k, s - (f + k->width))));
    r.e0 = vh_max(r.e0, fabs(m0 - 1.0));
    r.e1 = vh_max(r.e1, fabs(m1));
    r.m3 = vh_max(r.m3, fabs(m3));
    r.eo = vh_max(r.eo, fabs(ev - 0.5));
    r.m2lo = vh_min(r.m2lo, m2);
    r.m2hi = vh_max(r.m2hi, m2);
    r.sqlo = vh_min(r.sqlo, sq);
    r.sqhi = vh_max(r.sqhi, sq);
  }
  return r;
}

/* The three spreading identities on one grid for one kernel. */
static void spread_identities(const ibv_kernel *k, const ibv_grid *g, double *adj, double *lin, double *cons) {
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
                                                 ibv_grid_coord(g, c, 1, j) + 0.5 * ibv_grid_coord(g, c, 2, kk);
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
        *lin = vh_max(*lin, fabs(U[3 * m + c] - (1.0 + c + 2.0 * X[3 * m] - X[3 * m + 1] + 0.5 * X[3 * m + 2])));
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
  FILE *tab = vh_table_open(cs,
                            "kernel width sum1_err mom1_err m2_min m2_max sumsq_min sumsq_max "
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
      fprintf(tab, "%s %d %.3e %.3e %.12f %.12f %.12f %.12f %.3e %.3e %.3e %.3e %.3e %.3f\n", k.name, k.width, r.e0,
              r.e1, r.m2lo, r.m2hi, r.sqlo, r.sqhi, r.sym, adj_b, adj_s, lin, vh_max(cons, cons_s), wall);
    char q[128];
    snprintf(q, sizeof q, "%s sum phi - 1", k.name);
    ok &= vh_check(cs, q, r.e0, "<= 1e-13", r.e0 <= 1e-13, wall);
    snprintf(q, sizeof q, "%s first moment", k.name);
    ok &= vh_check(cs, q, r.e1, "<= 1e-13", r.e1 <= 1e-13, wall);
    /* the published constants (header), not in.m2 / in.sumsq: those are what the
     * library's construction imposes; in only says which are meant to be constant */
    double m2ref = NAN, sqref = NAN, sqtol = 1e-12;
    int m3zero = 0, evenodd = 0, nonneg = 0;
    switch (id) {
      case IBV_KERNEL_IB3: sqref = 0.5; break;
      case IBV_KERNEL_IB4:
        sqref = 0.375;
        evenodd = 1;
        nonneg = 1;
        break;
      case IBV_KERNEL_IB5:
        m2ref = (38 - 8.306623862918075) / 60;
        sqref = 0.392548;
        sqtol = 1e-6;
        nonneg = 1;
        break;
      case IBV_KERNEL_IB6:
        m2ref = K6;
        sqref = (0.625 - K6 / 4) * (0.625 - K6 / 4) + 0.125 + 2 * (K6 / 8 - 1.0 / 16) * (K6 / 8 - 1.0 / 16);
        m3zero = evenodd = nonneg = 1;
        break;
      default:
        m2ref = k.width / 12.0;
        m3zero = k.width >= 4;
        nonneg = 1;
        break;
    }
    if (isnan(in.m2) != isnan(m2ref) || isnan(in.sumsq) != isnan(sqref)) {
      fprintf(stderr, "kernels: %s: kernel.h's list of constant moments differs from the literature\n", k.name);
      ok = 0;
    }
    if (!isnan(m2ref)) {
      double e = vh_max(fabs(r.m2lo - m2ref), fabs(r.m2hi - m2ref));
      snprintf(q, sizeof q, "%s second moment - %.6f", k.name, m2ref);
      ok &= vh_check(cs, q, e, "<= 1e-12", e <= 1e-12, wall);
    }
    if (m3zero) {
      snprintf(q, sizeof q, "%s third moment", k.name);
      ok &= vh_check(cs, q, r.m3, "<= 1e-12", r.m3 <= 1e-12, wall);
    }
    if (evenodd) {
      snprintf(q, sizeof q, "%s even sum - 1/2", k.name);
      ok &= vh_check(cs, q, r.eo, "<= 1e-13", r.eo <= 1e-13, wall);
    }
    if (!isnan(sqref)) {
      double e = vh_max(fabs(r.sqlo - sqref), fabs(r.sqhi - sqref));
      snprintf(q, sizeof q, "%s sum phi^2 - %.7f", k.name, sqref);
      ok &= vh_check(cs, q, e, sqtol == 1e-6 ? "<= 1e-6" : "<= 1e-12", e <= sqtol, wall);
    }
    if (nonneg) {
      snprintf(q, sizeof q, "%s min phi", k.name);
      ok &= vh_check(cs, q, r.phimin, ">= -1e-14", r.phimin >= -1e-14, wall);
    }
    if (!isnan(closed_form(id, 0.3))) {
      snprintf(q, sizeof q, "%s phi - published closed form", k.name);
      ok &= vh_check(cs, q, r.cf, "<= 1e-13", r.cf <= 1e-13, wall);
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
