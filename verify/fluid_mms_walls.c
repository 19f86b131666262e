/* fluid_mms_walls.c -- manufactured solution with no-slip walls (case mms-walls).
 *
 * Box [0,1]^2 x [0,1/2], no-slip walls in x and y, periodic in z. The velocity
 *     u =  pi sin^2(pi x) sin(2 pi y) Z(z) g(t),
 *     v = -pi sin(2 pi x) sin^2(pi y) Z(z) g(t),        Z = 1 + cos(4 pi z) / 2,
 *     w =  sin(pi x) sin(pi y) g(t),                     g = cos(2t),
 * is (u, v) = (psi_y, -psi_x) for psi = sin^2(pi x) sin^2(pi y) Z g, plus a z-independent w,
 * so div u = 0; every component vanishes on the walls. The pressure is
 *     p = sin(pi x) cos(pi y) cos(4 pi z) g(t),
 * with a nonzero normal derivative at the walls (nothing is arranged to help the projection).
 * The forcing that makes this an exact solution,
 *     f = rho (du/dt + (u . grad) u) + grad p - mu Lap u,
 * separates in time as f = g'(t) F1(x) + g(t) F2(x) + g(t)^2 F3(x); F1..F3 are evaluated
 * analytically once per face and combined at t^{n+1/2} each step.
 *
 * Expected: velocity second order in max norm (refining h and dt together, CFL 0.4), asserted
 * for centred convection; the default upwind-biased scheme is run too and its (pre-asymptotic)
 * orders reported, see the comment in main();
 * pressure: the incremental projection's artificial Neumann condition at the walls leaves a
 * numerical boundary layer, which in the standard (non-rotational) form makes the max-norm
 * pressure error first order (Guermond, Minev & Shen, CMAME 2006); with the rotational
 * correction used here (fluid.h) the layer is weaker, and what this case measures is second
 * order: finest-pair orders 1.98 (centred) and 2.28 (upwind3, still pre-asymptotic: 2.61 on
 * the pair before) for N = 16, 32, 64. The bound asserted is the scheme's design order 2
 * minus the margin 0.2 used for the velocity: >= 1.8 for both schemes, so a return of the
 * first-order boundary layer (which a bound of 0.9 would have let through) fails.
 * rho = 1, mu = 0.05, T = 0.25, grids N x N x N/2 with N = 16, 32, 64 (128 under SCALE=full). */
#include <string.h>

#include "fluid_common.h"

static const double RHO = 1.0, MU = 0.05;

/* One separable factor: value, first and second derivative. */
typedef struct {
  double f, d1, d2;
} fac;

static fac f_sin2(double s, double k) { /* sin^2(k s) */
  fac r = {sin(k * s) * sin(k * s), k * sin(2 * k * s), 2 * k * k * cos(2 * k * s)};
  return r;
}
static fac f_sin(double s, double k) {
  fac r = {sin(k * s), k * cos(k * s), -k * k * sin(k * s)};
  return r;
}
static fac f_cos(double s, double k) {
  fac r = {cos(k * s), -k * sin(k * s), -k * k * cos(k * s)};
  return r;
}
static fac f_Z(double z) {
  fac r = {1 + 0.5 * cos(4 * IBV_PI * z), -2 * IBV_PI * sin(4 * IBV_PI * z),
           -8 * IBV_PI * IBV_PI * cos(4 * IBV_PI * z)};
  return r;
}
static fac f_one(void) {
  fac r = {1, 0, 0};
  return r;
}

