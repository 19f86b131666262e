/* test_constitutive.c -- unit tests of the constitutive law and the open
 * configuration: every law's force and derivative against finite
 * differences, the kappa identity tau(E) = f, the loaded configuration as an
 * equilibrium of the new law, the variants, the tangent moduli of a uniform
 * sheet worked out by hand, the open-configuration layout and the Taylor test
 * of the collagen-law Jacobian. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "valve/constitutive.h"
#include "valve/equilibrium.h"
#include "valve/loaded.h"
#include "valve/newton.h"
#include "valve/open_config.h"

/* g(L) and dg/dL of every law: dg against the centred difference
 * (g(L+h) - g(L-h))/2h, whose error is O(h^2 g'''). */
START_TEST(law_derivatives_fd) {
  double du = 1.0 / 96;
  ibv_link laws[] = {
      {IBV_LINK_DECREASING, 2.68e7, 36.0, 0},
      {IBV_LINK_EXP, 0.37, 0.02, IBV_LAMBDA_CIRC},
      {IBV_LINK_EXP, 1.6e-3, 0.03, IBV_LAMBDA_RADIAL},
      {IBV_LINK_LINEAR, 1.3e4, 0.02, 0},
  };
  for (size_t q = 0; q < sizeof laws / sizeof laws[0]; q++) {
    double R = laws[q].law == IBV_LINK_DECREASING ? 0.02 : laws[q].p2;
    /* strains away from the kink at E = 0 */
    double strains[] = {-0.3, -0.05, 0.01, 0.15, 0.3, 0.54};
    for (size_t s = 0; s < sizeof strains / sizeof strains[0]; s++) {
      double L = R * (1 + strains[s]), h = 1e-6 * R, g, dg, gp, gm, d;
      ibv_link_force(&laws[q], du, L, &g, &dg);
      ibv_link_force(&laws[q], du, L + h, &gp, &d);
      ibv_link_force(&laws[q], du, L - h, &gm, &d);
      double fd = (gp - gm) / (2 * h), scale = fmax(fabs(dg), 1e-300);
      ck_assert_msg(fabs(fd - dg) <= 1e-6 * scale + 1e-12, "law %zu at E = %g: dg = %.10g, fd = %.10g", q, strains[s],
                    dg, fd);
      if (laws[q].law != IBV_LINK_DECREASING) {
        /* strain form: tau(E) = g(L), dtau/dE = R dg/dL; no force in compression */
        double dtau, tau = ibv_collagen_tension(&laws[q], strains[s], &dtau);
        ck_assert_double_eq_tol(tau, g, 1e-12 * fmax(1, fabs(g)));
        ck_assert_double_eq_tol(dtau, R * dg, 1e-9 * fmax(1, fabs(dtau)));
        if (strains[s] < 0) ck_assert(g == 0 && dg == 0);
      }
    }
  }
}
END_TEST

static ibv_loaded solve(int N) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = N;
  ibv_loaded d;
  ibv_err e;
  ck_assert_msg(ibv_loaded_solve(&d, &p, NULL, &e) == IBV_OK, "%s", e.msg);
  return d;
}

