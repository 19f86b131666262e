/* test_forces.c -- spring laws and structure forces (forces.h).
 *
 * 1. The laws: tau(R(1+0.15)) = kappa (e^{0.15 lambda_c} - 1) = 5531.95 kappa
 *    for law 2 and e^{0.54 lambda_r} - 1 = 1.78882e5 for law 3 (paper/model.md §C6);
 *    zero in compression; tau = de/dL.
 * 2. On a random structure mixing all three laws (some springs slack):
 *    spring forces sum to zero, and F = -grad E by central differences. */
#include <math.h>
#include <stdlib.h>

#include "check_main.h"
#include "ib/forces.h"

static double urand(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return (*state >> 8) / 16777216.0;
}

/* ibv_structure_forces uses the structure's own exponential rate. */
START_TEST(test_structure_rate) {
  ibv_structure s;
  ibv_err err;
  ck_assert_int_eq(ibv_structure_alloc(&s, 2, 1, 0, &err), IBV_OK);
  s.X[3] = 1.2; /* vertex 1 at (1.2, 0, 0): L = 1.2, R = 1, E = 0.2 */
  s.ends[0] = 0;
  s.ends[1] = 1;
  s.kappa[0] = 3.0;
  s.rest[0] = 1.0;
  s.law[0] = IBV_SPRING_EXP_CIRC;
  s.lambda_circ = 7.0;
  double F[6];
  ck_assert_int_eq(ibv_structure_forces(&s, s.X, IBV_FORCE_SPRINGS, F, NULL, &err), IBV_OK);
  ck_assert_double_eq_tol(F[0], 3.0 * expm1(7.0 * 0.2), 1e-12);
  ck_assert_double_eq_tol(F[3], -3.0 * expm1(7.0 * 0.2), 1e-12);
  ibv_structure_free(&s);
}
END_TEST

START_TEST(test_laws) {
  ck_assert_double_eq_tol(ibv_spring_tension(IBV_SPRING_EXP_CIRC, 1.0, 1.0, 1.15) / 5531.95, 1.0, 1e-6);
  ck_assert_double_eq_tol(ibv_spring_tension(IBV_SPRING_EXP_RADIAL, 1.0, 2.0, 2.0 * 1.54) / 1.78882e5, 1.0, 1e-5);
  ck_assert_double_eq(ibv_spring_tension(IBV_SPRING_EXP_CIRC, 3.0, 1.0, 0.9), 0.0);
  ck_assert_double_eq(ibv_spring_energy(IBV_SPRING_EXP_RADIAL, 3.0, 1.0, 0.9), 0.0);
  ck_assert_double_eq_tol(ibv_spring_tension(IBV_SPRING_LINEAR, 4.0, 1.0, 0.5), -2.0, 1e-15);
  /* an explicit rate: kappa (e^{lambda E} - 1) with lambda = 10, E = 0.1 */
  ck_assert_double_eq_tol(ibv_spring_tension_rate(IBV_SPRING_EXP_CIRC, 2.0, 1.0, 10.0, 1.1), 2.0 * expm1(1.0), 1e-14);
  int laws[3] = {IBV_SPRING_LINEAR, IBV_SPRING_EXP_CIRC, IBV_SPRING_EXP_RADIAL};
  for (int q = 0; q < 3; q++)
    for (double L = 0.5; L < 1.2; L += 0.013) {
      double d = 1e-6;
      double fd = (ibv_spring_energy(laws[q], 2.0, 0.8, L + d) - ibv_spring_energy(laws[q], 2.0, 0.8, L - d)) / (2 * d);
      double t = ibv_spring_tension(laws[q], 2.0, 0.8, L);
      ck_assert_double_le(fabs(fd - t), 1e-6 * (1.0 + fabs(t)));
    }
}
END_TEST

