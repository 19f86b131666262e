/* test_loaded.c -- unit tests of the loaded configuration:
 * annulus geometry, the residual on configurations solved by hand, the
 * Taylor test of the analytic Jacobian, symmetry and pressure independence
 * of the converged solution, scene errors and the HDF5 round trip. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cardio/scene.h"
#include "check_main.h"
#include "valve/equilibrium.h"
#include "valve/h5io.h"
#include "valve/loaded.h"
#include "valve/newton.h"

static ibv_leaflet make_leaflet(int N) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = N;
  ibv_leaflet lf;
  ibv_err e;
  ck_assert_msg(ibv_leaflet_create(&lf, &p, &e) == IBV_OK, "%s", e.msg);
  return lf;
}

/* The annulus: z = h1 8|x - 1/2|^3 per cusp, commissures at angles 0, 2pi/3,
 * 4pi/3 with vertical Dirichlet columns from 0.9r to 1.4r, and a 3-D length
 * that converges to 11.2838 cm. */
START_TEST(annulus_geometry) {
  ibv_leaflet lf = make_leaflet(48);
  double r = 1.25, h1 = 0.9 * r;
  for (int m = 0; m < 3; m++) {
    const double *c = lf.X + 3 * ibv_pt(&lf, m * lf.N_each, 0);
    const double *tip = lf.X + 3 * ibv_pt(&lf, m * lf.N_each, lf.K - 1);
    double th = 2 * IBV_PI * m / 3;
    ck_assert_double_eq_tol(c[0], r * cos(th), 1e-14);
    ck_assert_double_eq_tol(c[1], r * sin(th), 1e-14);
    ck_assert_double_eq_tol(c[2], h1, 1e-14);
    ck_assert_double_eq_tol(tip[2], 1.4 * r, 1e-14);
    ck_assert_double_eq_tol(tip[0], c[0], 1e-14);
    /* cusp centre of leaflet m is at the bottom */
    ck_assert_double_eq_tol(lf.X[3 * ibv_pt(&lf, m * lf.N_each + lf.N_each / 2, 0) + 2], 0.0, 1e-15);
    for (int k = 0; k < lf.K; k++) ck_assert(lf.dirichlet[ibv_pt(&lf, m * lf.N_each, k)]);
  }
  /* quarter of a cusp: x = 1/4 -> z = h1 8 (1/4)^3 = h1/8 */
  ck_assert_double_eq_tol(lf.X[3 * ibv_pt(&lf, lf.N_each / 4, 0) + 2], h1 / 8, 1e-14);
  ck_assert_int_eq(lf.n_unknown_points, (lf.N - 3) * (lf.K - 1));
  ibv_leaflet_free(&lf);

  lf = make_leaflet(3 * 1024);
  double len = 0;
  for (int j = 0; j < lf.N; j++) len += ibv_dist3(lf.X + 3 * ibv_pt(&lf, j, 0), lf.X + 3 * ibv_pt(&lf, j + 1, 0));
  ck_assert_double_eq_tol(len, 11.2838, 1e-4);
  ibv_leaflet_free(&lf);
}
END_TEST

/* A cylinder of radius R, rows dz apart, solved by hand. At an interior point
 * the two circumferential links of length Lc = 2R sin(pi/N) pull inward with
 * 2 g_c sin(pi/N), the radial links cancel, and the pressure term is
 * p0 (1/4) (A x B) = p0 R dz sin(2 pi/N) e_r. On the free edge only the link
 * below pulls (-g_r e_z) and the one-sided pressure term carries the same
 * p0 (1/2) (2R sin(2pi/N)) dz e_r. */
START_TEST(residual_cylinder_by_hand) {
  ibv_leaflet lf = make_leaflet(48);
  double R = 1.1, dz = 0.07, N = lf.N;
  for (int k = 0; k < lf.K; k++)
    for (int j = 0; j < lf.N; j++) {
      double th = 2 * IBV_PI * j / N, *x = lf.X + 3 * ibv_pt(&lf, j, k);
      x[0] = R * cos(th);
      x[1] = R * sin(th);
      x[2] = k * dz;
    }
  lf.pressure = -12345.0;
  double *F = malloc(sizeof(double) * 3 * (size_t)lf.n_unknown_points);
  ibv_equilibrium_residual(&lf, F);
  double maxerr = 0;
  for (int k = 1; k < lf.K; k++)
    for (int j = 0; j < lf.N; j++) {
      int i = ibv_pt(&lf, j, k), u = lf.unknown[i];
      if (u < 0) continue;
      double gc, gr, dg, th = 2 * IBV_PI * j / N;
      ibv_link_force(&lf.circ[i], lf.du, 2 * R * sin(IBV_PI / N), &gc, &dg);
      ibv_link_force(&lf.radial[ibv_pt(&lf, j, k - 1)], lf.du, dz, &gr, &dg);
      double er = -2 * gc * sin(IBV_PI / N) + lf.pressure * R * dz * sin(2 * IBV_PI / N);
      double ez = (k == lf.K - 1) ? -gr : 0;
      double expect[3] = {er * cos(th), er * sin(th), ez};
      for (int d = 0; d < 3; d++) maxerr = fmax(maxerr, fabs(F[3 * u + d] - expect[d]));
    }
  ck_assert_msg(maxerr < 1e-9, "cylinder residual off by %g", maxerr);
  free(F);
  ibv_leaflet_free(&lf);
}
END_TEST