/* Spatial part of field c (0,1,2 velocity; 3 pressure) at x: value, gradient, Laplacian. */
static void spatial(int c, const double x[3], double *val, double grad[3], double *lap) {
  fac A, B, C;
  double K = 1;
  switch (c) {
    case 0:
      K = IBV_PI;
      A = f_sin2(x[0], IBV_PI);
      B = f_sin(x[1], 2 * IBV_PI);
      C = f_Z(x[2]);
      break;
    case 1:
      K = -IBV_PI;
      A = f_sin(x[0], 2 * IBV_PI);
      B = f_sin2(x[1], IBV_PI);
      C = f_Z(x[2]);
      break;
    case 2:
      A = f_sin(x[0], IBV_PI);
      B = f_sin(x[1], IBV_PI);
      C = f_one();
      break;
    default:
      A = f_sin(x[0], IBV_PI);
      B = f_cos(x[1], IBV_PI);
      C = f_cos(x[2], 4 * IBV_PI);
      break;
  }
  *val = K * A.f * B.f * C.f;
  grad[0] = K * A.d1 * B.f * C.f;
  grad[1] = K * A.f * B.d1 * C.f;
  grad[2] = K * A.f * B.f * C.d1;
  *lap = K * (A.d2 * B.f * C.f + A.f * B.d2 * C.f + A.f * B.f * C.d2);
}

static double gt(double t) { return cos(2 * t); }
static double gt1(double t) { return -2 * sin(2 * t); }

static void exact(const double x[3], double t, double u[3], double *p, void *ctx) {
  (void)ctx;
  double gr[3], l;
  for (int c = 0; c < 3; c++) {
    spatial(c, x, &u[c], gr, &l);
    u[c] *= gt(t);
  }
  spatial(3, x, p, gr, &l);
  *p *= gt(t);
}

typedef struct {
  double h, eu, ep, wall;
} result;

static result run(int N, int conv) {
  const int n[3] = {N, N, N / 2}, per[3] = {0, 0, 1};
  const double h = 1.0 / N, lo[3] = {0, 0, 0}, T = 0.25;
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params prm;
  fc_params(&prm, RHO, MU, conv);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &prm, &err), &err);
  /* F1, F2, F3 on the faces of each component */
  double *F[3][3], *force[3];
  for (int c = 0; c < 3; c++) {
    size_t np = ibv_grid_size(&g, c);
    for (int q = 0; q < 3; q++) F[c][q] = calloc(np, sizeof(double));
    force[c] = calloc(np, sizeof(double));
    for (int k = 0; k < ibv_grid_count(&g, c, 2); k++)
      for (int j = 0; j < ibv_grid_count(&g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(&g, c, 0); i++) {
          double x[3], val, gr[3], lap, ua[3], ga[3], la, pv, gp[3], lp;
          fc_point(&g, c, i, j, k, x);
          spatial(c, x, &val, gr, &lap);
          for (int a = 0; a < 3; a++) spatial(a, x, &ua[a], ga, &la);
          spatial(3, x, &pv, gp, &lp);
          size_t id = ibv_grid_index(&g, c, i, j, k);
          F[c][0][id] = RHO * val;
          F[c][1][id] = gp[c] - MU * lap;
          F[c][2][id] = RHO * (ua[0] * gr[0] + ua[1] * gr[1] + ua[2] * gr[2]);
        }
  }
  ibv_fluid_forcing f = {{0, 0, 0}, {force[0], force[1], force[2]}};
  double dt = T / ceil(T / (0.4 * h / 3.2));
  int steps = (int)lround(T / dt);
  fc_set(fl, exact, NULL, 0, 0, 0);
  /* forcing at t = 0 for the initial pressure, then at each t^{n+1/2} */
  double t0 = vh_now();
  for (int s = 0; s <= steps; s++) {
    double t = s == 0 ? 0 : (s - 0.5) * dt;
    double a1 = gt1(t), a2 = gt(t), a3 = gt(t) * gt(t);
    for (int c = 0; c < 3; c++) {
      size_t np = ibv_grid_size(&g, c);
      for (size_t id = 0; id < np; id++) force[c][id] = a1 * F[c][0][id] + a2 * F[c][1][id] + a3 * F[c][2][id];
    }
    if (s == 0)
      fc_ok(ibv_fluid_init_pressure(fl, &f, &err), &err);
    else
      fc_ok(ibv_fluid_step(fl, dt, &f, &err), &err);
  }
  result r;
  r.wall = vh_now() - t0;
  r.h = h;
  fc_errors(fl, exact, NULL, T, T - 0.5 * dt, &r.eu, &r.ep);
  for (int c = 0; c < 3; c++) {
    for (int q = 0; q < 3; q++) free(F[c][q]);
    free(force[c]);
  }
  ibv_fluid_free(fl);
  return r;
}