static void random_structure(ibv_structure *s, unsigned seed) {
  enum { N = 30, NS = 80, NT = 6 };
  ck_assert_int_eq(ibv_structure_alloc(s, N, NS, NT, NULL), IBV_OK);
  for (int i = 0; i < 3 * N; i++) s->X[i] = urand(&seed);
  for (int e = 0; e < NS; e++) {
    int a = (int)(urand(&seed) * N), b = (a + 1 + (int)(urand(&seed) * (N - 1))) % N;
    s->ends[2 * e] = a;
    s->ends[2 * e + 1] = b;
    s->law[e] = (e % 3 == 0) ? IBV_SPRING_LINEAR : (e % 3 == 1) ? IBV_SPRING_EXP_CIRC : IBV_SPRING_EXP_RADIAL;
    double L = sqrt(pow(s->X[3 * b] - s->X[3 * a], 2) + pow(s->X[3 * b + 1] - s->X[3 * a + 1], 2) +
                    pow(s->X[3 * b + 2] - s->X[3 * a + 2], 2));
    /* strains between -10% and +10%: a third of them in compression */
    s->rest[e] = L / (1.0 + 0.2 * urand(&seed) - 0.07);
    s->kappa[e] = 0.5 + urand(&seed);
  }
  for (int t = 0; t < NT; t++) {
    s->tindex[t] = (int)(urand(&seed) * N);
    s->tkappa[t] = 10.0 * urand(&seed);
    for (int d = 0; d < 3; d++) s->tX[3 * t + d] = s->X[3 * s->tindex[t] + d] + 0.1 * urand(&seed);
  }
}

START_TEST(test_gradient) {
  ibv_structure s;
  random_structure(&s, 2024u + (unsigned)_i);
  ck_assert_int_eq(ibv_structure_check(&s, NULL), IBV_OK);
  double *F = malloc(3 * s.n * sizeof(double)), *Y = malloc(3 * s.n * sizeof(double));
  double E0;
  /* spring forces alone sum to zero */
  ck_assert_int_eq(ibv_structure_forces(&s, s.X, IBV_FORCE_SPRINGS, F, &E0, NULL), IBV_OK);
  double sum[3] = {0, 0, 0}, mag = 0;
  for (size_t i = 0; i < s.n; i++)
    for (int d = 0; d < 3; d++) {
      sum[d] += F[3 * i + d];
      mag += fabs(F[3 * i + d]);
    }
  ck_assert(mag > 0);
  for (int d = 0; d < 3; d++) ck_assert_double_le(fabs(sum[d]), 1e-13 * mag);
  /* F = -grad E, every coordinate, by central differences */
  ck_assert_int_eq(ibv_structure_forces(&s, s.X, IBV_FORCE_ALL, F, &E0, NULL), IBV_OK);
  for (size_t i = 0; i < 3 * s.n; i++) Y[i] = s.X[i];
  double dmax = 0, fmax = 0;
  for (size_t i = 0; i < 3 * s.n; i++) {
    double d = 1e-6, Ep, Em;
    double *G = malloc(3 * s.n * sizeof(double));
    Y[i] = s.X[i] + d;
    ibv_structure_forces(&s, Y, IBV_FORCE_ALL, G, &Ep, NULL);
    Y[i] = s.X[i] - d;
    ibv_structure_forces(&s, Y, IBV_FORCE_ALL, G, &Em, NULL);
    Y[i] = s.X[i];
    free(G);
    double fd = -(Ep - Em) / (2 * d);
    if (fabs(fd - F[i]) > dmax) dmax = fabs(fd - F[i]);
    if (fabs(F[i]) > fmax) fmax = fabs(F[i]);
  }
  ck_assert_double_le(dmax, 1e-6 * fmax);
  free(F);
  free(Y);
  ibv_structure_free(&s);
}
END_TEST

START_TEST(test_worst_spring) {
  ibv_structure s;
  random_structure(&s, 5u);
  s.rest[17] *= 0.1; /* strain about 9 */
  double strain;
  ck_assert_int_eq(ibv_structure_worst_spring(&s, s.X, &strain), 17);
  ck_assert(strain > 5.0);
  ibv_structure_free(&s);
}
END_TEST

static Suite *forces_suite(void) {
  Suite *s = suite_create("forces");
  TCase *tc = tcase_create("forces");
  tcase_add_test(tc, test_laws);
  tcase_add_test(tc, test_structure_rate);
  tcase_add_loop_test(tc, test_gradient, 0, 4);
  tcase_add_test(tc, test_worst_spring);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(forces_suite)
