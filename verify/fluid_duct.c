/* fluid_duct.c -- flow in a square duct driven by a uniform body force.
 *
 * The duct is |x|, |y| < a (no-slip walls), periodic in z; a uniform body force G (dyn/cm^3)
 * along z starts at t = 0 on fluid at rest. The flow stays unidirectional, w(x, y, t), and
 * convection vanishes identically (w dw/dz = 0), so
 *     rho dw/dt = mu (w_xx + w_yy) + G,   w = 0 on the walls.
 *
 * Case duct-poiseuille. The steady solution is the classical series (e.g. White, Viscous
 * Fluid Flow, sec. 3-3.3)
 *     w(x,y) = G/(2 mu) (a^2 - x^2)
 *            - 16 G a^2/(mu pi^3) sum_{n odd} (-1)^{(n-1)/2} / n^3
 *                                  cosh(n pi y / 2a) / cosh(n pi / 2) cos(n pi x / 2a).
 * The scheme's steady state is the discrete steady solution, whose error is the truncation
 * error of the 5-point Laplacian with the reflection wall rule: second order in h. Since that
 * fixed point does not depend on dt, the march to it uses time steps spread over the
 * spectrum: cycles of dt_j = 2 / (nu lambda_j), lambda_j = lambda_max / 2^j down to the
 * slowest mode, for which one Crank-Nicolson step multiplies a mode of eigenvalue lambda by
 * (1 - lambda/lambda_j) / (1 + lambda/lambda_j); every mode lies within a factor 2 of some
 * lambda_j, so each cycle damps every mode by at least 3 (30 cycles: 3^-30 ~ 5e-15; a fixed
 * dt would leave Crank-Nicolson's stiff modes ringing at amplitudes near the error measured).
 * rho = mu = 1, a = 1/2. Bound: observed order of the max-norm error of w between the two finest grids >= 1.8,
 * and |u|, |v| <= 1e-12 (the flow stays unidirectional).
 *
 * Case duct-startup. From rest, w is the eigenfunction series
 *     w = G/mu sum_{m,n odd} c_mn / lambda_mn (1 - exp(-nu lambda_mn t)) phi_mn(x,y),
 *     phi_mn = cos(m pi x / 2a) cos(n pi y / 2a),  lambda_mn = (pi/2a)^2 (m^2 + n^2),
 *     c_mn = 16 (-1)^{(m-1)/2 + (n-1)/2} / (pi^2 m n).
 * In time the check uses the same series for the space-discrete problem (the discrete
 * eigenvectors sin(k pi (i+1/2)/n) of the wall rule and eigenvalues 4 sin^2(k pi/2n)/h^2),
 * which isolates the Crank-Nicolson error: at N = 32, t = T = 0.05 (one e-fold of the slowest
 * mode), dt = T/4 .. T/64, bound: order in dt >= 1.8. In space, against the continuous
 * series at T with dt = T/256: order in h >= 1.8 between the two finest grids.
 *
 * Units CGS; the cross-section is [-a, a]^2, z has 2 cells (a 3-D run, not a slab). */
#include <string.h>

#include "fluid_common.h"

static const double A = 0.5, G = 1.0, RHO = 1.0, MU = 1.0;

static double steady_series(double x, double y) {
  double s = 0, ay = fabs(y);
  for (int n = 1; n < 200001; n += 2) {
    double k = n * IBV_PI / (2 * A);
    double ratio = exp(k * (ay - A)) * (1 + exp(-2 * k * ay)) / (1 + exp(-2 * k * A));
    double term = ((n / 2) % 2 ? -1.0 : 1.0) / ((double)n * n * n) * ratio * cos(k * x);
    s += term;
    if (fabs(ratio) < 1e-17) break;
  }
  return G / (2 * MU) * (A * A - x * x) - 16 * G * A * A / (MU * IBV_PI * IBV_PI * IBV_PI) * s;
}

/* The series at the cell centres (x_i, y_j) = -a + (i + 1/2) h of an N x N cross-section,
 * summed separably: cos(m pi x_i / 2a) is tabulated once per m. Terms to m, n < 800: the
 * omitted tail is below 1e-9 for t >= 0.05. */
static void startup_series(int N, double t, double *w) {
  const double nu = MU / RHO, h = 2 * A / N;
  const int M = 400; /* odd m = 2q + 1, q < M */
  double *X = malloc((size_t)M * N * sizeof *X), *tmp = calloc((size_t)M * N, sizeof *tmp);
  for (int q = 0; q < M; q++)
    for (int i = 0; i < N; i++) X[(size_t)q * N + i] = cos((2 * q + 1) * IBV_PI * (-A + (i + 0.5) * h) / (2 * A));
  for (int qn = 0; qn < M; qn++) /* tmp[qn][i] = sum_m C_mn X_m(i) */
    for (int qm = 0; qm < M; qm++) {
      int m = 2 * qm + 1, n = 2 * qn + 1;
      double lam = (IBV_PI / (2 * A)) * (IBV_PI / (2 * A)) * ((double)m * m + (double)n * n);
      double c = 16.0 * (((qm + qn) % 2) ? -1.0 : 1.0) / (IBV_PI * IBV_PI * m * n);
      double C = G / MU * c / lam * (-expm1(-nu * lam * t));
      for (int i = 0; i < N; i++) tmp[(size_t)qn * N + i] += C * X[(size_t)qm * N + i];
    }
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      double s = 0;
      for (int qn = 0; qn < M; qn++) s += tmp[(size_t)qn * N + i] * X[(size_t)qn * N + j];
      w[i + (size_t)N * j] = s;
    }
  free(X);
  free(tmp);
}

