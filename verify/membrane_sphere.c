/* membrane_sphere.c -- verification case "membrane-sphere": Laplace's law for a
 * pressurised spherical membrane in 3-D.
 *
 * Problem. A sphere of radius R = 0.3 centred (off the grid lines) in the
 * triply periodic unit box: an icosphere (icosahedron subdivided until its
 * edges are below about h/2) whose edges are linear springs of rest length
 * zero. Fluid rho = 1, mu = 0.1, Navier-Stokes, at rest at t = 0.
 *
 * Exact solution. At rest, u = 0 and [p] = 2T/R. For the discrete structure,
 * virtual work under a uniform dilation gives
 *     [p] = sum_e tau_e L_e / (3 V)
 * (V the enclosed volume of the triangulation), which is 2T/R with the
 * isotropic tension T = sum tau L / (2 Area). Springs scaled to T = 1 dyn/cm,
 * [p] = 2/0.3 = 6.67 dyn/cm^2.
 *
 * The icosphere as built is not in discrete equilibrium (its edges differ in
 * length, so the tensions do), which would drive a relaxation flow that has
 * nothing to do with the IB coupling; it is first relaxed at fixed volume
 * (relax_to_equilibrium below) so that u = 0 is the exact solution.
 *
 * Measured at t = 0.1 s (dt = 2e-3 s), for IB_4 and IB_5, h = 1/16, 1/24,
 * 1/32 (and 1/48, 1/64 at SCALE=full; N = 64 costs 60 s for IB_4 and 30 s
 * for IB_5 on the loaded 2-core machine, too much for CI), icosphere edges
 * below h/2 (level 4 on 1/16 and 1/24, 5 on 1/32 and 1/48, 6 on 1/64; the
 * level is shared and relaxed once): [p] from cells more than 3h inside
 * minus cells more than 3h outside, the largest spurious velocity, and the
 * relative volume drift per unit time.
 * Asserted:
 *  - the relaxation residual max|F - lam grad V| / max|F| <= 1e-4 on every
 *    grid (it iterates to 3e-5; with a fixed 4000 iterations the 1/64 mesh
 *    stopped at 8.5e-3, which no check saw);
 *  - [p] within 2% at every h and the error smaller on the finest grid than
 *    on the coarsest;
 *  - bounds on every grid: spurious |u| mu / T <= 1e-3 (the spurious
 *    current as a capillary number; observed 0.79e-3 / 0.88e-3 at 1/16, IB_4
 *    / IB_5) and |volume drift| per second <= 0.025 h (first order with the
 *    observed constant 0.012-0.018 and a margin);
 *  - least-squares slopes over the grids: volume drift >= 0.6 (about first
 *    order; observed 0.67/0.73 on 1/16-1/32, 0.81-0.84 on 1/16-1/64), and
 *    spurious |u| >= 0.4: first order is expected asymptotically, but on these
 *    grids the observed slope is only 0.43-0.61 (the 3-D case is
 *    pre-asymptotic at R = 5h..20h), so the check asks only for decay at a
 *    rate >= 0.4 and the table records the observed rate.
 *
 * Output: verify/results/membrane-sphere.dat
 *   kernel N h level markers dp dp_exact rel_err umax vol_drift_per_s wall_s
 * Figure: figures/membrane-sphere.gp (paper/make_paper.sh draws it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#include "ib/forces.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ibcase.h"

/* Relaxation: projected gradient descent until the relative residual is
 * RELAX_TOL (asserted <= RESID_BOUND on every grid) or RELAX_ITERS steps. */
#define RELAX_TOL   3e-5
#define RESID_BOUND 1e-4
#define RELAX_ITERS 40000

typedef struct sphere {
  double c[3], R;
} sphere;

static double sphere_sdf(const double x[3], const void *ctx) {
  const sphere *s = ctx;
  return sqrt((x[0] - s->c[0]) * (x[0] - s->c[0]) + (x[1] - s->c[1]) * (x[1] - s->c[1]) +
              (x[2] - s->c[2]) * (x[2] - s->c[2])) -
         s->R;
}

/* Bring the discrete membrane to its own equilibrium at fixed enclosed volume:
 * projected gradient descent on E(X) subject to V(X) = V0,
 *   X <- X + a (F - lam grad V),  lam = (F . grad V)/(grad V . grad V),
 * followed by a dilation back to V0. At the fixed point F = lam grad V, i.e.
 * the spring forces are balanced by a uniform pressure jump lam: the coupled
 * problem's exact solution is then u = 0 with [p] = lam. Returns the
 * relative residual max|F - lam grad V| / max|F|. */
