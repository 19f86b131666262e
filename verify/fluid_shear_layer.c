/* fluid_shear_layer.c -- accuracy at high Reynolds number of the default convection scheme.
 *
 * Case double-shear-layer (CI). The doubly periodic shear layer of Bell, Colella & Glaz
 * (1989) on [0,1]^2 (a one-cell slab in z):
 *     u = tanh((y - 1/4)/delta) for y <= 1/2,  tanh((3/4 - y)/delta) for y > 1/2,
 *     v = eps sin(2 pi x),   delta = 1/30 (the "thick" layer), eps = 0.05,
 * rho = 1, nu = 1e-4 (Re = U L / nu = 1e4), run to t = 1, when each layer has rolled up into
 * a vortex joined by thinning braids. No exact solution: self-convergence. For a quantity
 * Q(h) with error a h^p, the differences D(h) = Q(2h) - Q(h) give p = log2(D(2h)/D(h))
 * from three grids. Quantities: the kinetic energy E(1) (a scalar) and the vorticity field
 * omega(1) at the coarse grid's nodes (every node of a coarse grid is a node of the finer
 * one; the RMS of the difference).
 *
 * Expected, from the analysis in verify/fluid_taylor_green.c: the upwind3 convection term
 * is the centred one plus an O(h^3) term, u_up = u_c + d with d = O(h^3), and every other
 * operator is second order; so both schemes converge at order 2 once the layer is resolved,
 * and the difference of the two schemes' solutions on one grid falls at order 3. Here,
 * unlike Taylor-Green, the centred convection's h^2 error is not a gradient (the flow has
 * many wavenumbers), so nothing cancels. The resolution: delta = 1/30 is 2.1 h at N = 64,
 * 4.3 h at 128, 8.5 h at 256, and the braids thin below delta by t = 1, so N = 64 is
 * under-resolved and the pairs (64, 128, 256) are pre-asymptotic; SCALE=full adds N = 512.
 * Time step: CFL = (1 + eps) dt / h = 0.2. Found while writing this case: at CFL 0.4 (the
 * value the Taylor-Green cases use) upwind3 with AB2 goes unstable on the fine grids of this
 * flow: E(t) follows the centred run smoothly to t ~ 0.85, then drops within 0.15 s,
 * E(1) = 0.40406 (N = 192) and 0.38837 (N = 256) against 0.42644 at CFL 0.2 (N = 256) and
 * 0.42649 (centred, CFL 0.4, N = 256), while N = 64 and 128 stay smooth; divergence stays at
 * round-off. So the time step, not h, limits upwind3 here; the FSI runs use CFL <~ 0.1.
 * Diagnostics: IBV_DSL_ONLY=N (one upwind3 run; IBV_DSL_CENTRED=1 for centred),
 * IBV_DSL_CFL, IBV_DSL_TRACE=1 (E(t) every 20 steps).
 * Measured (CFL 0.2, 2 loaded cores): E(1) = 0.42644/0.42649/0.42649 (centred) and
 * 0.42428/0.42610/0.42644 (upwind3) at N = 64/128/256: E orders 3.15 (centred) and 2.44
 * (upwind3); |E_up - E_c| 2.2e-3, 3.9e-4, 5.5e-5 (order 2.82, design 3). The vorticity field
 * is not yet asymptotic on these grids: RMS self-differences order 1.16 (centred) and 1.33
 * (upwind3), RMS(omega_up - omega_c) order 1.31 -- the braids, thinner than delta by t = 1,
 * are a few cells wide at N = 256 (both schemes alike, so it is resolution, not the scheme).
 * Asserted (design orders minus a margin for the pre-asymptotic grids): upwind3's
 * self-convergence order of E(1) >= 1.5; the order of |E_up - E_c| on the finest pair >= 2.5
 * (design 3); upwind3's vorticity order >= centred's - 0.2 (upwind3 = centred + O(h^3) cannot
 * converge slower). Reported: the vorticity orders themselves. SCALE=full adds N = 512.
 * CI cost: 145 s wall on the loaded 2-core machine (the N = 256 runs, ~60-70 s each).
 *
 * Case taylor-green-1600 (SCALE=full only). The 3-D Taylor-Green vortex on [0, 2 pi]^3,
 *     u = sin x cos y cos z,  v = -cos x sin y cos z,  w = 0,  nu = 1/1600,
 * at N = 64 with upwind3 (CFL 0.2) to t = 12: the kinetic energy per unit volume
 * E(t) = <|u|^2>/2 and its dissipation rate eps(t) = -dE/dt (centred differences of the
 * recorded E). Reference: the spectral DNS (Brachet et al. 1983; van Rees, Leonard, Pullin &
 * Koumoutsakos 2011, 512^3): peak eps ~ 0.0127 near t ~ 9 -- as recalled, not checked
 * against the paper's tables here (uncertainty of the recollection about +-0.0003 in eps and
 * +-0.3 in t). Asserted: the initial rate, which has the closed form eps(0) = 6 nu E(0)
 * = 3/(8 1600) (each component is a single |k|^2 = 3 mode, and the flow is laminar and
 * resolved at t = 0): |eps(0+)/eps_exact - 1| <= 0.05 (the O(h^2) error of the 64^3 grid
 * on |k| = sqrt 3, (k h)^2 / 12 ~ 0.2%, plus the one-sided difference of the first
 * interval); and the order of the excess eps(0+) - 6 nu E0 between N/2 and N,
 * 3 +- 0.5 (upwind3's own dissipation, O(h^3), dominates the excess). The peak
 * value and time are reported against the reference (INFO): at 64^3
 * the upwind3 scheme adds numerical dissipation at the grid scale, and the resolved
 * dissipation is not the DNS's.
 *
 * Output: verify/results/double-shear-layer.dat
 *   scheme N h E1 dE_order omega_rms_diff omega_order wall_s
 * and (SCALE=full) verify/results/taylor-green-1600.dat:  t E eps */
