/* fluid_taylor_green.c -- Taylor-Green vortex (2-D slab) and a 3-D Beltrami vortex, periodic.
 *
 * Case taylor-green-2d. On [0, 2 pi]^2 (one cell thick in z, periodic in every axis) the
 * Navier-Stokes equations have the exact decaying solution
 *     u =  sin x cos y e^{-2 nu t},   v = -cos x sin y e^{-2 nu t},   w = 0,
 *     p = (rho/4) (cos 2x + cos 2y) e^{-4 nu t},
 * whose kinetic energy decays as e^{-4 nu t}.
 *
 * Case taylor-green-3d. The classical 3-D Taylor-Green vortex has no closed-form solution,
 * so the 3-D check uses the Arnold-Beltrami-Childress flow, an exact 3-D solution in which
 * every component depends on two coordinates:
 *     u = (A sin z + C cos y, B sin x + A cos z, C sin y + B cos x) e^{-nu t},
 * with curl u = u, so (u . grad) u = grad |u|^2/2 and p = -rho |u|^2 / 2.
 *
 * Expected orders, and why. Time: Crank-Nicolson, AB2 with a midpoint start and the
 * incremental projection are second order in dt (measured alone below, dt = T/8 .. T/64 on
 * N = 64 against dt = T/1024: 2.00). Space, centred convection: every operator is second
 * order, so the centred errors of u, p and the decay rate are O(h^2). Space, upwind3: the
 * upwind-biased difference (2 u[+1] + 3 u[0] - 6 u[-1] + u[-2]) / 6h = u' + (h^3/12) u^(4)
 * has no h^2 term, while the centred one is u' + (h^2/6) u^(3). For these flows each velocity
 * component is a single unit wavenumber along every axis, so u^(3) = -u' along each axis and
 * the centred convection's h^2 error is -(h^2/6)(u . grad) u, a gradient (of |u|^2/2 for ABC,
 * of -p/rho for Taylor-Green), which the projection absorbs into p: the O(h^2) velocity error
 * comes from the other operators (the four-face average of the advecting velocity, the
 * viscous and projection terms) and is the same for both schemes. Hence
 *     e_up = e_c + d,  e_c = O(h^2),  d = u_up - u_c = O(h^3)  (the upwind (h^3/12) u^(4) term),
 * with d of opposite sign to e_c. Both are measured: max|d| falls at order 3.00 (2-D and 3-D).
 * The two terms are of equal size near N = 55, so upwind3's own pairwise orders dip there
 * (0.29 at 64 -> 128 in 2-D, 1.54 at 128 -> 256) and reach 2 only for N >> 512: 1.54 (2-D)
 * and 1.61 (3-D ABC, 32 -> 64) are what the scheme gives on these grids, not a defect. The
 * time error is not the cause: the whole 2-D upwind sweep at CFL 0.1 instead of 0.4 changes
 * the errors by under 0.7% (2.080e-4, 1.271e-5, 1.034e-5, 3.562e-6), and the dt error is
 * ~1e-7 at N = 64.
 *
 * Asserted, all on the finest pair: centred orders of u, p and the rate >= 1.9; the order of
 * max|u_up - u_c| and of |rate_up - rate_c| >= 2.8 (design 3); upwind3's own finest-pair order
 * of u and of the rate equal, within +- 0.15, to what the model predicts from the finest
 * grid's two error fields alone (the error on the grid before ~ max|4 e_c + 8 d|); upwind3's
 * pressure order >= 1.8 and its finest relative decay-rate error <= 1e-3. The orders in dt
 * (first-to-last) >= 1.8. Failure: any of these missed.
 * Parameters: rho = 1, mu = 0.05 (2-D) and 0.1 (3-D), T = 1, CFL = max|u| dt / h = 0.4.
 * Grids: 2-D N = 32..256 (512 under SCALE=full), 3-D N = 16..64 (128 under SCALE=full). */
#include <string.h>

#include "fluid_common.h"

typedef struct {
  double nu, rho;
  double A, B, C;
} tg_ctx;