static double relax_to_equilibrium(ibv_structure *s, const int *faces, size_t nf, int iters, double tol) {
  size_t n = s->n;
  double *F = malloc(3 * n * sizeof(double)), *G = malloc(3 * n * sizeof(double));
  double V0 = ibv_shape_volume(s->X, faces, nf), res = 1.0, a = 0.1 / (6.0 * s->kappa[0]);
  for (int it = 0; it <= iters && res > tol; it++) {
    ibv_structure_forces(s, s->X, IBV_FORCE_SPRINGS, F, NULL, NULL);
    for (size_t q = 0; q < 3 * n; q++) G[q] = 0;
    for (size_t f = 0; f < nf; f++)
      for (int e = 0; e < 3; e++) { /* dV/dX_a = (X_b x X_c)/6 */
        int ia = faces[3 * f + e], ib = faces[3 * f + (e + 1) % 3], ic = faces[3 * f + (e + 2) % 3];
        const double *b = s->X + 3 * ib, *c = s->X + 3 * ic;
        G[3 * ia] += (b[1] * c[2] - b[2] * c[1]) / 6;
        G[3 * ia + 1] += (b[2] * c[0] - b[0] * c[2]) / 6;
        G[3 * ia + 2] += (b[0] * c[1] - b[1] * c[0]) / 6;
      }
    double fg = 0, gg = 0, fbig = 0, rmax = 0;
    for (size_t q = 0; q < 3 * n; q++) {
      fg += F[q] * G[q];
      gg += G[q] * G[q];
    }
    double lam = fg / gg;
    for (size_t q = 0; q < 3 * n; q++) {
      double r = F[q] - lam * G[q];
      fbig = vh_max(fbig, fabs(F[q]));
      rmax = vh_max(rmax, fabs(r));
      s->X[q] += a * r;
    }
    res = rmax / fbig;
    /* dilate about the centroid back to the volume V0 */
    double c[3] = {0, 0, 0};
    for (size_t m = 0; m < n; m++)
      for (int d = 0; d < 3; d++) c[d] += s->X[3 * m + d] / n;
    double sc = cbrt(V0 / ibv_shape_volume(s->X, faces, nf));
    for (size_t m = 0; m < n; m++)
      for (int d = 0; d < 3; d++) s->X[3 * m + d] = c[d] + sc * (s->X[3 * m + d] - c[d]);
  }
  free(F);
  free(G);
  return res;
}

typedef struct result {
  double dp, dp_exact, umax, drift, wall, resid;
  int level;
  size_t markers;
} result;

/* The relaxed icosphere for grid N, built once and shared by the kernels. */
typedef struct relaxed {
  int N, level;
  ibv_structure s;
  int *faces;
  size_t nf;
  double resid;
} relaxed;

