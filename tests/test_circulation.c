/* test_circulation.c -- the Windkessel step and the Fourier-series tools. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cardio/circulation.h"
#include "check_main.h"

/* With constant Q the backward-Euler fixed point is P_wk = Q R_d exactly,
 * and P_ao = Q (R_d + R_p). */
START_TEST(rcr_steady_state) {
  ibv_rcr w;
  ibv_rcr_preset(&w, IBV_LOAD_NORMAL);
  ck_assert_double_eq_tol(w.P_ao, 120 * IBV_MMHG, 1e-9);
  double Q = 101.7;
  for (int i = 0; i < 20000; i++) ibv_rcr_step(&w, Q, 1e-2); /* 93 time constants R_d C */
  ck_assert_double_eq_tol(w.P_wk / (Q * w.R_d), 1.0, 1e-12);
  ck_assert_double_eq_tol(w.P_ao / (Q * (w.R_d + w.R_p)), 1.0, 1e-12);
}
END_TEST

/* With Q = 0 each step multiplies P_wk by 1/(1 + dt/(R_d C)). */
START_TEST(rcr_decay_factor) {
  ibv_rcr w;
  ibv_rcr_preset(&w, IBV_LOAD_HYPER);
  double P0 = w.P_wk, dt = 2e-4;
  ibv_rcr_step(&w, 0, dt);
  ck_assert_double_eq_tol(w.P_wk / P0, 1 / (1 + dt / (w.R_d * w.C)), 1e-15);
  ck_assert_double_eq(w.P_ao, w.P_wk);
}
END_TEST

START_TEST(fourier_eval_known) {
  ibv_fourier f;
  double a[2] = {1, 0}, b[2] = {0, 3};
  f.n_terms = 2;
  f.period = 2;
  f.a0 = 0.5;
  f.a = a;
  f.b = b;
  double t = 0.3;
  ck_assert_double_eq_tol(ibv_fourier_eval(&f, t, 2), 0.5 + cos(IBV_PI * t) + 3 * sin(2 * IBV_PI * t), 1e-14);
  ck_assert_double_eq_tol(ibv_fourier_eval(&f, t, 1), 0.5 + cos(IBV_PI * t), 1e-14);
}
END_TEST

START_TEST(fourier_read_errors) {
  char path[1024];
  snprintf(path, sizeof path, "%s/bad_fourier.txt", ibv_test_tmpdir());
  FILE *f = fopen(path, "w");
  fputs("# header\n3\n0.8\n1.0\n0.1 0.2\nx y\n", f);
  fclose(f);
  ibv_fourier c;
  ibv_err e;
  ck_assert_int_eq(ibv_fourier_read(&c, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, ":6: expected two numbers") != NULL, "%s", e.msg);
  f = fopen(path, "w");
  fputs("2\n0.8\n1.0\n0.1 0.2\n", f);
  fclose(f);
  ck_assert_int_eq(ibv_fourier_read(&c, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "1 of 2") != NULL, "%s", e.msg);
  f = fopen(path, "w");
  fputs("2\n0.8\n1.0\n0.1 0.2\n0.3 0.4\n", f);
  fclose(f);
  ck_assert_int_eq(ibv_fourier_read(&c, path, &e), IBV_OK);
  ck_assert_double_eq(c.b[1], 0.4);
  ibv_fourier_free(&c);
  remove(path);
  ck_assert_int_eq(ibv_fourier_read(&c, "no/such/file", &e), IBV_EINPUT);
}
END_TEST

/* The smoothed series has the mean of the piecewise-linear curve (smoothing
 * keeps the mean): the trapezoid areas of the control polygon over 0.8 s. */
START_TEST(lv_pressure_mean) {
  ibv_fourier f;
  ibv_err e;
  ck_assert_int_eq(ibv_fourier_lv_pressure(&f, IBV_LOAD_NORMAL, 50, 0, &e), IBV_OK);
  double t[] = {0, 0.02, 0.06, 0.40, 0.53, 0.58, 0.75, 0.8}, p[] = {0, -4, 2, 6, 14, 120, 130, 8}, area = 0;
  for (int i = 0; i < 7; i++) area += 0.5 * (p[i] + p[i + 1]) * (t[i + 1] - t[i]);
  /* the mean of the samples at t = 0, dt, ..., T - dt (the left-point rule on the linear
     interpolant) misses the trapezoid rule's by exactly -(p_end - p_start) dt / 2 / T =
     -8 x 5e-6 / 2 / 0.8 = -2.5e-5 mmHg (the interpolant's other errors cancel: it is linear) */
  ck_assert_double_eq_tol(f.a0 - area / 0.8, -8 * 5e-6 / 2 / 0.8, 1e-9);
  ibv_fourier_free(&f);
}
END_TEST

static Suite *circulation_suite(void) {
  Suite *s = suite_create("circulation");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, rcr_steady_state);
  tcase_add_test(tc, rcr_decay_factor);
  tcase_add_test(tc, fourier_eval_known);
  tcase_add_test(tc, fourier_read_errors);
  tcase_add_test(tc, lv_pressure_mean);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(circulation_suite)