static void tg2d(const double x[3], double t, double u[3], double *p, void *ctx) {
  const tg_ctx *c = ctx;
  double e = exp(-2 * c->nu * t);
  u[0] = sin(x[0]) * cos(x[1]) * e;
  u[1] = -cos(x[0]) * sin(x[1]) * e;
  u[2] = 0;
  *p = 0.25 * c->rho * (cos(2 * x[0]) + cos(2 * x[1])) * e * e;
}

static void abc3d(const double x[3], double t, double u[3], double *p, void *ctx) {
  const tg_ctx *c = ctx;
  double e = exp(-c->nu * t);
  u[0] = (c->A * sin(x[2]) + c->C * cos(x[1])) * e;
  u[1] = (c->B * sin(x[0]) + c->A * cos(x[2])) * e;
  u[2] = (c->C * sin(x[1]) + c->B * cos(x[0])) * e;
  *p = -0.5 * c->rho * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

typedef struct {
  double h, eu, ep, rate, wall;
  double *u; /* the final velocity error u - u_exact(T), components one after the other (caller frees) */
  size_t nu;
} result;

static result run(int dim, int N, int conv, tg_ctx *ctx, double T, double umax) {
  const double L = 2 * IBV_PI, h = L / N;
  const int n[3] = {N, N, dim == 2 ? 1 : N}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, ctx->rho, ctx->nu * ctx->rho, conv);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  fc_exact_fn f = dim == 2 ? tg2d : abc3d;
  fc_set(fl, f, ctx, 0, 0, 0);
  fc_ok(ibv_fluid_init_pressure(fl, NULL, &err), &err);
  int steps = (int)ceil(T / (0.4 * h / umax));
  double dt = T / steps;
  double E0 = ibv_fluid_kinetic_energy(fl);
  double t0 = vh_now();
  for (int s = 0; s < steps; s++) fc_ok(ibv_fluid_step(fl, dt, NULL, &err), &err);
  result r;
  r.wall = vh_now() - t0;
  r.h = h;
  fc_errors(fl, f, ctx, T, T - 0.5 * dt, &r.eu, &r.ep);
  r.rate = -log(ibv_fluid_kinetic_energy(fl) / E0) / T;
  r.nu = 0;
  for (int c = 0; c < 3; c++) r.nu += ibv_grid_size(&g, c);
  r.u = malloc(r.nu * sizeof(double));
  size_t off = 0;
  for (int c = 0; c < 3; c++) {
    const double *a = ibv_fluid_velocity(fl, c);
    for (int kk = 0; kk < ibv_grid_count(&g, c, 2); kk++)
      for (int j = 0; j < ibv_grid_count(&g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(&g, c, 0); i++) {
          double x[3], ue[3], pe;
          fc_point(&g, c, i, j, kk, x);
          f(x, T, ue, &pe, ctx);
          r.u[off++] = a[ibv_grid_index(&g, c, i, j, kk)] - ue[c];
        }
  }
  ibv_fluid_free(fl);
  return r;
}

/* Both schemes on every grid of the sweep, then the bounds of the header. */
static int sweep(const char *case_name, int dim, const int *Ns, int nN, tg_ctx *ctx, double umax, double exact_rate,
                 FILE *tab) {
  const int convs[2] = {IBV_CONV_CENTRED, IBV_CONV_UPWIND3};
  const char *labels[2] = {"centred", "upwind3"};
  result r[2][8];
  double d[8], hs[8], tstart = vh_now();
  for (int q = 0; q < 2; q++) {
    printf("%s (%s convection)\n  %5s %10s %12s %6s %12s %6s %12s %6s %8s\n", case_name, labels[q], "N", "h", "err_u",
           "ord", "err_p", "ord", "err_rate", "ord", "wall_s");
    result *x = r[q];
    for (int i = 0; i < nN; i++) {
      x[i] = run(dim, Ns[i], convs[q], ctx, 1.0, umax);
      double ou = i ? vh_order(x[i - 1].eu, x[i - 1].h, x[i].eu, x[i].h) : NAN;
      double op = i ? vh_order(x[i - 1].ep, x[i - 1].h, x[i].ep, x[i].h) : NAN;
      double er = fabs(x[i].rate - exact_rate);
      double or = i ? vh_order(fabs(x[i - 1].rate - exact_rate), x[i - 1].h, er, x[i].h) : NAN;
      printf("  %5d %10.5f %12.4e %6.2f %12.4e %6.2f %12.4e %6.2f %8.3f\n", Ns[i], x[i].h, x[i].eu, ou, x[i].ep, op, er,
             or, x[i].wall);
      vh_error_time(case_name, Ns[i], x[i].eu, x[i].wall);
      if (tab)
        fprintf(tab, "%s %d %.8g %.6e %.4f %.6e %.4f %.6e %.4f %.4f\n", labels[q], Ns[i], x[i].h, x[i].eu, ou, x[i].ep,
                op, er, or, x[i].wall);
    }
  }
  /* the difference of the two schemes' velocities, and what the two-term model predicts */
  printf("%s: upwind3 - centred\n  %5s %12s %6s\n", case_name, "N", "|u_up-u_c|", "ord");
  for (int i = 0; i < nN; i++) {
    hs[i] = r[0][i].h;
    d[i] = 0;
    for (size_t j = 0; j < r[0][i].nu; j++) d[i] = vh_max(d[i], fabs(r[1][i].u[j] - r[0][i].u[j]));
    double od = i ? vh_order(d[i - 1], hs[i - 1], d[i], hs[i]) : NAN;
    printf("  %5d %12.4e %6.2f\n", Ns[i], d[i], od);
    if (tab) fprintf(tab, "# difference N %d max|u_up-u_c| %.6e order %.4f\n", Ns[i], d[i], od);
  }
  int k = nN - 1;
  double wall = vh_now() - tstart;
  char q[128];
  int ok = 1;
  /* centred: a pure O(h^2) error, every order asserted on the finest pair */
  double ou = vh_order(r[0][k - 1].eu, r[0][k - 1].h, r[0][k].eu, r[0][k].h);
  double op = vh_order(r[0][k - 1].ep, r[0][k - 1].h, r[0][k].ep, r[0][k].h);
  double or = vh_order(fabs(r[0][k - 1].rate - exact_rate), r[0][k - 1].h, fabs(r[0][k].rate - exact_rate), r[0][k].h);
  ok &= vh_check(case_name, "order u Linf, finest pair (centred)", ou, ">= 1.9", ou >= 1.9, wall);
  ok &= vh_check(case_name, "order p Linf, finest pair (centred)", op, ">= 1.9", op >= 1.9, wall);
  ok &= vh_check(case_name, "order decay rate, finest pair (centred)", or, ">= 1.9", or >= 1.9, wall);
  /* upwind3 = centred + an O(h^3) velocity difference */
  double od = vh_order(d[k - 1], hs[k - 1], d[k], hs[k]);
  ok &= vh_check(case_name, "order |u_up - u_c|, finest pair", od, ">= 2.8 (design 3)", od >= 2.8, wall);
  /* The model: upwind3's error field is e_c + d with e_c = O(h^2) (the centred error) and
   * d = O(h^3) (the difference). From the finest grid's two fields alone it predicts the error
   * on the grid before as max|4 e_c + 8 d|, so upwind3's finest-pair order as
   * log2(max|4 e_c + 8 d| / max|e_c + d|); the observed order must agree. */
  double n1 = 0, n2 = 0;
  for (size_t j = 0; j < r[0][k].nu; j++) {
    double ec = r[0][k].u[j], dd = r[1][k].u[j] - ec;
    n1 = vh_max(n1, fabs(4 * ec + 8 * dd));
    n2 = vh_max(n2, fabs(ec + dd));
  }
  double pred = log(n1 / n2) / log(2.0);
  double obs = vh_order(r[1][k - 1].eu, hs[k - 1], r[1][k].eu, hs[k]);
  snprintf(q, sizeof q, "upwind3 finest-pair order u - model %.2f", pred);
  ok &= vh_check(case_name, q, obs - pred, "within +- 0.15", fabs(obs - pred) <= 0.15, wall);
  /* the same for the decay rate, a signed scalar: rate error = centred's + the difference */
  double rc1 = r[0][k - 1].rate - exact_rate, rc2 = r[0][k].rate - exact_rate;
  double rd1 = r[1][k - 1].rate - r[0][k - 1].rate, rd2 = r[1][k].rate - r[0][k].rate;
  double odr = vh_order(fabs(rd1), hs[k - 1], fabs(rd2), hs[k]);
  ok &= vh_check(case_name, "order rate_up - rate_c, finest pair", odr, ">= 2.8 (design 3)", odr >= 2.8, wall);
  double predr = log(fabs(4 * rc2 + 8 * rd2) / fabs(rc2 + rd2)) / log(2.0);
  double obsr = vh_order(fabs(rc1 + rd1), hs[k - 1], fabs(rc2 + rd2), hs[k]);
  snprintf(q, sizeof q, "upwind3 finest-pair order rate - model %.2f", predr);
  ok &= vh_check(case_name, q, obsr - predr, "within +- 0.15", fabs(obsr - predr) <= 0.15, wall);
  double opu = vh_order(r[1][k - 1].ep, r[1][k - 1].h, r[1][k].ep, r[1][k].h);
  ok &= vh_check(case_name, "order p Linf, finest pair (upwind3)", opu, ">= 1.8", opu >= 1.8, wall);
  snprintf(q, sizeof q, "finest rel. decay-rate error (upwind3)");
  double rel = fabs(r[1][k].rate - exact_rate) / exact_rate;
  ok &= vh_check(case_name, q, rel, "<= 1e-3", rel <= 1e-3, wall);
  for (int i = 0; i < nN; i++) free(r[0][i].u), free(r[1][i].u);
  return ok;
}

/* Order in time alone: one 2-D grid (N = 64, centred and upwind), dt = T/8 .. T/64 against a
 * run with dt = T/1024 on the same grid, so the spatial error cancels out of the difference.
 * Velocity is compared at T; each run's pressure p^{n-1/2} at T - dt/2 is compared with the
 * reference pressure at that time, interpolated linearly in time from the reference's last
 * two pressures. Bound: first-to-last order in dt >= 1.8. */
static void run_steps(int N, int conv, tg_ctx *ctx, int steps, double *u_out, double *p_out, double *p_prev_out,
                      size_t *nu, size_t *np) {
  const double L = 2 * IBV_PI, h = L / N, T = 1.0;
  const int n[3] = {N, N, 1}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, ctx->rho, ctx->nu * ctx->rho, conv);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  fc_set(fl, tg2d, ctx, 0, 0, 0);
  fc_ok(ibv_fluid_init_pressure(fl, NULL, &err), &err);
  double dt = T / steps;
  size_t n0 = ibv_grid_size(&g, 0), n1 = ibv_grid_size(&g, 1), nc = ibv_grid_size(&g, IBV_CELL);
  for (int s = 0; s < steps; s++) {
    if (s == steps - 1 && p_prev_out) memcpy(p_prev_out, ibv_fluid_pressure(fl), nc * sizeof(double));
    fc_ok(ibv_fluid_step(fl, dt, NULL, &err), &err);
  }
  memcpy(u_out, ibv_fluid_velocity(fl, 0), n0 * sizeof(double));
  memcpy(u_out + n0, ibv_fluid_velocity(fl, 1), n1 * sizeof(double));
  memcpy(p_out, ibv_fluid_pressure(fl), nc * sizeof(double));
  *nu = n0 + n1;
  *np = nc;
  ibv_fluid_free(fl);
}