#include <string.h>

#include "fluid_common.h"

typedef struct {
  double delta, eps;
} dsl_ctx;

static void dsl(const double x[3], double t, double u[3], double *p, void *ctx) {
  (void)t;
  const dsl_ctx *c = ctx;
  u[0] = x[1] <= 0.5 ? tanh((x[1] - 0.25) / c->delta) : tanh((0.75 - x[1]) / c->delta);
  u[1] = c->eps * sin(2 * IBV_PI * x[0]);
  u[2] = 0;
  *p = 0;
}

/* vorticity dv/dx - du/dy at the nodes (i h, j h) of a periodic N x N x 1 grid */
static double *vorticity(ibv_fluid *fl) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  int N = g->n[0];
  const double *u = ibv_fluid_velocity(fl, 0), *v = ibv_fluid_velocity(fl, 1);
  double *w = malloc((size_t)N * N * sizeof *w), h = g->h;
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      int im = (i + N - 1) % N, jm = (j + N - 1) % N;
      w[j * N + i] = (v[ibv_grid_index(g, 1, i, j, 0)] - v[ibv_grid_index(g, 1, im, j, 0)]) / h -
                     (u[ibv_grid_index(g, 0, i, j, 0)] - u[ibv_grid_index(g, 0, i, jm, 0)]) / h;
    }
  return w;
}

typedef struct {
  int N;
  double E, wall;
  double *w; /* N x N node vorticity (caller frees) */
} dsl_result;