int main(void) {
  const int full = vh_full_scale();
  const int Ns[] = {16, 32, 64, 128};
  const int nN = full ? 4 : 3;
  const int convs[2] = {IBV_CONV_CENTRED, IBV_CONV_UPWIND3};
  const char *names[2] = {"centred", "upwind3"};
  result r[2][4];
  double t_all = vh_now();
  int ok = 1;
  FILE *tab = vh_table_open("mms-walls", "convection N h err_u_Linf order_u err_p_Linf order_p wall_s");
  for (int q = 0; q < 2; q++) {
    printf("mms-walls (%s convection)\n  %5s %10s %12s %6s %12s %6s %8s\n", names[q], "N", "h", "err_u", "ord", "err_p",
           "ord", "wall_s");
    for (int i = 0; i < nN; i++) {
      result *x = r[q];
      x[i] = run(Ns[i], convs[q]);
      double ou = i ? vh_order(x[i - 1].eu, x[i - 1].h, x[i].eu, x[i].h) : NAN;
      double op = i ? vh_order(x[i - 1].ep, x[i - 1].h, x[i].ep, x[i].h) : NAN;
      printf("  %5d %10.6f %12.4e %6.2f %12.4e %6.2f %8.3f\n", Ns[i], x[i].h, x[i].eu, ou, x[i].ep, op, x[i].wall);
      if (tab)
        fprintf(tab, "%s %d %.8g %.6e %.4f %.6e %.4f %.4f\n", names[q], Ns[i], x[i].h, x[i].eu, ou, x[i].ep, op,
                x[i].wall);
    }
  }
  if (tab) fclose(tab);
  int k = nN - 1;
  double wall = vh_now() - t_all;
  /* The order bounds are asserted on the centred sweep, whose error is a pure O(h^2) term.
   * The upwind-biased sweep's O(h^3) convection error (coefficient ~ |u| h^3 / 12 times the
   * fourth derivative, large for this field) has the opposite sign and cancels part of the
   * O(h^2) error at these resolutions: its pairwise velocity orders are 1.76, 1.47, 1.80 for
   * N = 16 -> 32 -> 64 -> 128 -- pre-asymptotic, printed and tabulated but not asserted. What is
   * asserted for it is that its error does not exceed the centred scheme's on the finest grid,
   * and the pressure order. */
  double ou = vh_order(r[0][k - 1].eu, r[0][k - 1].h, r[0][k].eu, r[0][k].h);
  double op = vh_order(r[0][k - 1].ep, r[0][k - 1].h, r[0][k].ep, r[0][k].h);
  ok &= vh_check("mms-walls", "order u Linf, finest pair (centred)", ou, ">= 1.8", ou >= 1.8, wall);
  ok &= vh_check("mms-walls", "order p Linf, finest pair (centred)", op, ">= 1.8", op >= 1.8, wall);
  double opu = vh_order(r[1][k - 1].ep, r[1][k - 1].h, r[1][k].ep, r[1][k].h);
  ok &= vh_check("mms-walls", "order p Linf, finest pair (upwind3)", opu, ">= 1.8", opu >= 1.8, wall);
  double ratio = r[1][k].eu / r[0][k].eu;
  ok &= vh_check("mms-walls", "err u upwind3 / centred, finest", ratio, "<= 1", ratio <= 1, wall);
  return ok ? 0 : 1;
}
