/* fluid_bodyforce.c -- a periodic body force is a pressure jump (case bodyforce-equivalence).
 *
 * Paper, appendix A: on a domain periodic in z (height H), a uniform body force P/H along z
 * drives the same flow as a pressure difference P between the bottom and the top. On the
 * MAC grid this holds exactly: spread the same total force P (per unit area) over one layer
 * of w-faces instead, f_b = (P/h) delta_{k,0}, and the difference
 *     f_b - f_a = (P/h) delta_{k,0} - P/H = G_z s
 * is the discrete gradient of the periodic sawtooth s_k = -(P/H) h k (cell centres k = 0..n-1,
 * a drop of P (n-1)/n inside the box and a jump back across the forced layer). A gradient
 * force is absorbed by the pressure: if p_b = p_a + s at the start, every step of fluid.h
 * sees the same  f - G p  in both runs, so
 *   (1) the velocities agree to round-off at every step,
 *   (2) p_b - p_a = s up to a constant, to round-off,
 *   (3) the jump run's pressure, extrapolated to the bottom and top faces, falls by exactly P
 *       more than the uniform run's: p - P z / H of the periodic run is the physical pressure.
 * ibv_fluid_init_pressure makes the start consistent (it solves L p = D f for the forcing).
 *
 * The flow is a z-dependent nonlinear transient: walls in x, y (box [-1,1]^2 x [0,2]), an
 * initial swirl (u, v) = (psi_y, -psi_x), psi = sin^2(pi (x+1)/2) sin^2(pi (y+1)/2) cos(pi z),
 * upwind convection, rho = 1, mu = 0.04, P = 10 dyn/cm^2, 16 x 16 x 32 cells, 40 steps of
 * dt = 0.005. Bounds: (1) <= 1e-11 relative, (2) and (3) <= 1e-10 P. */
#include <string.h>

#include "fluid_common.h"

static const double P = 10.0, H = 2.0;

static void swirl(const double x[3], double t, double u[3], double *p, void *ctx) {
  (void)t;
  (void)ctx;
  double a = 0.5 * IBV_PI * (x[0] + 1), b = 0.5 * IBV_PI * (x[1] + 1), cz = cos(IBV_PI * x[2]);
  /* psi = sin^2 a sin^2 b cz;  u = psi_y = sin^2 a * (pi/2) sin 2b * cz */
  u[0] = sin(a) * sin(a) * 0.5 * IBV_PI * sin(2 * b) * cz;
  u[1] = -0.5 * IBV_PI * sin(2 * a) * sin(b) * sin(b) * cz;
  u[2] = 0;
  *p = 0;
}

static ibv_fluid *make(const ibv_grid *g) {
  ibv_fluid_params prm;
  fc_params(&prm, 1.0, 0.04, IBV_CONV_UPWIND3);
  ibv_fluid *fl;
  ibv_err err;
  fc_ok(ibv_fluid_create(&fl, g, &prm, &err), &err);
  fc_set(fl, swirl, NULL, 0, 0, 0);
  fc_ok(ibv_fluid_project(fl, &err), &err);
  return fl;
}

/* xy-mean of p at cell layer k */
static double layer_mean(const ibv_grid *g, const double *p, int k) {
  double s = 0;
  for (int j = 0; j < g->n[1]; j++)
    for (int i = 0; i < g->n[0]; i++) s += p[ibv_grid_index(g, IBV_CELL, i, j, k)];
  return s / (g->n[0] * g->n[1]);
}

/* bottom-face minus top-face mean pressure, each linearly extrapolated from its two cells */
static double drop(const ibv_grid *g, const double *p) {
  int n = g->n[2];
  double bot = 1.5 * layer_mean(g, p, 0) - 0.5 * layer_mean(g, p, 1);
  double top = 1.5 * layer_mean(g, p, n - 1) - 0.5 * layer_mean(g, p, n - 2);
  return bot - top;
}