static double dist(const double *a, const double *b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* Every used link sits at its prescribed strain and carries its loaded force;
 * so the residual of the new law at the loaded configuration is round-off. */
START_TEST(reference_keeps_equilibrium) {
  ibv_loaded d = solve(48);
  const char *const *v = ibv_constitutive_variant_names;
  size_t np = (size_t)d.leaflet.N * d.leaflet.K;
  double *g0c = malloc(np * sizeof(double)), *g0r = malloc(np * sizeof(double));
  double *g1c = malloc(np * sizeof(double)), *g1r = malloc(np * sizeof(double));
  double *F = malloc(sizeof(double) * 3 * (size_t)d.leaflet.n_unknown_points);
  ibv_link_forces(&d.leaflet, g0c, g0r);
  for (; *v; v++) {
    ibv_constitutive_params lp;
    ibv_err e;
    ck_assert_int_eq(ibv_constitutive_variant(&lp, *v, &e), IBV_OK);
    ibv_leaflet ref;
    ck_assert_msg(ibv_reference_from_loaded(&ref, &d.leaflet, &lp, &e) == IBV_OK, "%s", e.msg);
    ibv_link_forces(&ref, g1c, g1r);
    for (size_t i = 0; i < np; i++) {
      ck_assert_double_eq_tol(g1c[i], g0c[i], 1e-11 * fabs(g0c[i]) + 1e-300);
      ck_assert_double_eq_tol(g1r[i], g0r[i], 1e-11 * fabs(g0r[i]) + 1e-300);
      int j = (int)i % ref.N, k = (int)i / ref.N;
      if (ref.circ[i].law != IBV_LINK_NONE) {
        double L = dist(ref.X + 3 * i, ref.X + 3 * ibv_pt(&ref, j + 1, k));
        ck_assert_double_eq_tol(L / ref.circ[i].p2 - 1, lp.strain_circ, 1e-13);
        ck_assert_int_eq(ref.circ[i].law, lp.linear ? IBV_LINK_LINEAR : IBV_LINK_EXP);
      }
    }
    ibv_equilibrium_residual(&ref, F);
    double r = ibv_norm2(F, 3L * ref.n_unknown_points);
    ck_assert_msg(r < 1e-3, "%s: residual of the new law %g dyn", *v, r);
    ibv_leaflet_free(&ref);
  }
  ibv_constitutive_params lp;
  ibv_err e;
  ck_assert_int_eq(ibv_constitutive_variant(&lp, "bogus", &e), IBV_EINPUT);
  ck_assert(strstr(e.msg, "half_rate") != NULL);
  ck_assert_int_eq(ibv_constitutive_variant(&lp, "low_strain", &e), IBV_OK);
  ck_assert_double_eq_tol(lp.strain_circ, 0.10, 1e-15);
  ck_assert_double_eq_tol(lp.strain_radial, 0.36, 1e-15);
  free(g0c);
  free(g0r);
  free(g1c);
  free(g1r);
  free(F);
  ibv_loaded_free(&d);
}
END_TEST

/* A flat sheet in the plane z = 0 with spacings hu (circ) and hv (radial) and
 * the same exponential link everywhere, stretched to strain E: at an interior
 * point sigma_c = kappa lambda e^{lambda E} / (hv h) and sigma_r likewise
 * with hu, on the free edge l_c is only hv/2 (one radial neighbour). */
START_TEST(tangent_moduli_flat_sheet) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = 24;
  ibv_leaflet lf;
  ibv_err e;
  ck_assert_int_eq(ibv_leaflet_create(&lf, &p, &e), IBV_OK);
  double hu = 0.03, hv = 0.05, E = 0.2, h = 0.044, kc = 0.4, kr = 2e-3;
  for (int k = 0; k < lf.K; k++)
    for (int j = 0; j < lf.N; j++) {
      double *x = lf.X + 3 * ibv_pt(&lf, j, k);
      x[0] = j * hu;
      x[1] = k * hv;
      x[2] = 0;
    }
  /* a periodic sheet: make the wrap-around link (N-1 -> 0) as long as the others */
  for (int i = 0; i < lf.N * lf.K; i++) {
    if (lf.circ[i].law != IBV_LINK_NONE) lf.circ[i] = (ibv_link){IBV_LINK_EXP, kc, hu / (1 + E), 50.0};
    if (lf.radial[i].law != IBV_LINK_NONE) lf.radial[i] = (ibv_link){IBV_LINK_EXP, kr, hv / (1 + E), 20.0};
  }
  double *sc = malloc(sizeof(double) * (size_t)lf.N * lf.K), *sr = malloc(sizeof(double) * (size_t)lf.N * lf.K);
  ibv_moduli m;
  ck_assert_int_eq(ibv_tangent_moduli(&lf, h, sc, sr, &m, &e), IBV_OK);
  double want_c = kc * 50 * exp(50 * E) / (hv * h), want_r = kr * 20 * exp(20 * E) / (hu * h);
  int j = 5, k = 2; /* interior, away from the wrap-around column */
  ck_assert_double_eq_tol(sc[ibv_pt(&lf, j, k)], want_c, 1e-9 * want_c);
  ck_assert_double_eq_tol(sr[ibv_pt(&lf, j, k)], want_r, 1e-9 * want_r);
  ck_assert_double_eq_tol(sc[ibv_pt(&lf, j, lf.K - 1)], 2 * want_c, 1e-9 * want_c);
  ck_assert(sc[ibv_pt(&lf, j, 0)] == 0); /* annulus circ links join two Dirichlet points */
  free(sc);
  free(sr);
  ibv_leaflet_free(&lf);
}
END_TEST

