/* fluid_taylor_green.c -- Taylor-Green vortex (2-D slab) and a 3-D Beltrami vortex, periodic.
 *
 * Case taylor-green-2d. On [0, 2 pi]^2 (one cell thick in z, periodic in every axis) the
 * Navier-Stokes equations have the exact decaying solution
 *     u =  sin x cos y e^{-2 nu t},   v = -cos x sin y e^{-2 nu t},   w = 0,
 *     p = (rho/4) (cos 2x + cos 2y) e^{-4 nu t},
 * whose kinetic energy decays as e^{-4 nu t}. The scheme is second order in h and dt
 * (fluid.h: Crank-Nicolson, AB2 with a midpoint start, incremental projection with the
 * rotational pressure correction), so refining h and dt together (fixed CFL) the max-norm
 * errors of u (at t = T) and p (at T - dt/2, the pressure's time level) must fall with
 * observed order from the coarsest to the finest grid >= 1.8, for centred and for the
 * default upwind-biased convection. (The upwind scheme's O(h^3) convection error has the opposite
 * sign to the O(h^2) error of the rest and cancels it near N = 64..128, so its pairwise
 * orders dip below 2 there before they recover, e.g. 0.3 at 64->128 and 1.5 at 128->256;
 * a pairwise bound would measure that cancellation, not the order.) The measured energy decay rate
 * -ln(E(T)/E(0))/T must converge to 4 nu at order >= 1.8 too.
 *
 * Case taylor-green-3d. The classical 3-D Taylor-Green vortex has no closed-form solution,
 * so the 3-D check uses the Arnold-Beltrami-Childress flow, an exact 3-D solution in which
 * every component depends on two coordinates:
 *     u = (A sin z + C cos y, B sin x + A cos z, C sin y + B cos x) e^{-nu t},
 * with curl u = u, so (u . grad) u = grad |u|^2/2 and p = -rho |u|^2 / 2. Same bounds.
 *
 * Failure: an order below 1.8 on velocity or pressure, or of the decay rate.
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
} result;

static result run(int dim, int N, int conv, tg_ctx *ctx, double T, double umax) {
  const double L = 2 * acos(-1.0), h = L / N;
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
  ibv_fluid_free(fl);
  return r;
}

static int sweep(const char *case_name, int dim, int conv, const char *label, const int *Ns, int nN,
                 tg_ctx *ctx, double umax, double exact_rate, FILE *tab) {
  result r[8];
  double tstart = vh_now();
  printf("%s (%s convection)\n  %5s %10s %12s %6s %12s %6s %12s %6s %8s\n", case_name, label, "N",
         "h", "err_u", "ord", "err_p", "ord", "err_rate", "ord", "wall_s");
  for (int i = 0; i < nN; i++) {
    r[i] = run(dim, Ns[i], conv, ctx, 1.0, umax);
    double ou = i ? vh_order(r[i - 1].eu, r[i - 1].h, r[i].eu, r[i].h) : NAN;
    double op = i ? vh_order(r[i - 1].ep, r[i - 1].h, r[i].ep, r[i].h) : NAN;
    double er = fabs(r[i].rate - exact_rate);
    double or = i ? vh_order(fabs(r[i - 1].rate - exact_rate), r[i - 1].h, er, r[i].h) : NAN;
    printf("  %5d %10.5f %12.4e %6.2f %12.4e %6.2f %12.4e %6.2f %8.3f\n", Ns[i], r[i].h, r[i].eu,
           ou, r[i].ep, op, er, or, r[i].wall);
    if (tab)
      fprintf(tab, "%s %d %.8g %.6e %.4f %.6e %.4f %.6e %.4f %.4f\n", label, Ns[i], r[i].h, r[i].eu,
              ou, r[i].ep, op, er, or, r[i].wall);
  }
  int k = nN - 1;
  double wall = vh_now() - tstart;
  /* The bound is on the order from the coarsest to the finest grid of the sweep,
   * log(e_first / e_last) / log(h_first / h_last): it says e <= C h^1.8 across the sweep.
   * Pairwise orders (printed) are not used: upwind-biased convection adds a third-order
   * error of the opposite sign to the second-order one, and they dip where the two cancel
   * (see the header). Both schemes get the same rule. */
  double ou = vh_order(r[0].eu, r[0].h, r[k].eu, r[k].h);
  double op = vh_order(r[0].ep, r[0].h, r[k].ep, r[k].h);
  double or = vh_order(fabs(r[0].rate - exact_rate), r[0].h, fabs(r[k].rate - exact_rate), r[k].h);
  const char *how = "first-to-last";
  char q[128];
  int ok = 1;
  snprintf(q, sizeof q, "order u Linf, %s (%s)", how, label);
  ok &= vh_check(case_name, q, ou, ">= 1.8", ou >= 1.8, wall);
  snprintf(q, sizeof q, "order p Linf, %s (%s)", how, label);
  ok &= vh_check(case_name, q, op, ">= 1.8", op >= 1.8, wall);
  snprintf(q, sizeof q, "order decay rate, %s (%s)", how, label);
  ok &= vh_check(case_name, q, or, ">= 1.8", or >= 1.8, wall);
  snprintf(q, sizeof q, "finest rel. decay-rate error (%s)", label);
  double rel = fabs(r[k].rate - exact_rate) / exact_rate;
  ok &= vh_check(case_name, q, rel, "<= 1e-3", rel <= 1e-3, wall);
  return ok;
}