/* Space-discrete exact w at cell (i, j) of an N x N cross-section at time t. */
static void discrete_startup(int N, double t, double *w) {
  const double h = 2 * A / N, nu = MU / RHO;
  double *S = malloc((size_t)N * N * sizeof *S), *lam = malloc(N * sizeof *lam), *c = malloc(N * sizeof *c);
  for (int k = 1; k <= N; k++) {
    double norm = 0, sum = 0;
    for (int i = 0; i < N; i++) {
      double s = sin(k * IBV_PI * (i + 0.5) / N);
      S[(k - 1) * N + i] = s;
      norm += s * s;
      sum += s;
    }
    c[k - 1] = sum / norm;
    double sn = sin(k * IBV_PI / (2.0 * N));
    lam[k - 1] = 4 * sn * sn / (h * h);
  }
  double *tmp = calloc((size_t)N * N, sizeof *tmp); /* tmp[l][i] = sum_k what_kl S_k(i) */
  for (int l = 0; l < N; l++)
    for (int k = 0; k < N; k++) {
      double L = lam[k] + lam[l];
      double a = G / MU * c[k] * c[l] / L * (-expm1(-nu * L * t));
      for (int i = 0; i < N; i++) tmp[l * N + i] += a * S[k * N + i];
    }
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      double s = 0;
      for (int l = 0; l < N; l++) s += tmp[l * N + i] * S[l * N + j];
      w[i + (size_t)N * j] = s;
    }
  free(S);
  free(lam);
  free(c);
  free(tmp);
}

static ibv_fluid *make_duct(int N) {
  const int n[3] = {N, N, 2}, per[3] = {0, 0, 1};
  const double h = 2 * A / N, lo[3] = {-A, -A, 0};
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  ibv_fluid_params p;
  fc_params(&p, RHO, MU, IBV_CONV_UPWIND3);
  ibv_fluid *fl;
  fc_ok(ibv_fluid_create(&fl, &g, &p, &err), &err);
  return fl;
}

static void march(ibv_fluid *fl, double dt, int steps) {
  ibv_err err;
  ibv_fluid_forcing f = {{0, 0, G}, {NULL, NULL, NULL}};
  for (int s = 0; s < steps; s++) fc_ok(ibv_fluid_step(fl, dt, &f, &err), &err);
}

/* max |w - ref(x, y)| over the k = 0 layer, and max |u|, |v| over the whole grid. */
static double w_error(ibv_fluid *fl, const double *ref, double *uv) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  const double *w = ibv_fluid_velocity(fl, 2);
  double e = 0;
  for (int k = 0; k < g->n[2]; k++)
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++)
        e = vh_max(e, fabs(w[ibv_grid_index(g, 2, i, j, k)] - ref[i + (size_t)g->n[0] * j]));
  double m = 0;
  for (int c = 0; c < 2; c++) {
    const double *u = ibv_fluid_velocity(fl, c);
    for (size_t id = 0; id < ibv_grid_size(g, c); id++) m = vh_max(m, fabs(u[id]));
  }
  if (uv) *uv = m;
  return e;
}