static dsl_result dsl_run(int N, int conv, dsl_ctx *c, double T) {
  const double h = 1.0 / N, nu = 1e-4;
  const int n[3] = {N, N, 1}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, 1.0, nu, conv);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  fc_set(fl, dsl, c, 0, 0, 0);
  fc_ok(ibv_fluid_project(fl, &err), &err);
  fc_ok(ibv_fluid_init_pressure(fl, NULL, &err), &err);
  double umax = 1.0 + c->eps;
  const char *cf = getenv("IBV_DSL_CFL");
  double cfl = cf && atof(cf) > 0 ? atof(cf) : 0.2;
  int steps = (int)ceil(T / (cfl * h / umax));
  double dt = T / steps, t0 = vh_now();
  for (int s = 0; s < steps; s++) {
    fc_ok(ibv_fluid_step(fl, dt, NULL, &err), &err);
    if (getenv("IBV_DSL_TRACE") && s % 20 == 0)
      printf("trace N %d t %.4f E %.10f maxdiv %.3e\n", N, (s + 1) * dt, ibv_fluid_kinetic_energy(fl) / h,
             ibv_fluid_max_divergence(fl));
  }
  dsl_result r;
  r.N = N;
  r.wall = vh_now() - t0;
  r.E = ibv_fluid_kinetic_energy(fl); /* rho/2 sum |u|^2 h^3: per unit depth h, the slab */
  r.E /= h;                           /* per unit depth: the 2-D kinetic energy on the unit square */
  r.w = vorticity(fl);
  ibv_fluid_free(fl);
  return r;
}

/* RMS over the coarse nodes of (fine - coarse); fine has twice the nodes per axis */
static double node_diff(const dsl_result *a, const dsl_result *b) {
  double s = 0;
  int N = a->N, f = b->N / a->N;
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      double d = b->w[(f * j) * b->N + f * i] - a->w[j * N + i];
      s += d * d;
    }
  return sqrt(s / ((double)N * N));
}

static int shear_layer(int full) {
  const char *cs = "double-shear-layer";
  dsl_ctx c = {1.0 / 30, 0.05};
  int Ns[4] = {64, 128, 256, 512}, nN = full ? 4 : 3;
  const int convs[2] = {IBV_CONV_CENTRED, IBV_CONV_UPWIND3};
  const char *lab[2] = {"centred", "upwind3"};
  dsl_result r[2][4];
  FILE *tab = vh_table_open(cs, "scheme N h E1 dE_order omega_rms_diff omega_order wall_s");
  double tw = vh_now();
  int ok = 1;
  for (int q = 0; q < 2; q++) {
    printf("%s (%s)\n  %5s %9s %14s %11s %6s %11s %6s %8s\n", cs, lab[q], "N", "h", "E(1)", "|dE|", "ord", "rms dw",
           "ord", "wall_s");
    for (int i = 0; i < nN; i++) {
      r[q][i] = dsl_run(Ns[i], convs[q], &c, 1.0);
      double dE = i ? fabs(r[q][i].E - r[q][i - 1].E) : NAN, dw = i ? node_diff(&r[q][i - 1], &r[q][i]) : NAN;
      double pE = NAN, pw = NAN;
      if (i >= 2) {
        pE = log(fabs(r[q][i - 1].E - r[q][i - 2].E) / dE) / log(2.0);
        pw = log(node_diff(&r[q][i - 2], &r[q][i - 1]) / dw) / log(2.0);
      }
      printf("  %5d %9.6f %14.10f %11.3e %6.2f %11.3e %6.2f %8.2f\n", Ns[i], 1.0 / Ns[i], r[q][i].E, dE, pE, dw, pw,
             r[q][i].wall);
      if (tab)
        fprintf(tab, "%s %d %.8f %.12f %.4f %.6e %.4f %.3f\n", lab[q], Ns[i], 1.0 / Ns[i], r[q][i].E, pE, dw, pw,
                r[q][i].wall);
      vh_error_time(cs, Ns[i], dE, r[q][i].wall);
    }
  }
  int k = nN - 1;
  double wall = vh_now() - tw;
  char qn[128];
  double pE[2], pw[2];
  for (int q = 0; q < 2; q++) {
    pE[q] = log(fabs(r[q][k - 1].E - r[q][k - 2].E) / fabs(r[q][k].E - r[q][k - 1].E)) / log(2.0);
    pw[q] = log(node_diff(&r[q][k - 2], &r[q][k - 1]) / node_diff(&r[q][k - 1], &r[q][k])) / log(2.0);
    snprintf(qn, sizeof qn, "self-convergence order E(1), finest three (%s)", lab[q]);
    if (q == 1)
      ok &= vh_check(cs, qn, pE[q], ">= 1.5 (design 2, pre-asymptotic)", pE[q] >= 1.5, wall);
    else
      vh_check(cs, qn, pE[q], "reported", 1, wall);
    snprintf(qn, sizeof qn, "self-convergence order omega(1) RMS, finest three (%s)", lab[q]);
    vh_check(cs, qn, pw[q], "reported (pre-asymptotic, both schemes)", 1, wall);
  }
  /* upwind3 = centred + O(h^3): its vorticity may not converge slower than centred's */
  ok &= vh_check(cs, "omega order upwind3 - centred, finest three", pw[1] - pw[0], ">= -0.2", pw[1] - pw[0] >= -0.2,
                 wall);
  /* the difference of the schemes on one grid: design O(h^3) */
  double dd[4], de[4];
  for (int i = 0; i < nN; i++) {
    dsl_result a = r[0][i], b = r[1][i];
    double s = 0;
    for (int j = 0; j < a.N * a.N; j++) s += (b.w[j] - a.w[j]) * (b.w[j] - a.w[j]);
    dd[i] = sqrt(s / ((double)a.N * a.N));
    de[i] = fabs(b.E - a.E);
    printf("  N %4d  RMS(omega_up - omega_c) %.4e  |E_up - E_c| %.4e\n", Ns[i], dd[i], de[i]);
    if (tab) fprintf(tab, "# difference %d %.6e %.6e\n", Ns[i], dd[i], de[i]);
  }
  double od = log(dd[k - 1] / dd[k]) / log(2.0), oe = log(de[k - 1] / de[k]) / log(2.0);
  vh_check(cs, "order RMS(omega_up - omega_c), finest pair", od, "reported (pre-asymptotic)", 1, wall);
  ok &= vh_check(cs, "order |E_up - E_c|, finest pair", oe, ">= 2.5 (design 3)", oe >= 2.5, wall);
  for (int q = 0; q < 2; q++)
    for (int i = 0; i < nN; i++) free(r[q][i].w);
  if (tab) fclose(tab);
  return ok;
}