/* Order in time alone: one 2-D grid (N = 64, centred and upwind), dt = T/8 .. T/64 against a
 * run with dt = T/1024 on the same grid, so the spatial error cancels out of the difference.
 * Velocity is compared at T; each run's pressure p^{n-1/2} at T - dt/2 is compared with the
 * reference pressure at that time, interpolated linearly in time from the reference's last
 * two pressures. Bound: first-to-last order in dt >= 1.8. */
static void run_steps(int N, int conv, tg_ctx *ctx, int steps, double *u_out, double *p_out,
                      double *p_prev_out, size_t *nu, size_t *np) {
  const double L = 2 * acos(-1.0), h = L / N, T = 1.0;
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
    if (s == steps - 1 && p_prev_out)
      memcpy(p_prev_out, ibv_fluid_pressure(fl), nc * sizeof(double));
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
  double *ur = malloc(maxn * sizeof *ur), *pr = malloc(maxn * sizeof *pr),
         *pr_prev = malloc(maxn * sizeof *pr_prev), *u = malloc(maxn * sizeof *u),
         *p = malloc(maxn * sizeof *p);
  size_t nu, np;
  double t0 = vh_now();
  run_steps(N, conv, ctx, ref_steps, ur, pr, pr_prev, &nu, &np);
  double eu[8], ep[8], dts[8];
  printf("taylor-green-2d time order (%s, N = %d, reference dt = T/%d)\n  %6s %12s %6s %12s %6s\n",
         label, N, ref_steps, "steps", "err_u", "ord", "err_p", "ord");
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
    if (tab) fprintf(tab, "# time-order %s steps %d dt %.6g err_u %.6e err_p %.6e\n", label, S[i],
                     dts[i], eu[i], ep[i]);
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
  free(ur); free(pr); free(pr_prev); free(u); free(p);
  return ok;
}

int main(void) {
  int ok = 1;
  const int full = vh_full_scale();
  {
    tg_ctx ctx = {0.05, 1.0, 0, 0, 0};
    const int Ns[] = {32, 64, 128, 256, 512};
    int nN = full ? 5 : 4;
    FILE *tab = vh_table_open("taylor-green-2d",
                              "convection N h err_u order_u err_p order_p err_rate order_rate wall_s");
    ok &= sweep("taylor-green-2d", 2, IBV_CONV_UPWIND3, "upwind3", Ns, nN, &ctx, 1.0, 4 * ctx.nu, tab);
    ok &= sweep("taylor-green-2d", 2, IBV_CONV_CENTRED, "centred", Ns, nN, &ctx, 1.0, 4 * ctx.nu, tab);
    ok &= time_sweep(IBV_CONV_UPWIND3, "upwind3", &ctx, tab);
    ok &= time_sweep(IBV_CONV_CENTRED, "centred", &ctx, tab);
    if (tab) fclose(tab);
  }
  {
    tg_ctx ctx = {0.1, 1.0, 1.0, 0.8, 0.6};
    const int Ns[] = {16, 32, 64, 128};
    int nN = full ? 4 : 3;
    FILE *tab = vh_table_open("taylor-green-3d",
                              "convection N h err_u order_u err_p order_p err_rate order_rate wall_s");
    ok &= sweep("taylor-green-3d", 3, IBV_CONV_UPWIND3, "upwind3", Ns, nN, &ctx, 2.4, 2 * ctx.nu, tab);
    if (full)
      ok &= sweep("taylor-green-3d", 3, IBV_CONV_CENTRED, "centred", Ns, nN, &ctx, 2.4, 2 * ctx.nu, tab);
    if (tab) fclose(tab);
  }
  return ok ? 0 : 1;
}