/* The open layout: every radial link of an interior column sits at strain
 * E_r, the columns are straight rays, the free edge is Dirichlet, p = 0. */
START_TEST(open_layout) {
  ibv_loaded d = solve(48);
  ibv_constitutive_params lp;
  ibv_constitutive_params_default(&lp);
  ibv_leaflet ref, open;
  ibv_err e;
  ck_assert_int_eq(ibv_reference_from_loaded(&ref, &d.leaflet, &lp, &e), IBV_OK);
  ck_assert_int_eq(ibv_open_layout(&open, &ref, 1 + lp.strain_radial, &e), IBV_OK);
  ck_assert(open.pressure == 0);
  ck_assert_int_eq(open.n_unknown_points, (open.N - 3) * (open.K - 2));
  for (int j = 0; j < open.N; j++) {
    ck_assert(open.dirichlet[ibv_pt(&open, j, open.K - 1)]);
    if (j % open.N_each == 0) {
      for (int k = 0; k < open.K; k++)
        ck_assert(dist(open.X + 3 * ibv_pt(&open, j, k), ref.X + 3 * ibv_pt(&ref, j, k)) == 0);
      continue;
    }
    for (int k = 0; k < open.K - 1; k++) {
      int i = ibv_pt(&open, j, k);
      double L = dist(open.X + 3 * i, open.X + 3 * ibv_pt(&open, j, k + 1));
      ck_assert_double_eq_tol(L / open.radial[i].p2 - 1, lp.strain_radial, 1e-12);
    }
    /* straight: end-to-end distance = arc length */
    double arc = 0;
    for (int k = 0; k < open.K - 1; k++)
      arc += dist(open.X + 3 * ibv_pt(&open, j, k), open.X + 3 * ibv_pt(&open, j, k + 1));
    ck_assert_double_eq_tol(dist(open.X + 3 * ibv_pt(&open, j, 0), open.X + 3 * ibv_pt(&open, j, open.K - 1)), arc,
                            1e-12);
  }
  ibv_leaflet_free(&open);
  ibv_leaflet_free(&ref);
  ibv_loaded_free(&d);
}
END_TEST

/* Taylor test of the collagen-law Jacobian at the open layout (p = 0):
 * |F(x + eps z) - F(x) - eps J z| = O(eps^2). The perturbations are small
 * against the link lengths (~0.05 cm at N = 48), so that no slack link
 * crosses its kink at E = 0 between eps = 1e-4 and 1e-8. Repeated with the
 * linear law, and with a pressure switched on. */