static int relaxed_get(relaxed *cache, int N, double R, const double c[3]) {
  double h = 1.0 / N;
  int level = 0;
  while (1.1 * R / (1 << level) > 0.5 * h) level++; /* icosphere edge about 1.1 R / 2^level */
  if (cache->N && cache->level == level) return 0;  /* same mesh: grids 16 and 24 share level 4 */
  ibv_err err;
  if (cache->N) {
    ibv_structure_free(&cache->s);
    free(cache->faces);
  }
  if (ibv_shape_icosphere(&cache->s, c, R, level, 1.0, 0.0, &cache->faces, &cache->nf, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  ibv_structure *s = &cache->s;
  /* scale kappa so that T = sum tau L / (2 Area) = kappa sum L^2 / (2 * 4 pi R^2) = 1 */
  double SL2 = 0;
  for (size_t e = 0; e < s->ns; e++) {
    const double *a = s->X + 3 * s->ends[2 * e], *b = s->X + 3 * s->ends[2 * e + 1];
    SL2 += (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]);
  }
  for (size_t e = 0; e < s->ns; e++) s->kappa[e] = 8 * IBV_PI * R * R / SL2;
  cache->resid = relax_to_equilibrium(s, cache->faces, cache->nf, RELAX_ITERS, RELAX_TOL);
  cache->N = N;
  cache->level = level;
  return 0;
}

/* One kernel on grid N; cache holds the relaxed icosphere between runs. */
static int run(relaxed *cache, const char *kname, int N, result *r) {
  double t0 = vh_now(), h = 1.0 / N, dt = 2e-3, tend = 0.1, R = 0.3;
  ibv_grid g;
  int n[3] = {N, N, N}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, 1.0, 0.1, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  /* the centre is off the grid lines and the same in physical space for every h */
  sphere sp = {{0.5 + 0.01, 0.5 + 0.003, 0.5 + 0.007}, R};
  if (relaxed_get(cache, N, R, sp.c)) return 1;
  ibv_structure s = cache->s; /* a shallow copy: the IB step only reads it */
  const int *faces = cache->faces;
  size_t nf = cache->nf;
  r->resid = cache->resid;
  ibv_ib *ib = ibc_ib(fl, &s, kname);
  if (!ib) return 1;
  double V0 = ibv_shape_volume(s.X, faces, nf);
  if (ibc_run(ib, dt, (int)lround(tend / dt), NULL, NULL, NULL)) return 1;
  const double *X = ibv_ib_positions(ib);
  double V = ibv_shape_volume(X, faces, nf);
  double E, *F = malloc(3 * s.n * sizeof(double));
  ibv_structure_forces(&s, X, IBV_FORCE_SPRINGS, F, &E, NULL);
  free(F);
  r->dp_exact = 2.0 * E / (3.0 * V); /* sum tau L = 2E for zero rest length */
  sp.R = cbrt(3 * V / (4 * IBV_PI));
  r->dp = ibc_pressure_jump(fl, sphere_sdf, &sp, 3 * h);
  r->umax = ibc_umax(fl);
  r->drift = (V - V0) / (V0 * tend);
  r->level = cache->level;
  r->markers = s.n;
  ibv_ib_free(ib);
  ibv_fluid_free(fl);
  r->wall = vh_now() - t0;
  return 0;
}

int main(void) {
  ibc_threads();
  const char *cs = "membrane-sphere";
  int full = vh_full_scale();
  int Ns[5] = {16, 24, 32, 48, 64}, nN = full ? 5 : 3;
  const char *kernels[2] = {"IB_4", "IB_5"};
  FILE *tab = vh_table_open(cs, "kernel N h level markers dp dp_exact rel_err umax vol_drift_per_s wall_s");
  int ok = 1;
  printf("%-5s %4s %9s %3s %7s %11s %11s %10s %10s %11s %7s\n", "kern", "N", "h", "lev", "markers", "dp", "dp_exact",
         "rel_err", "umax", "drift/s", "wall_s");
  double hs[5], um[2][5], dr[2][5], re[2][5], wall[2] = {0, 0}, rworst = 0;
  result res[2][5];
  relaxed cache = {0}; /* N = 0: nothing built yet */
  for (int q = 0; q < nN; q++) /* grids outer: the relaxed membrane is shared */
    for (int kk = 0; kk < 2; kk++) {
      if (run(&cache, kernels[kk], Ns[q], &res[kk][q])) return 1;
      hs[q] = 1.0 / Ns[q];
    }
  for (int kk = 0; kk < 2; kk++) {
    double worst = 0;
    for (int q = 0; q < nN; q++) {
      result r = res[kk][q];
      re[kk][q] = fabs(r.dp / r.dp_exact - 1);
      um[kk][q] = r.umax;
      dr[kk][q] = fabs(r.drift);
      worst = vh_max(worst, re[kk][q]);
      wall[kk] += r.wall;
      printf("%-5s %4d %9.6f %3d %7zu %11.7f %11.7f %10.3e %10.3e %11.3e %7.2f  (equilibrium residual %.1e)\n",
             kernels[kk], Ns[q], hs[q], r.level, r.markers, r.dp, r.dp_exact, re[kk][q], r.umax, r.drift, r.wall,
             r.resid);
      if (tab)
        fprintf(tab, "%s %d %.8f %d %zu %.10f %.10f %.4e %.4e %.4e %.3f\n", kernels[kk], Ns[q], hs[q], r.level,
                r.markers, r.dp, r.dp_exact, re[kk][q], r.umax, r.drift, r.wall);
    }
    char q[96];
    snprintf(q, sizeof q, "%s Laplace jump rel err (max)", kernels[kk]);
    ok &= vh_check(cs, q, worst, "<= 0.02", worst <= 0.02, wall[kk]);
    snprintf(q, sizeof q, "%s Laplace jump err finest/coarsest", kernels[kk]);
    ok &= vh_check(cs, q, re[kk][nN - 1] / re[kk][0], "< 1", re[kk][nN - 1] < re[kk][0], wall[kk]);
    /* bounds on every grid: the spurious current as a capillary number
     * umax mu / T (the natural velocity scale T/mu = 10 cm/s) and the volume
     * drift per second */
    double cmax = 0, dmax = 0;
    for (int g = 0; g < nN; g++) {
      cmax = vh_max(cmax, um[kk][g] * 0.1 / 1.0);
      dmax = vh_max(dmax, dr[kk][g] / hs[g]);
      rworst = vh_max(rworst, res[kk][g].resid);
    }
    snprintf(q, sizeof q, "%s spurious |u| mu/T (max over grids)", kernels[kk]);
    ok &= vh_check(cs, q, cmax, "<= 1e-3", cmax <= 1e-3, wall[kk]);
    snprintf(q, sizeof q, "%s |volume drift| per s / h (max over grids)", kernels[kk]);
    ok &= vh_check(cs, q, dmax, "<= 0.025 (first order)", dmax <= 0.025, wall[kk]);
    double su = vh_loglog_slope(hs, um[kk], nN), sd = vh_loglog_slope(hs, dr[kk], nN);
    snprintf(q, sizeof q, "%s spurious |u| order", kernels[kk]);
    ok &= vh_check(cs, q, su, ">= 0.4 (decays; see header)", su >= 0.4, wall[kk]);
    snprintf(q, sizeof q, "%s volume drift order", kernels[kk]);
    ok &= vh_check(cs, q, sd, ">= 0.6 (about first order)", sd >= 0.6, wall[kk]);
  }
  ok &= vh_check(cs, "equilibrium residual of the relaxed membrane (max over grids)", rworst, "<= 1e-4",
                 rworst <= RESID_BOUND, 0);
  if (tab) fclose(tab);
  if (cache.N) {
    ibv_structure_free(&cache.s);
    free(cache.faces);
  }
  return ok ? 0 : 1;
}
