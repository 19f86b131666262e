/* test_lambda_fit.c -- the exponential fit of lambda_fit.h: it recovers a
 * known law, and on May-Newman's P35 data it gives the rates the code uses
 * (paper: 57.46, 22.40; model.md §C6). If the data file, the fit or the
 * constants drift apart, this fails. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_main.h"
#include "valve/constitutive.h"
#include "valve/lambda_fit.h"

#define MAY_NEWMAN "verify/data/may_newman_2009_P35_digitized.txt"

START_TEST(recovers_known_law) {
  double E[12], s[12];
  for (int i = 0; i < 12; i++) {
    E[i] = 0.02 * i;
    s[i] = 3.0 * expm1(40.0 * E[i]);
  }
  ibv_exp_fit f;
  ibv_err e;
  ck_assert_int_eq(ibv_exp_fit_rate(E, s, 12, 0, 1, 500, &f, &e), IBV_OK);
  ck_assert_double_eq_tol(f.lambda, 40.0, 1e-7);
  ck_assert_double_eq_tol(f.A, 3.0, 1e-7);
  ck_assert(f.rms < 1e-6);
  s[5] *= 1.05; /* one point off by 5 %: still the minimum of the profile below */
  ck_assert_int_eq(ibv_exp_fit_rate(E, s, 12, 0, 1, 500, &f, &e), IBV_OK);
  /* the minimum: moving lambda either way raises the profile */
  double r0 = ibv_exp_fit_profile(E, s, 12, 0, f.lambda, NULL);
  ck_assert(ibv_exp_fit_profile(E, s, 12, 0, f.lambda * 1.001, NULL) > r0);
  ck_assert(ibv_exp_fit_profile(E, s, 12, 0, f.lambda / 1.001, NULL) > r0);
}
END_TEST

START_TEST(may_newman_rates) {
  ibv_stress_curve rad, circ;
  ibv_err e;
  ck_assert_msg(ibv_may_newman_read(MAY_NEWMAN, &rad, &circ, &e) == IBV_OK, "%s", e.msg);
  ck_assert_int_eq(rad.n, 13);
  ck_assert_int_eq(circ.n, 15);
  ibv_exp_fit fc, fr;
  ck_assert_int_eq(ibv_exp_fit_rate(circ.E, circ.stress, circ.n, 1, 1, 500, &fc, &e), IBV_OK);
  ck_assert_int_eq(ibv_exp_fit_rate(rad.E, rad.stress, rad.n, 1, 1, 500, &fr, &e), IBV_OK);
  /* the paper's two-decimal values, and the constants to 1e-5 relative (the
     authors' Matlab fit stopped at its own tolerance) */
  ck_assert_double_eq_tol(fc.lambda, 57.46, 0.005);
  ck_assert_double_eq_tol(fr.lambda, 22.40, 0.005);
  ck_assert_double_eq_tol(fc.lambda / IBV_LAMBDA_CIRC, 1.0, 1e-5);
  ck_assert_double_eq_tol(fr.lambda / IBV_LAMBDA_RADIAL, 1.0, 1e-5);
  /* the constants are no better a fit than ours */
  ck_assert(ibv_exp_fit_profile(circ.E, circ.stress, circ.n, 1, IBV_LAMBDA_CIRC, NULL) >= fc.rss * (1 - 1e-12));
  ck_assert(ibv_exp_fit_profile(rad.E, rad.stress, rad.n, 1, IBV_LAMBDA_RADIAL, NULL) >= fr.rss * (1 - 1e-12));
  ck_assert(fc.r2 > 0.95 && fr.r2 > 0.99);
}
END_TEST

START_TEST(read_errors) {
  char path[1024];
  snprintf(path, sizeof path, "%s/bad_may_newman.txt", ibv_test_tmpdir());
  FILE *f = fopen(path, "w");
  fputs("# --- radial ---\n1 0\n1.1 2 3\n", f);
  fclose(f);
  ibv_stress_curve r, c;
  ibv_err e;
  ck_assert_int_eq(ibv_may_newman_read(path, &r, &c, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, ":3: expected two numbers") != NULL, "%s", e.msg);
  ck_assert_int_eq(ibv_may_newman_read("no/such/file", &r, &c, &e), IBV_EIO);
  double E[3] = {0, 0.1, 0.2}, s[3] = {0, 1, 2};
  ibv_exp_fit x;
  ck_assert_int_eq(ibv_exp_fit_rate(E, s, 2, 0, 1, 10, &x, &e), IBV_EINPUT);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("lambda_fit");
  TCase *t = tcase_create("core");
  tcase_add_test(t, recovers_known_law);
  tcase_add_test(t, may_newman_rates);
  tcase_add_test(t, read_errors);
  suite_add_tcase(s, t);
  return s;
}
IBV_TEST_MAIN(suite)