/* y = J z from triplets */
static void jac_mult(long nt, const int *Ti, const int *Tj, const double *Tx, const double *z, double *y, int n) {
  memset(y, 0, sizeof(double) * (size_t)n);
  for (long t = 0; t < nt; t++) y[Ti[t]] += Tx[t] * z[Tj[t]];
}

/* Taylor test: |F(x + eps z) - F(x) - eps J z| = O(eps^2) for random z. */
START_TEST(jacobian_taylor) {
  ibv_leaflet lf = make_leaflet(48);
  int n = 3 * lf.n_unknown_points;
  long nnz = ibv_equilibrium_nnz(&lf);
  int *Ti = malloc(sizeof(int) * (size_t)nnz), *Tj = malloc(sizeof(int) * (size_t)nnz);
  double *Tx = malloc(sizeof(double) * (size_t)nnz);
  double *x = malloc(sizeof(double) * n), *z = malloc(sizeof(double) * n), *xe = malloc(sizeof(double) * n);
  double *F = malloc(sizeof(double) * n), *Fe = malloc(sizeof(double) * n), *Jz = malloc(sizeof(double) * n);
  ibv_leaflet_get_unknowns(&lf, x);
  srand(76599);
  for (int i = 0; i < n; i++) z[i] = rand() / (RAND_MAX + 1.0);
  ibv_equilibrium_residual(&lf, F);
  long nt = ibv_equilibrium_jacobian(&lf, Ti, Tj, Tx);
  jac_mult(nt, Ti, Tj, Tx, z, Jz, n);
  double eps[6], rem[6];
  for (int q = 0; q < 6; q++) {
    eps[q] = pow(10.0, -1 - q);
    for (int i = 0; i < n; i++) xe[i] = x[i] + eps[q] * z[i];
    ibv_leaflet_set_unknowns(&lf, xe);
    ibv_equilibrium_residual(&lf, Fe);
    double s = 0;
    for (int i = 0; i < n; i++) s += pow(Fe[i] - F[i] - eps[q] * Jz[i], 2);
    rem[q] = sqrt(s);
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int q = 0; q < 6; q++) {
    double lx = log(eps[q]), ly = log(rem[q]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  double slope = (6 * sxy - sx * sy) / (6 * sxx - sx * sx);
  ck_assert_msg(fabs(slope - 2) < 0.1, "Taylor remainder slope %g (remainders %g ... %g)", slope, rem[0], rem[5]);
  free(Ti);
  free(Tj);
  free(Tx);
  free(x);
  free(z);
  free(xe);
  free(F);
  free(Fe);
  free(Jz);
  ibv_leaflet_free(&lf);
}
END_TEST

static ibv_loaded solve(int N, double p_mmHg) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = N;
  p.pressure_mmHg = p_mmHg;
  ibv_loaded d;
  ibv_err e;
  ck_assert_msg(ibv_loaded_solve(&d, &p, NULL, &e) == IBV_OK, "%s", e.msg);
  return d;
}

/* The three leaflets are one leaflet rotated by 120 degrees. */
START_TEST(threefold_symmetry) {
  ibv_loaded d = solve(48, 60);
  ibv_leaflet *lf = &d.leaflet;
  double maxdiff = 0, c = cos(2 * IBV_PI / 3), s = sin(2 * IBV_PI / 3);
  for (int m = 1; m < 3; m++)
    for (int k = 0; k < lf->K; k++)
      for (int j = 0; j <= lf->N_each; j++) {
        double x[3];
        memcpy(x, lf->X + 3 * ibv_pt(lf, j, k), sizeof x);
        for (int r = 0; r < m; r++) {
          double x0 = c * x[0] - s * x[1], x1 = s * x[0] + c * x[1];
          x[0] = x0;
          x[1] = x1;
        }
        maxdiff = fmax(maxdiff, ibv_dist3(x, lf->X + 3 * ibv_pt(lf, j + m * lf->N_each, k)));
      }
  ck_assert_msg(maxdiff < 1e-10, "leaflets differ from rotated leaflet 1 by %g cm", maxdiff);
  ck_assert(d.newton.converged);
  ibv_loaded_free(&d);
}
END_TEST

/* alpha, beta scale with p, so the whole residual scales with p and the
 * loaded geometry does not depend on the design pressure. */
START_TEST(geometry_independent_of_pressure) {
  ibv_loaded a = solve(48, 60), b = solve(48, 100);
  double maxdiff = 0;
  for (int i = 0; i < a.leaflet.N * a.leaflet.K; i++)
    maxdiff = fmax(maxdiff, ibv_dist3(a.leaflet.X + 3 * i, b.leaflet.X + 3 * i));
  ck_assert_msg(maxdiff < 1e-10, "geometry changed by %g cm between 60 and 100 mmHg", maxdiff);
  ck_assert_double_eq_tol(b.circ_tension.mean / a.circ_tension.mean, 100.0 / 60.0, 1e-10);
  ibv_loaded_free(&a);
  ibv_loaded_free(&b);
}
END_TEST

/* Bad scenes fail with the file, line and what was expected. */
static void expect_scene_error(const char *text, const char *fragment) {
  ibv_scene s;
  ibv_err e = {{0}};
  int rc = ibv_scene_read_string(&s, text, "t.scene", &e);
  ck_assert_int_eq(rc, IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, fragment) != NULL, "message '%s' lacks '%s'", e.msg, fragment);
}

