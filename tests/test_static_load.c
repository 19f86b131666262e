/* test_static_load.c -- unit tests of the closed valve under another pressure (static_load.h):
 * the design pressure gives back the loaded configuration, the continuation is reversible,
 * every solution is an equilibrium, the strains grow with the pressure, the linear law gives
 * up more strain below the design pressure than the exponential law (the paper's "stiffer at
 * lower strains"), the solutions depend on p / p* alone, and bad input and a failing solve are
 * reported. N = 48. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "valve/constitutive.h"
#include "valve/equilibrium.h"
#include "valve/loaded.h"
#include "valve/static_load.h"

/* The reference leaflet of a law variant at N = 48, designed at design_mmHg: loaded
 * positions, collagen-law links. */
static ibv_leaflet reference_at(const char *law, double design_mmHg, ibv_loaded *d) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = 48;
  p.pressure_mmHg = design_mmHg;
  ibv_err e;
  ck_assert_msg(ibv_loaded_solve(d, &p, NULL, &e) == IBV_OK, "%s", e.msg);
  ibv_constitutive_params lp;
  ck_assert_int_eq(ibv_constitutive_variant(&lp, law, &e), IBV_OK);
  ibv_leaflet ref;
  ck_assert_msg(ibv_reference_from_loaded(&ref, &d->leaflet, &lp, &e) == IBV_OK, "%s", e.msg);
  return ref;
}

static ibv_leaflet reference(const char *law, ibv_loaded *d) { return reference_at(law, 60, d); }

static double max_distance(const ibv_leaflet *a, const ibv_leaflet *b) {
  double m = 0;
  for (int i = 0; i < a->N * a->K; i++) m = fmax(m, ibv_dist3(a->X + 3 * i, b->X + 3 * i));
  return m;
}

static double residual(const ibv_leaflet *lf) {
  double *F = malloc(sizeof(double) * 3 * (size_t)lf->n_unknown_points);
  ck_assert_ptr_nonnull(F);
  ibv_equilibrium_residual(lf, F);
  double r = ibv_norm2(F, 3L * lf->n_unknown_points);
  free(F);
  return r;
}

static ibv_leaflet solve(const ibv_leaflet *ref, double mmHg) {
  ibv_newton_opts o;
  ibv_newton_opts_default(&o);
  ibv_leaflet out;
  ibv_err e;
  int its = -1;
  ck_assert_msg(ibv_static_load(&out, ref, mmHg, &o, &its, &e) == IBV_OK, "%g mmHg: %s", mmHg, e.msg);
  ck_assert_int_ge(its, 1);
  ck_assert_double_eq_tol(out.pressure, -mmHg * IBV_MMHG, 1e-9 * mmHg * IBV_MMHG);
  ck_assert_msg(residual(&out) < o.tol, "%g mmHg: residual %g dyn", mmHg, residual(&out));
  return out;
}

/* At the design pressure (60 mmHg) the loaded configuration is the equilibrium; down to 25
 * mmHg and back up, the solve returns to it; every solution is an equilibrium (|F| < tol). */
START_TEST(design_pressure_and_round_trip) {
  ibv_loaded d;
  ibv_leaflet ref = reference("standard", &d);
  ibv_leaflet same = solve(&ref, 60);
  ck_assert_msg(max_distance(&same, &ref) < 1e-9, "moved %g cm at the design pressure", max_distance(&same, &ref));
  ibv_leaflet low = solve(&ref, 25);
  double moved = max_distance(&low, &ref);
  ck_assert_msg(moved > 1e-3, "25 mmHg moved the leaflets only %g cm", moved);
  ibv_leaflet back = solve(&low, 60);
  ck_assert_msg(max_distance(&back, &ref) < 1e-6 * moved, "the round trip misses by %g cm (of %g)",
                max_distance(&back, &ref), moved);
  ibv_leaflet_free(&same);
  ibv_leaflet_free(&low);
  ibv_leaflet_free(&back);
  ibv_leaflet_free(&ref);
  ibv_loaded_free(&d);
}
END_TEST

/* The mean circumferential strain grows with the pressure, and so does the radial one of the
 * exponential law (the linear valve's belly balloons at 140 mmHg, its circumferential links
 * take the load and the mean radial strain falls back: not a monotone quantity there); both
 * equal the design strains at the design pressure. Below it, the linear law loses several times the
 * circumferential strain the exponential law loses (an exponential law at strain E* gives up
 * about ln(p* / p) / lambda of strain; a linear one E* (1 - p / p*)). */