static int time_sweep(int conv, const char *label, tg_ctx *ctx, FILE *tab) {
  const int N = 64, ref_steps = 1024, nS = 4, S[] = {8, 16, 32, 64};
  size_t maxn = (size_t)2 * N * N;
  double *ur = malloc(maxn * sizeof *ur), *pr = malloc(maxn * sizeof *pr), *pr_prev = malloc(maxn * sizeof *pr_prev),
         *u = malloc(maxn * sizeof *u), *p = malloc(maxn * sizeof *p);
  size_t nu, np;
  double t0 = vh_now();
  run_steps(N, conv, ctx, ref_steps, ur, pr, pr_prev, &nu, &np);
  double eu[8], ep[8], dts[8];
  printf("taylor-green-2d time order (%s, N = %d, reference dt = T/%d)\n  %6s %12s %6s %12s %6s\n", label, N, ref_steps,
         "steps", "err_u", "ord", "err_p", "ord");
  for (int i = 0; i < nS; i++) {
    run_steps(N, conv, ctx, S[i], u, p, NULL, &nu, &np);
    dts[i] = 1.0 / S[i];
    eu[i] = ep[i] = 0;
    /* reference pressure at T - dt/2: linear in time between p^{ref}(T - 3 dr/2) and
     * p^{ref}(T - dr/2) extrapolated; dr = T/1024 is so small that its own O(dr) offset from
     * T - dt/2 is corrected by this linear interpolation to O(dt^2 dr) */
    double dr = 1.0 / ref_steps, tq = 1.0 - 0.5 * dts[i], ta = 1.0 - 1.5 * dr, tb = 1.0 - 0.5 * dr;
    double wb = (tq - ta) / (tb - ta);
    double mp = 0, mr = 0;
    for (size_t j = 0; j < np; j++) {
      mp += p[j];
      mr += (1 - wb) * pr_prev[j] + wb * pr[j];
    }
    mp /= (double)np;
    mr /= (double)np;
    for (size_t j = 0; j < nu; j++) eu[i] = vh_max(eu[i], fabs(u[j] - ur[j]));
    for (size_t j = 0; j < np; j++)
      ep[i] = vh_max(ep[i], fabs((p[j] - mp) - ((1 - wb) * pr_prev[j] + wb * pr[j] - mr)));
    double ou = i ? vh_order(eu[i - 1], dts[i - 1], eu[i], dts[i]) : NAN;
    double op = i ? vh_order(ep[i - 1], dts[i - 1], ep[i], dts[i]) : NAN;
    printf("  %6d %12.4e %6.2f %12.4e %6.2f\n", S[i], eu[i], ou, ep[i], op);
    if (tab)
      fprintf(tab, "# time-order %s steps %d dt %.6g err_u %.6e err_p %.6e\n", label, S[i], dts[i], eu[i], ep[i]);
  }
  double wall = vh_now() - t0;
  double ou = vh_order(eu[0], dts[0], eu[nS - 1], dts[nS - 1]);
  double op = vh_order(ep[0], dts[0], ep[nS - 1], dts[nS - 1]);
  char q[128];
  int ok = 1;
  snprintf(q, sizeof q, "order in dt u Linf (%s)", label);
  ok &= vh_check("taylor-green-2d", q, ou, ">= 1.8", ou >= 1.8, wall);
  snprintf(q, sizeof q, "order in dt p Linf (%s)", label);
  ok &= vh_check("taylor-green-2d", q, op, ">= 1.8", op >= 1.8, wall);
  free(ur);
  free(pr);
  free(pr_prev);
  free(u);
  free(p);
  return ok;
}