START_TEST(scene_errors) {
  expect_scene_error("version = 1;\ndesign = {\n  N = 192;\n  bogus = 3;\n};\n", "t.scene:4: unknown key 'bogus'");
  expect_scene_error("version = 1;\ndesign = { N = 2.5; };\n", "t.scene:2: key 'N' expects an integer");
  expect_scene_error("version = 1;\ndesign = { b = \"x\"; };\n", "t.scene:2: key 'b' expects a number");
  expect_scene_error("version = 1;\ndesign = { N = 100; };\n", "N = 100: expected 3*2^k");
  expect_scene_error("version = 1;\ndesign = { pressure_mmHg = 0.0; };\n", "pressure > 0");
  expect_scene_error("design = { N = 48; };\n", "missing 'version = 1;'");
  expect_scene_error("version = 1;\nfluid = 3;\n", "t.scene:2: unknown top-level key 'fluid'");
  expect_scene_error("version = 1;\ndesign = { N = 48; \n", "t.scene:3:");
  ibv_scene s;
  ibv_err e;
  ck_assert_int_eq(ibv_scene_read_file(&s, "no/such/file.scene", &e), IBV_EINPUT);
  ck_assert(strstr(e.msg, "no/such/file.scene") != NULL);
  ck_assert_int_eq(ibv_scene_read_string(&s, ibv_scene_default_text(), "default", &e), IBV_OK);
  ck_assert_int_eq(s.design.N, 192);
  ck_assert(s.has_design);
}
END_TEST

START_TEST(h5_round_trip) {
  ibv_loaded d = solve(24, 60);
  char path[1024];
  snprintf(path, sizeof path, "%s/test_loaded_roundtrip.h5", ibv_test_tmpdir());
  ibv_err e;
  ck_assert_msg(ibv_h5_write_design(path, &d, &e) == IBV_OK, "%s", e.msg);
  int N, K;
  double *X;
  ck_assert_msg(ibv_h5_read_loaded(path, &N, &K, &X, &e) == IBV_OK, "%s", e.msg);
  ck_assert_int_eq(N, d.leaflet.N);
  ck_assert_int_eq(K, d.leaflet.K);
  ck_assert_mem_eq(X, d.leaflet.X, sizeof(double) * 3 * (size_t)N * K);
  free(X);
  remove(path);
  ck_assert_int_eq(ibv_h5_write_design("no/such/dir/x.h5", &d, &e), IBV_EIO);
  ibv_loaded_free(&d);
}
END_TEST

static Suite *design_suite(void) {
  Suite *s = suite_create("design");
  TCase *tc = tcase_create("loaded");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, annulus_geometry);
  tcase_add_test(tc, residual_cylinder_by_hand);
  tcase_add_test(tc, jacobian_taylor);
  tcase_add_test(tc, threefold_symmetry);
  tcase_add_test(tc, geometry_independent_of_pressure);
  tcase_add_test(tc, scene_errors);
  tcase_add_test(tc, h5_round_trip);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(design_suite)