START_TEST(strains_with_pressure) {
  const double mmHg[] = {25, 40, 60, 90, 140};
  double drop[2] = {0, 0};
  const char *laws[] = {"standard", "linear"};
  for (int l = 0; l < 2; l++) {
    ibv_loaded d;
    ibv_leaflet ref = reference(laws[l], &d);
    ibv_static_shape prev = {0}, s;
    for (int i = 0; i < 5; i++) {
      ibv_leaflet out = solve(&ref, mmHg[i]);
      ibv_static_shape_measure(&out, &s);
      if (i) {
        ck_assert_msg(s.strain_circ > prev.strain_circ, "%s: circ strain %g at %g <= %g", laws[l], s.strain_circ,
                      mmHg[i], prev.strain_circ);
        if (l == 0)
          ck_assert_msg(s.strain_radial > prev.strain_radial, "radial strain %g at %g", s.strain_radial, mmHg[i]);
      }
      if (mmHg[i] == 60) {
        ck_assert_double_eq_tol(s.strain_circ, 0.15, 1e-9);
        ck_assert_double_eq_tol(s.strain_radial, 0.54, 1e-9);
      }
      if (i == 0) drop[l] = 0.15 - s.strain_circ;
      prev = s;
      ibv_leaflet_free(&out);
    }
    ibv_leaflet_free(&ref);
    ibv_loaded_free(&d);
  }
  ck_assert_msg(drop[0] > 0 && drop[1] > 3 * drop[0], "circ strain given up at 25 mmHg: exponential %g, linear %g",
                drop[0], drop[1]);
}
END_TEST

/* The static problem depends on p / p* alone: the loaded geometry does not depend on the design
 * pressure p*, and every link's kappa scales with it (both laws), so the valve designed at 80 mmHg
 * under 40 mmHg is the valve designed at 60 under 30, to Newton's tolerance. */
START_TEST(depends_on_pressure_ratio) {
  const char *laws[] = {"standard", "linear"};
  for (int l = 0; l < 2; l++) {
    ibv_loaded d60, d80;
    ibv_leaflet r60 = reference_at(laws[l], 60, &d60), r80 = reference_at(laws[l], 80, &d80);
    ibv_leaflet a = solve(&r60, 30), b = solve(&r80, 40);
    double moved = max_distance(&a, &r60), gap = max_distance(&a, &b);
    ck_assert_msg(moved > 1e-3 && gap < 1e-6 * moved, "%s: 30/60 and 40/80 differ by %g cm (moved %g)", laws[l], gap,
                  moved);
    ibv_leaflet_free(&a);
    ibv_leaflet_free(&b);
    ibv_leaflet_free(&r60);
    ibv_leaflet_free(&r80);
    ibv_loaded_free(&d60);
    ibv_loaded_free(&d80);
  }
}
END_TEST

START_TEST(bad_input) {
  ibv_loaded d;
  ibv_leaflet ref = reference("standard", &d), out;
  ibv_newton_opts o;
  ibv_newton_opts_default(&o);
  ibv_err e;
  const double bad[] = {0, -10, 1001, NAN};
  for (int i = 0; i < 4; i++) ck_assert_int_eq(ibv_static_load(&out, &ref, bad[i], &o, NULL, &e), IBV_EINPUT);
  /* a Newton that cannot converge (one iteration, two extra ones asked): every step fails, the
   * step is halved down to the smallest ratio, and the failure is reported with nothing kept */
  o.max_iterations = 1;
  ck_assert_int_eq(ibv_static_load(&out, &ref, 90, &o, NULL, &e), IBV_ESOLVE);
  ck_assert_ptr_null(out.X);
  ck_assert_msg(strstr(e.msg, "no equilibrium beyond 60 mmHg on the way to 90") != NULL, "%s", e.msg);
  ibv_newton_opts_default(&o);
  ref.pressure = 0;
  ck_assert_int_eq(ibv_static_load(&out, &ref, 60, &o, NULL, &e), IBV_EINPUT);
  ibv_leaflet_free(&ref);
  ibv_loaded_free(&d);
}
END_TEST

static Suite *static_load_suite(void) {
  Suite *s = suite_create("static_load");
  TCase *tc = tcase_create("static_load");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, design_pressure_and_round_trip);
  tcase_add_test(tc, strains_with_pressure);
  tcase_add_test(tc, depends_on_pressure_ratio);
  tcase_add_test(tc, bad_input);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(static_load_suite)