static double taylor_slope(ibv_leaflet *lf, double rem_out[5]) {
  int n = 3 * lf->n_unknown_points;
  long nnz = ibv_equilibrium_nnz(lf);
  int *Ti = malloc(sizeof(int) * (size_t)nnz), *Tj = malloc(sizeof(int) * (size_t)nnz);
  double *Tx = malloc(sizeof(double) * (size_t)nnz);
  double *x = malloc(sizeof(double) * n), *z = malloc(sizeof(double) * n), *xe = malloc(sizeof(double) * n);
  double *F = malloc(sizeof(double) * n), *Fe = malloc(sizeof(double) * n), *Jz = calloc((size_t)n, sizeof(double));
  ibv_leaflet_get_unknowns(lf, x);
  srand(76599);
  for (int i = 0; i < n; i++) z[i] = 2.0 * rand() / (RAND_MAX + 1.0) - 1;
  ibv_equilibrium_residual(lf, F);
  long nt = ibv_equilibrium_jacobian(lf, Ti, Tj, Tx);
  for (long t = 0; t < nt; t++) Jz[Ti[t]] += Tx[t] * z[Tj[t]];
  double eps[5];
  for (int q = 0; q < 5; q++) {
    eps[q] = pow(10.0, -4 - q);
    for (int i = 0; i < n; i++) xe[i] = x[i] + eps[q] * z[i];
    ibv_leaflet_set_unknowns(lf, xe);
    ibv_equilibrium_residual(lf, Fe);
    double s = 0;
    for (int i = 0; i < n; i++) s += pow(Fe[i] - F[i] - eps[q] * Jz[i], 2);
    rem_out[q] = sqrt(s);
  }
  ibv_leaflet_set_unknowns(lf, x);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int q = 0; q < 5; q++) {
    double lx = log(eps[q]), ly = log(rem_out[q]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  free(Ti);
  free(Tj);
  free(Tx);
  free(x);
  free(z);
  free(xe);
  free(F);
  free(Fe);
  free(Jz);
  return (5 * sxy - sx * sy) / (5 * sxx - sx * sx);
}

START_TEST(open_jacobian_taylor) {
  ibv_loaded d = solve(48);
  const char *variants[] = {"standard", "linear"};
  for (int v = 0; v < 2; v++) {
    ibv_constitutive_params lp;
    ibv_err e;
    ibv_constitutive_variant(&lp, variants[v], &e);
    ibv_leaflet ref, open;
    ck_assert_int_eq(ibv_reference_from_loaded(&ref, &d.leaflet, &lp, &e), IBV_OK);
    ck_assert_int_eq(ibv_open_layout(&open, &ref, 1 + lp.strain_radial, &e), IBV_OK);
    double rem[5];
    double slope = taylor_slope(&open, rem);
    ck_assert_msg(fabs(slope - 2) < 0.1, "%s law: Taylor slope %g (remainders %g ... %g)", variants[v], slope, rem[0],
                  rem[4]);
    open.pressure = -60 * IBV_MMHG;
    slope = taylor_slope(&open, rem);
    ck_assert_msg(fabs(slope - 2) < 0.1, "%s law, loaded: Taylor slope %g", variants[v], slope);
    ibv_leaflet_free(&open);
    ibv_leaflet_free(&ref);
  }
  ibv_loaded_free(&d);
}
END_TEST

/* The zero-pressure solve converges and the released free edge keeps only the tips. */
START_TEST(open_solve) {
  ibv_loaded d = solve(48);
  ibv_constitutive_params lp;
  ibv_constitutive_params_default(&lp);
  ibv_leaflet ref, open;
  ibv_err e;
  ck_assert_int_eq(ibv_reference_from_loaded(&ref, &d.leaflet, &lp, &e), IBV_OK);
  ibv_newton_opts o;
  ibv_newton_opts_default(&o);
  ibv_newton_report rep;
  ck_assert_msg(ibv_open_configuration(&open, &ref, 1 + lp.strain_radial, &o, &rep, &e) == IBV_OK, "%s", e.msg);
  ck_assert(rep.converged);
  ck_assert(rep.residual[rep.iterations] < 1e-3);
  ibv_open_release_free_edge(&open);
  int fixed = 0;
  for (int j = 0; j < open.N; j++) fixed += open.dirichlet[ibv_pt(&open, j, open.K - 1)];
  ck_assert_int_eq(fixed, 3);
  ck_assert_int_eq(open.n_unknown_points, (open.N - 3) * (open.K - 1));
  ibv_leaflet_free(&open);
  ibv_leaflet_free(&ref);
  ibv_loaded_free(&d);
}
END_TEST

static Suite *constitutive_suite(void) {
  Suite *s = suite_create("constitutive");
  TCase *tc = tcase_create("law");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, law_derivatives_fd);
  tcase_add_test(tc, reference_keeps_equilibrium);
  tcase_add_test(tc, tangent_moduli_flat_sheet);
  tcase_add_test(tc, open_layout);
  tcase_add_test(tc, open_jacobian_taylor);
  tcase_add_test(tc, open_solve);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(constitutive_suite)
