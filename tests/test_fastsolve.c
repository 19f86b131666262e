/* test_fastsolve.c -- each fast solver inverts its own discrete operator.
 *
 * For every combination of periodic / wall axes (and one-cell-thick periodic slabs), for
 * every field (u, v, w faces and the cell-centred pressure): take random x, form
 * b = (alpha I + beta L) x with ibv_fastsolve_apply, solve with ibv_fastsolve_solve and
 * compare with x. Helmholtz (alpha = 1, beta = -c) must return x to round-off; Poisson
 * (alpha = 0, beta = 1) returns x minus its mean when L has the constant null vector. The
 * axis lengths differ (7, 5, 6) so that a mix-up of axes cannot pass. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "fluid/fastsolve.h"

static double urand(unsigned *s) {
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffffff) / (double)0xffffff - 0.5;
}

/* Relative max error of solve(apply(x)) against x (mean removed when singular). */
static double roundtrip(const int n[3], const int per[3], int c, double alpha, double beta) {
  ibv_grid g;
  ibv_err err;
  const double lo[3] = {-1, 0.5, 2};
  ck_assert_int_eq(ibv_grid_init(&g, n, 0.3, lo, per, &err), IBV_OK);
  ibv_fastsolve_opts o;
  ibv_fastsolve_opts_default(&o);
  o.estimate = 1;
  o.threads = 1;
  ibv_fastsolve *fs;
  ck_assert_msg(ibv_fastsolve_create(&fs, &g, c, &o, &err) == IBV_OK, "%s", err.msg);
  size_t np = ibv_grid_size(&g, c);
  double *x = malloc(np * sizeof *x), *b = malloc(np * sizeof *b), *y = malloc(np * sizeof *y);
  unsigned seed = 12345u + (unsigned)(c * 7 + per[0] + 2 * per[1] + 4 * per[2]);
  for (size_t i = 0; i < np; i++) x[i] = urand(&seed);
  if (c < 3 && !per[c]) { /* walls of the normal component hold 0 */
    for (int k = 0; k < ibv_grid_count(&g, c, 2); k++)
      for (int j = 0; j < ibv_grid_count(&g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(&g, c, 0); i++) {
          int ia = c == 0 ? i : c == 1 ? j : k;
          if (ia == 0 || ia == n[c]) x[ibv_grid_index(&g, c, i, j, k)] = 0;
        }
  }
  if (alpha == 0 && ibv_fastsolve_singular(&g, c)) {
    double mean = 0;
    for (size_t i = 0; i < np; i++) mean += x[i];
    mean /= (double)np;
    for (size_t i = 0; i < np; i++) x[i] -= mean;
  }
  ibv_fastsolve_apply(&g, c, alpha, beta, x, b, 1);
  ck_assert_msg(ibv_fastsolve_solve(fs, alpha, beta, b, y, &err) == IBV_OK, "%s", err.msg);
  double emax = 0, xmax = 0;
  for (size_t i = 0; i < np; i++) {
    emax = fmax(emax, fabs(y[i] - x[i]));
    xmax = fmax(xmax, fabs(x[i]));
  }
  free(x);
  free(b);
  free(y);
  ibv_fastsolve_free(fs);
  return emax / xmax;
}

START_TEST(test_all_combinations) {
  for (int mask = 0; mask < 8; mask++) {
    const int per[3] = {mask & 1, (mask >> 1) & 1, (mask >> 2) & 1};
    const int n[3] = {7, 5, 6};
    for (int c = 0; c <= IBV_CELL; c++) {
      double eh = roundtrip(n, per, c, 1.0, -0.37);
      double ep = roundtrip(n, per, c, 0.0, 1.0);
      ck_assert_msg(eh < 1e-12, "Helmholtz per=%d%d%d c=%d err %g", per[0], per[1], per[2], c, eh);
      ck_assert_msg(ep < 1e-11, "Poisson per=%d%d%d c=%d err %g", per[0], per[1], per[2], c, ep);
    }
  }
}
END_TEST

START_TEST(test_slabs) { /* Nz = 1, periodic z: the 2-D problems */
  for (int mask = 0; mask < 4; mask++) {
    const int per[3] = {mask & 1, (mask >> 1) & 1, 1};
    const int n[3] = {8, 6, 1};
    for (int c = 0; c <= IBV_CELL; c++) {
      double eh = roundtrip(n, per, c, 1.0, -2.0);
      double ep = roundtrip(n, per, c, 0.0, 1.0);
      ck_assert_msg(eh < 1e-12, "slab Helmholtz per=%d%d c=%d err %g", per[0], per[1], c, eh);
      ck_assert_msg(ep < 1e-11, "slab Poisson per=%d%d c=%d err %g", per[0], per[1], c, ep);
    }
  }
}
END_TEST

/* The solve splits planes and columns between threads, each piece by the same plan: the
 * result must be the same bit for bit on 1 and on 3 threads (a grid above the thread
 * cut-off, walls in x and y as the FSI box, every component), and the planned reference
 * transforms must not disturb it. */
START_TEST(test_thread_count_independent) {
  const int n[3] = {40, 36, 48}, per[3] = {0, 0, 1};
  const double lo[3] = {0, 0, 0};
  ibv_grid g;
  ibv_err err;
  ck_assert_int_eq(ibv_grid_init(&g, n, 0.1, lo, per, &err), IBV_OK);
  for (int c = 0; c <= IBV_CELL; c++) {
    size_t np = ibv_grid_size(&g, c);
    ck_assert(np >= IBV_FLUID_OMP_MIN_POINTS);
    double *b = malloc(np * sizeof *b), *x[2];
    unsigned seed = 99u + (unsigned)c;
    for (size_t i = 0; i < np; i++) b[i] = urand(&seed);
    for (int t = 0; t < 2; t++) {
      ibv_fastsolve_opts o;
      ibv_fastsolve_opts_default(&o);
      o.estimate = 1;
      o.threads = t == 0 ? 1 : 3;
      o.reference = t;
      ibv_fastsolve *fs;
      ck_assert_msg(ibv_fastsolve_create(&fs, &g, c, &o, &err) == IBV_OK, "%s", err.msg);
      if (t) ibv_fastsolve_transforms_only(fs);
      x[t] = malloc(np * sizeof *x[t]);
      for (size_t i = 0; i < np; i++) x[t][i] = 1e300; /* every point must be written */
      ck_assert_msg(
          ibv_fastsolve_solve(fs, c == IBV_CELL ? 0.0 : 1.0, c == IBV_CELL ? 1.0 : -0.2, b, x[t], &err) == IBV_OK, "%s",
          err.msg);
      ibv_fastsolve_free(fs);
    }
    ck_assert_msg(memcmp(x[0], x[1], np * sizeof(double)) == 0, "component %d: 1 and 3 threads differ", c);
    for (size_t i = 0; i < np; i++) ck_assert(fabs(x[0][i]) < 1e300);
    free(b);
    free(x[0]);
    free(x[1]);
  }
}
END_TEST

START_TEST(test_bad_input) {
  ibv_grid g;
  ibv_err err;
  const int n[3] = {4, 4, 4}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ck_assert_int_eq(ibv_grid_init(&g, n, 1, lo, per, &err), IBV_OK);
  ibv_fastsolve *fs;
  ck_assert_int_eq(ibv_fastsolve_create(&fs, &g, 7, NULL, &err), IBV_EINPUT);
  ibv_fastsolve_opts o;
  ibv_fastsolve_opts_default(&o);
  o.threads = 0;
  ck_assert_int_eq(ibv_fastsolve_create(&fs, &g, 0, &o, &err), IBV_EINPUT);
  /* alpha I + beta L with a zero mode that is not the mean: on h = 1 the periodic mode k = n/2
   * of one axis has eigenvalue -4 exactly, so alpha = 4, beta = 1 is singular there. */
  o.threads = 1;
  o.estimate = 1;
  ck_assert_int_eq(ibv_fastsolve_create(&fs, &g, IBV_CELL, &o, &err), IBV_OK);
  const size_t m = ibv_grid_size(&g, IBV_CELL);
  double *b = calloc(m, sizeof *b), *x = calloc(m, sizeof *x);
  ck_assert(b && x);
  for (size_t i = 0; i < m; i++) b[i] = (double)(i % 5) - 2.0;
  ck_assert_int_eq(ibv_fastsolve_solve(fs, 4.0, 1.0, b, x, &err), IBV_ESOLVE);
  ck_assert(strstr(err.msg, "singular") != NULL);
  ck_assert_int_eq(ibv_fastsolve_solve(fs, 4.5, 1.0, b, x, &err), IBV_OK); /* no zero mode */
  free(b);
  free(x);
  ibv_fastsolve_free(fs);
}
END_TEST

static Suite *fastsolve_suite(void) {
  Suite *s = suite_create("fastsolve");
  TCase *tc = tcase_create("roundtrip");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_all_combinations);
  tcase_add_test(tc, test_slabs);
  tcase_add_test(tc, test_thread_count_independent);
  tcase_add_test(tc, test_bad_input);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(fastsolve_suite)
