/* test_rcr_design.c -- the paper's Windkessel recipe (rcr_design.h) gives the
 * R_p, R_d and C the simulations run with (ibv_rcr_preset, from the authors'
 * inputs; verify/data/rcr_windkessel_parameters.txt), for all three loads. */
#include <math.h>

#include "cardio/rcr_design.h"
#include "check_main.h"

START_TEST(recipe_matches_presets) {
  const ibv_load loads[3] = {IBV_LOAD_NORMAL, IBV_LOAD_HYPO, IBV_LOAD_HYPER};
  for (int l = 0; l < 3; l++) {
    ibv_rcr_recipe r;
    ibv_rcr_derived d;
    ibv_rcr w;
    ibv_err e;
    ibv_rcr_recipe_preset(&r, loads[l]);
    ck_assert_int_eq(ibv_rcr_derive(&r, &d, &e), IBV_OK);
    ibv_rcr_preset(&w, loads[l]);
    ck_assert_double_eq_tol(d.R_p / w.R_p, 1, 1e-10);
    ck_assert_double_eq_tol(d.R_d / w.R_d, 1, 1e-10);
    ck_assert_double_eq_tol(d.C / w.C, 1, 1e-10);
  }
}
END_TEST

/* The paper's printed numbers for the normal load: 96 mmHg, 76.81, 1182.10, 0.0018. */
START_TEST(paper_numbers_normal) {
  ibv_rcr_recipe r;
  ibv_rcr_derived d;
  ibv_err e;
  ibv_rcr_recipe_preset(&r, IBV_LOAD_NORMAL);
  ck_assert_int_eq(ibv_rcr_derive(&r, &d, &e), IBV_OK);
  ck_assert_double_eq_tol(d.P_mean, 96, 1e-12);
  ck_assert_double_eq_tol(d.R_p, 76.81, 0.005);
  ck_assert_double_eq_tol(d.R_d, 1182.10, 0.005);
  ck_assert_double_eq_tol(d.C, 0.0018, 0.00005);
  /* with the paper's rounded ratio 0.064, R_p would be 75.7: the paper's R_p comes from 77/1185 */
  r.ratio = 0.064;
  ibv_rcr_derive(&r, &d, &e);
  ck_assert(fabs(d.R_p - 76.81) > 1);
  r.P_1 = 80;
  ck_assert_int_eq(ibv_rcr_derive(&r, &d, &e), IBV_EINPUT);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("rcr_design");
  TCase *t = tcase_create("core");
  tcase_add_test(t, recipe_matches_presets);
  tcase_add_test(t, paper_numbers_normal);
  suite_add_tcase(s, t);
  return s;
}
IBV_TEST_MAIN(suite)