static void tgv(const double x[3], double t, double u[3], double *p, void *ctx) {
  (void)t;
  (void)ctx;
  u[0] = sin(x[0]) * cos(x[1]) * cos(x[2]);
  u[1] = -cos(x[0]) * sin(x[1]) * cos(x[2]);
  u[2] = 0;
  *p = (cos(2 * x[0]) + cos(2 * x[1])) * (cos(2 * x[2]) + 2) / 16;
}

/* -(E(dt) - E(0))/dt for one step at CFL 0.2 on N^3 (upwind3) */
static double tgv_initial_rate(int N, double nu) {
  double L = 2 * IBV_PI, h = L / N, dt = 0.2 * h;
  const int n[3] = {N, N, N}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, 1.0, nu, IBV_CONV_UPWIND3);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  fc_set(fl, tgv, NULL, 0, 1, 0);
  fc_ok(ibv_fluid_init_pressure(fl, NULL, &err), &err);
  double E0 = ibv_fluid_kinetic_energy(fl);
  fc_ok(ibv_fluid_step(fl, dt, NULL, &err), &err);
  double r = -(ibv_fluid_kinetic_energy(fl) - E0) / (L * L * L) / dt;
  ibv_fluid_free(fl);
  return r;
}

static int taylor_green_1600(void) {
  const char *cs = "taylor-green-1600";
  const char *ns = getenv("IBV_TGV_N"), *ts = getenv("IBV_TGV_T");
  int N = ns && atoi(ns) > 0 ? atoi(ns) : 64;
  double T = ts && atof(ts) > 0 ? atof(ts) : 12.0, nu = 1.0 / 1600, L = 2 * IBV_PI, h = L / N;
  const int n[3] = {N, N, N}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, 1.0, nu, IBV_CONV_UPWIND3);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  fc_set(fl, tgv, NULL, 0, 1, 0);
  fc_ok(ibv_fluid_init_pressure(fl, NULL, &err), &err);
  int steps = (int)ceil(T / (0.2 * h / 1.0)); /* CFL 0.2: see the shear layer above */
  double dt = T / steps, vol = L * L * L, t0 = vh_now();
  double *E = malloc((size_t)(steps + 1) * sizeof *E);
  E[0] = ibv_fluid_kinetic_energy(fl) / vol;
  for (int s = 0; s < steps; s++) {
    fc_ok(ibv_fluid_step(fl, dt, NULL, &err), &err);
    E[s + 1] = ibv_fluid_kinetic_energy(fl) / vol;
  }
  double wall = vh_now() - t0;
  ibv_fluid_free(fl);
  FILE *tab = vh_table_open(cs, "t E eps");
  double peak = 0, tpeak = 0;
  for (int s = 1; s < steps; s++) {
    double eps = -(E[s + 1] - E[s - 1]) / (2 * dt);
    if (eps > peak) peak = eps, tpeak = s * dt;
    if (tab && s % 10 == 0) fprintf(tab, "%.5f %.10f %.8e\n", s * dt, E[s], eps);
  }
  if (tab) fclose(tab);
  double eps0 = -(E[1] - E[0]) / dt, exact0 = 6 * nu * 0.125;
  printf("%s: N = %d, dt = %.4g, %d steps, %.1f s; E(0) = %.6f (exact 0.125)\n", cs, N, dt, steps, wall, E[0]);
  printf("  eps(0+) = %.6e (exact %.6e); peak eps %.5f at t = %.2f (DNS ~0.0127 near t ~ 9, recalled)\n", eps0, exact0,
         peak, tpeak);
  /* the initial rate: 6 nu E0 plus upwind3's own O(h^3) dissipation (excess order 3) */
  double e32 = tgv_initial_rate(N / 2, nu) - exact0, e64 = eps0 - exact0, oex = log(e32 / e64) / log(2.0);
  printf("  excess of eps(0+) over 6 nu E0: %.4e (N = %d), %.4e (N = %d), order %.2f\n", e32, N / 2, e64, N, oex);
  int ok = vh_check(cs, "order of eps(0+) - 6 nu E0 (upwind3 dissipation)", oex, "3 +- 0.5 (design 3)",
                    fabs(oex - 3) <= 0.5, wall);
  ok &= vh_check(cs, "initial dissipation eps(0+)/(6 nu E0) - 1", fabs(eps0 / exact0 - 1), "<= 0.05",
                 fabs(eps0 / exact0 - 1) <= 0.05, wall);
  vh_check(cs, "peak eps (DNS ~0.0127, recalled)", peak, "reported", 1, wall);
  vh_check(cs, "time of peak eps (DNS ~9, recalled)", tpeak, "reported", 1, wall);
  vh_check(cs, "peak eps relative to 0.0127", peak / 0.0127 - 1, "reported", 1, wall);
  vh_error_time(cs, N, fabs(peak / 0.0127 - 1), wall);
  free(E);
  return ok;
}

int main(void) {
  int full = vh_full_scale(), ok = 1;
  const char *only = getenv("IBV_DSL_ONLY"); /* diagnostics: one upwind3 run of N = $IBV_DSL_ONLY */
  if (only) {
    dsl_ctx c = {1.0 / 30, 0.05};
    dsl_result r = dsl_run(atoi(only), getenv("IBV_DSL_CENTRED") ? IBV_CONV_CENTRED : IBV_CONV_UPWIND3, &c, 1.0);
    printf("N %d E(1) %.10f wall %.1f\n", r.N, r.E, r.wall);
    free(r.w);
    return 0;
  }
  if (!getenv("IBV_TGV_ONLY")) ok &= shear_layer(full); /* IBV_TGV_ONLY=1: the 3-D case alone */
  if (full || getenv("IBV_TGV_N")) ok &= taylor_green_1600();
  return ok ? 0 : 1;
}