int main(void) {
  int ok = 1;
  const int full = vh_full_scale();
  const int Ns[] = {16, 32, 64, 128, 256};
  const int nN = full ? 5 : 4;

  /* ---- duct-poiseuille -------------------------------------------------------------- */
  {
    FILE *tab = vh_table_open("duct-poiseuille", "N h err_w_Linf order max_uv steady_residual wall_s");
    double e[8], hs[8], uvmax = 0, resmax = 0, t_all = vh_now();
    printf("duct-poiseuille\n  %5s %10s %12s %6s %12s %12s %8s\n", "N", "h", "err_w", "ord", "max|u,v|", "|dw/dt|",
           "wall_s");
    for (int r = 0; r < nN; r++) {
      int N = Ns[r];
      double h = 2 * A / N, t0 = vh_now();
      ibv_fluid *fl = make_duct(N);
      const double lam_max = 8 / (h * h), lam_min = 2 * IBV_PI * IBV_PI / (4 * A * A);
      for (int cyc = 0; cyc < 30; cyc++)
        for (double lam = lam_max; lam > 0.5 * lam_min; lam *= 0.5) march(fl, 2 * RHO / (MU * lam), 1);
      const ibv_grid *g = ibv_fluid_grid(fl);
      size_t nw = ibv_grid_size(g, 2);
      double *prev = malloc(nw * sizeof *prev);
      memcpy(prev, ibv_fluid_velocity(fl, 2), nw * sizeof *prev);
      march(fl, h, 1);
      double res = 0; /* |w^{n+1} - w^n| / dt after one more step of dt = h */
      for (size_t id = 0; id < nw; id++) res = vh_max(res, fabs(ibv_fluid_velocity(fl, 2)[id] - prev[id]) / h);
      free(prev);
      resmax = vh_max(resmax, res);
      double *ref = malloc((size_t)N * N * sizeof *ref);
      for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
          ref[i + (size_t)N * j] = steady_series(ibv_grid_coord(g, 2, 0, i), ibv_grid_coord(g, 2, 1, j));
      double uv;
      e[r] = w_error(fl, ref, &uv);
      hs[r] = h;
      uvmax = vh_max(uvmax, uv);
      free(ref);
      ibv_fluid_free(fl);
      double wall = vh_now() - t0;
      double o = r ? vh_order(e[r - 1], hs[r - 1], e[r], h) : NAN;
      printf("  %5d %10.6f %12.4e %6.2f %12.3e %12.3e %8.3f\n", N, h, e[r], o, uv, res, wall);
      if (tab) fprintf(tab, "%d %.8g %.6e %.4f %.3e %.3e %.4f\n", N, h, e[r], o, uv, res, wall);
    }
    if (tab) fclose(tab);
    double wall = vh_now() - t_all;
    double o = vh_order(e[nN - 2], hs[nN - 2], e[nN - 1], hs[nN - 1]);
    ok &= vh_check("duct-poiseuille", "order w Linf (finest pair)", o, ">= 1.8", o >= 1.8, wall);
    ok &= vh_check("duct-poiseuille", "max |u|,|v| (unidirectional)", uvmax, "<= 1e-12", uvmax <= 1e-12, wall);
    ok &= vh_check("duct-poiseuille", "max |dw/dt| at the end (steady)", resmax, "<= 1e-9", resmax <= 1e-9, wall);
  }

  /* ---- duct-startup ------------------------------------------------------------------- */
  {
    const double T = 0.05;
    FILE *tab = vh_table_open("duct-startup", "kind N steps dt h err_w_Linf order wall_s");
    double t_all = vh_now();
    /* time: against the space-discrete series at N = 32 */
    const int N = 32, S[] = {4, 8, 16, 32, 64};
    const int nS = 5;
    double *ref = malloc((size_t)N * N * sizeof *ref);
    discrete_startup(N, T, ref);
    double e[8], dts[8];
    printf("duct-startup, time (N = %d, T = %g, against the space-discrete series)\n  %6s %12s %12s %6s\n", N, T,
           "steps", "dt", "err_w", "ord");
    for (int r = 0; r < nS; r++) {
      double t0 = vh_now();
      ibv_fluid *fl = make_duct(N);
      dts[r] = T / S[r];
      march(fl, dts[r], S[r]);
      e[r] = w_error(fl, ref, NULL);
      ibv_fluid_free(fl);
      double o = r ? vh_order(e[r - 1], dts[r - 1], e[r], dts[r]) : NAN;
      printf("  %6d %12.4e %12.4e %6.2f\n", S[r], dts[r], e[r], o);
      if (tab)
        fprintf(tab, "time %d %d %.6g %.6g %.6e %.4f %.4f\n", N, S[r], dts[r], 2 * A / N, e[r], o, vh_now() - t0);
    }
    free(ref);
    double wall = vh_now() - t_all;
    double ot = vh_order(e[nS - 2], dts[nS - 2], e[nS - 1], dts[nS - 1]);
    ok &= vh_check("duct-startup", "order in dt w Linf (finest pair)", ot, ">= 1.8", ot >= 1.8, wall);
    /* space: against the continuous series, dt = T/256 */
    printf("duct-startup, space (T = %g, dt = T/256, against the series)\n  %5s %10s %12s %6s\n", T, "N", "h", "err_w",
           "ord");
    double es[8], hs[8];
    for (int r = 0; r < nN; r++) {
      int Nr = Ns[r];
      double t0 = vh_now();
      ibv_fluid *fl = make_duct(Nr);
      march(fl, T / 256, 256);
      double *rs = malloc((size_t)Nr * Nr * sizeof *rs);
      startup_series(Nr, T, rs);
      es[r] = w_error(fl, rs, NULL);
      hs[r] = 2 * A / Nr;
      free(rs);
      ibv_fluid_free(fl);
      double o = r ? vh_order(es[r - 1], hs[r - 1], es[r], hs[r]) : NAN;
      printf("  %5d %10.6f %12.4e %6.2f\n", Nr, hs[r], es[r], o);
      if (tab) fprintf(tab, "space %d 256 %.6g %.6g %.6e %.4f %.4f\n", Nr, T / 256, hs[r], es[r], o, vh_now() - t0);
    }
    if (tab) fclose(tab);
    wall = vh_now() - t_all;
    double os = vh_order(es[nN - 2], hs[nN - 2], es[nN - 1], hs[nN - 1]);
    ok &= vh_check("duct-startup", "order in h w Linf (finest pair)", os, ">= 1.8", os >= 1.8, wall);
  }
  return ok ? 0 : 1;
}