int main(void) {
  int ok = 1;
  const int full = vh_full_scale();
  {
    tg_ctx ctx = {0.05, 1.0, 0, 0, 0};
    const int Ns[] = {32, 64, 128, 256, 512};
    int nN = full ? 5 : 4;
    FILE *tab =
        vh_table_open("taylor-green-2d", "convection N h err_u order_u err_p order_p err_rate order_rate wall_s");
    ok &= sweep("taylor-green-2d", 2, Ns, nN, &ctx, 1.0, 4 * ctx.nu, tab);
    ok &= time_sweep(IBV_CONV_UPWIND3, "upwind3", &ctx, tab);
    ok &= time_sweep(IBV_CONV_CENTRED, "centred", &ctx, tab);
    if (tab) fclose(tab);
  }
  {
    tg_ctx ctx = {0.1, 1.0, 1.0, 0.8, 0.6};
    const int Ns[] = {16, 32, 64, 128};
    int nN = full ? 4 : 3;
    FILE *tab =
        vh_table_open("taylor-green-3d", "convection N h err_u order_u err_p order_p err_rate order_rate wall_s");
    ok &= sweep("taylor-green-3d", 3, Ns, nN, &ctx, 2.4, 2 * ctx.nu, tab);
    if (tab) fclose(tab);
  }
  return ok ? 0 : 1;
}