int main(void) {
  const int n[3] = {16, 16, 32}, per[3] = {0, 0, 1};
  const double h = H / n[2], lo[3] = {-1, -1, 0}, dt = 0.005;
  const int steps = 40;
  ibv_grid g;
  ibv_err err;
  fc_ok(ibv_grid_init(&g, n, h, lo, per, &err), &err);
  double t0 = vh_now();
  ibv_fluid *fa = make(&g), *fb = make(&g);
  size_t nw = ibv_grid_size(&g, 2), nc = ibv_grid_size(&g, IBV_CELL);
  double *layer = calloc(nw, sizeof *layer);
  for (int j = 0; j < n[1]; j++)
    for (int i = 0; i < n[0]; i++) layer[ibv_grid_index(&g, 2, i, j, 0)] = P / h;
  ibv_fluid_forcing f_a = {{0, 0, P / H}, {NULL, NULL, NULL}};
  ibv_fluid_forcing f_b = {{0, 0, 0}, {NULL, NULL, layer}};
  fc_ok(ibv_fluid_init_pressure(fa, &f_a, &err), &err);
  fc_ok(ibv_fluid_init_pressure(fb, &f_b, &err), &err);
  double *saw = malloc(nc * sizeof *saw);
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) saw[ibv_grid_index(&g, IBV_CELL, i, j, k)] = -(P / H) * h * k;
  FILE *tab =
      vh_table_open("bodyforce-equivalence",
                    "step t max_du_rel max_dp_minus_sawtooth_over_P drop_b_minus_drop_a_minus_P_over_P drop_b wall_s");
  printf("bodyforce-equivalence\n  %5s %8s %12s %12s %12s %10s\n", "step", "t", "du/|u|", "dp-s (/P)", "drop-P (/P)",
         "drop_b");
  double max_du = 0, max_dp = 0, max_drop = 0;
  for (int s = 0; s <= steps; s++) {
    if (s > 0) {
      fc_ok(ibv_fluid_step(fa, dt, &f_a, &err), &err);
      fc_ok(ibv_fluid_step(fb, dt, &f_b, &err), &err);
    }
    double du = 0, um = 0;
    for (int c = 0; c < 3; c++) {
      const double *ua = ibv_fluid_velocity(fa, c), *ub = ibv_fluid_velocity(fb, c);
      for (size_t id = 0; id < ibv_grid_size(&g, c); id++) {
        du = vh_max(du, fabs(ua[id] - ub[id]));
        um = vh_max(um, fabs(ua[id]));
      }
    }
    const double *pa = ibv_fluid_pressure(fa), *pb = ibv_fluid_pressure(fb);
    double mean = 0;
    for (size_t id = 0; id < nc; id++) mean += pb[id] - pa[id] - saw[id];
    mean /= (double)nc;
    double dp = 0;
    for (size_t id = 0; id < nc; id++) dp = vh_max(dp, fabs(pb[id] - pa[id] - saw[id] - mean));
    double db = drop(&g, pb), dd = db - drop(&g, pa) - P;
    max_du = vh_max(max_du, du / um);
    max_dp = vh_max(max_dp, dp / P);
    max_drop = vh_max(max_drop, fabs(dd) / P);
    if (s % 5 == 0) printf("  %5d %8.4f %12.3e %12.3e %12.3e %10.5f\n", s, s * dt, du / um, dp / P, dd / P, db);
    if (tab) fprintf(tab, "%d %.6g %.4e %.4e %.4e %.8g %.4f\n", s, s * dt, du / um, dp / P, dd / P, db, vh_now() - t0);
  }
  if (tab) fclose(tab);
  double wall = vh_now() - t0;
  int ok = 1;
  ok &= vh_check("bodyforce-equivalence", "max rel. velocity difference", max_du, "<= 1e-11", max_du <= 1e-11, wall);
  ok &= vh_check("bodyforce-equivalence", "max |p_b - p_a - sawtooth| / P", max_dp, "<= 1e-10", max_dp <= 1e-10, wall);
  ok &=
      vh_check("bodyforce-equivalence", "max |drop_b - drop_a - P| / P", max_drop, "<= 1e-10", max_drop <= 1e-10, wall);
  free(layer);
  free(saw);
  ibv_fluid_free(fa);
  ibv_fluid_free(fb);
  return ok ? 0 : 1;
}
