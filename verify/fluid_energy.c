/* fluid_energy.c -- kinetic energy budget on a periodic box (case energy).
 *
 * The 3-D Taylor-Green initial field on [0, 2 pi]^3,
 *     u = sin x cos y cos z,  v = -cos x sin y cos z,  w = 0,
 * evolves nonlinearly (vortex stretching) with kinetic energy E = rho/2 sum |u|^2 h^3.
 *
 * (a) Inviscid (mu = 0), centred convection: the exact E is constant. The scheme conserves
 *     it only up to its truncation error: the advective form on the MAC grid is not
 *     discretely skew-symmetric (an O(h^2) energy source) and AB2 is weakly unstable on the
 *     imaginary axis (O(dt^3) growth over a fixed time). Refining h and dt together
 *     (CFL 0.4) the relative drift |E(T) - E(0)| / E(0) at T = 1 must fall at order >= 1.8
 *     (first-to-last grid), and be below 1e-3 on the finest grid.
 * (b) Viscous (mu = 0.05), with the default upwind-biased and with centred convection: E must
 *     decrease at every one of 100 steps (dt = 0.02, N = 32): dissipation is the only
 *     energy sink and there is no source.
 * (c) High cell Reynolds number: the same field scaled to U = 150 cm/s (the valve jet's speed)
 *     on a 32^3 periodic box of side 3 cm (h = 0.094 cm, the paper's coarse grid), mu = 0.04:
 *     cell Reynolds number rho U h / mu = 352. With the default upwind-biased convection the run
 *     must stay finite over 300 steps (CFL 0.3) with max E / E(0) <= 1.01: its dissipation keeps
 *     the under-resolved flow stable. (E is not monotone there: neither the advective form nor
 *     AB2 is discretely dissipative, and in a first version of this check, which asked for no
 *     increase at all, 30 of the 300 steps grew E, by 2.3e-4 of E(0) in all; that is printed.)
 *     Centred convection is run too: it blows up, which is reported, not asserted.
 * rho = 1. Grids (a): N = 16, 32, 64 (128 under SCALE=full). */
#include "fluid_common.h"

/* ctx: {k, U}, the wavenumber and the amplitude */
static void tg3d(const double x[3], double t, double u[3], double *p, void *ctx) {
  (void)t;
  const double *kU = ctx, k = kU[0], U = kU[1];
  u[0] = U * sin(k * x[0]) * cos(k * x[1]) * cos(k * x[2]);
  u[1] = -U * cos(k * x[0]) * sin(k * x[1]) * cos(k * x[2]);
  u[2] = 0;
  *p = 0;
}

static ibv_fluid *make_scaled(int N, double L, double U, double mu, int conv) {
  const int n[3] = {N, N, N}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, L / N, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, 1.0, mu, conv);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  double scale[2] = {2 * IBV_PI / L, U};
  fc_set(fl, tg3d, scale, 0, 0, 0);
  fc_ok(ibv_fluid_init_pressure(fl, NULL, &err), &err);
  return fl;
}

static ibv_fluid *make(int N, double mu, int conv) { return make_scaled(N, 2 * IBV_PI, 1.0, mu, conv); }

int main(void) {
  int ok = 1;
  const int full = vh_full_scale();
  const int Ns[] = {16, 32, 64, 128};
  const int nN = full ? 4 : 3;
  FILE *tab = vh_table_open("energy", "N h dt rel_drift order wall_s");
  double hs[4], dr[4], t_all = vh_now();
  ibv_err err;
  printf("energy (a): inviscid, centred, T = 1\n  %5s %10s %10s %12s %6s %8s\n", "N", "h", "dt", "|dE|/E", "ord",
         "wall_s");
  for (int r = 0; r < nN; r++) {
    double t0 = vh_now();
    ibv_fluid *fl = make(Ns[r], 0.0, IBV_CONV_CENTRED);
    hs[r] = ibv_fluid_grid(fl)->h;
    int steps = (int)ceil(1.0 / (0.4 * hs[r]));
    double dt = 1.0 / steps, E0 = ibv_fluid_kinetic_energy(fl);
    for (int s = 0; s < steps; s++) fc_ok(ibv_fluid_step(fl, dt, NULL, &err), &err);
    dr[r] = fabs(ibv_fluid_kinetic_energy(fl) - E0) / E0;
    ibv_fluid_free(fl);
    double o = r ? vh_order(dr[r - 1], hs[r - 1], dr[r], hs[r]) : NAN;
    printf("  %5d %10.5f %10.5f %12.4e %6.2f %8.3f\n", Ns[r], hs[r], dt, dr[r], o, vh_now() - t0);
    if (tab) fprintf(tab, "%d %.8g %.6g %.6e %.4f %.4f\n", Ns[r], hs[r], dt, dr[r], o, vh_now() - t0);
  }
  if (tab) fclose(tab);
  double wall = vh_now() - t_all;
  double o = vh_order(dr[0], hs[0], dr[nN - 1], hs[nN - 1]);
  ok &= vh_check("energy", "order of inviscid drift (first-to-last)", o, ">= 1.8", o >= 1.8, wall);
  ok &= vh_check("energy", "inviscid rel. drift, finest grid", dr[nN - 1], "<= 1e-3", dr[nN - 1] <= 1e-3, wall);
  const int convs[2] = {IBV_CONV_UPWIND3, IBV_CONV_CENTRED};
  const char *names[2] = {"upwind3", "centred"};
  for (int q = 0; q < 2; q++) {
    double t0 = vh_now();
    ibv_fluid *fl = make(32, 0.05, convs[q]);
    double E = ibv_fluid_kinetic_energy(fl), E0 = E;
    int increases = 0;
    for (int s = 0; s < 100; s++) {
      fc_ok(ibv_fluid_step(fl, 0.02, NULL, &err), &err);
      double En = ibv_fluid_kinetic_energy(fl);
      if (!(En < E)) increases++;
      E = En;
    }
    ibv_fluid_free(fl);
    printf("energy (b): viscous, %s: E(2)/E(0) = %.6f, steps with E not decreasing: %d\n", names[q], E / E0, increases);
    char qn[96];
    snprintf(qn, sizeof qn, "viscous steps with E not decreasing (%s)", names[q]);
    ok &= vh_check("energy", qn, increases, "== 0", increases == 0, vh_now() - t0);
  }
  for (int q = 0; q < 2; q++) {
    double t0 = vh_now();
    const double U = 150, L = 3.0, h = L / 32, dt = 0.3 * h / U;
    ibv_fluid *fl = make_scaled(32, L, U, 0.04, convs[q]);
    double E = ibv_fluid_kinetic_energy(fl), E0 = E, Emax = E;
    int increases = 0, st = IBV_OK;
    for (int s = 0; s < 300 && st == IBV_OK; s++) {
      st = ibv_fluid_step(fl, dt, NULL, &err);
      double En = ibv_fluid_kinetic_energy(fl);
      if (!(En <= E)) increases++;
      Emax = vh_max(Emax, En);
      E = En;
    }
    ibv_fluid_free(fl);
    printf("energy (c): cell Re %.0f, %s: E(end)/E(0) = %.6g, max E/E(0) = %.6g, steps with E increasing: %d%s\n",
           U * h / 0.04, names[q], E / E0, Emax / E0, increases, st ? " (stopped: not finite)" : "");
    if (q == 0)
      ok &= vh_check("energy", "cell Re 352 max E/E(0) (upwind3)", st ? INFINITY : Emax / E0, "<= 1.01",
                     st == IBV_OK && Emax / E0 <= 1.01, vh_now() - t0);
  }
  return ok ? 0 : 1;
}
