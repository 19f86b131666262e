/* test_fluid.c -- properties of the fluid integrator that need no exact solution.
 *
 *  - projection: random velocity, ibv_fluid_project, max |D u| < 1e-12 (u = O(1), h = 0.25),
 *    on every periodic/wall combination and on a Nz = 1 slab;
 *  - a step with convection, body force and a random face force leaves |D u| < 1e-12;
 *  - the disk meter integrates w = 1 to the disk's area (exact-area weights);
 *  - a run allocates only what its scene uses (Stokes flow: no convection arrays);
 *  - the fields after three steps do not depend on the thread count, bit for bit;
 *  - nor on the convection rows' instruction set (AVX2 against SSE2, both schemes, walls and
 *    periodic axes, a random start), bit for bit;
 *  - bad input is refused.
 * (The FSI box's clamp and straightener, a state force, are tested in test_boxforce.c.) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "fluid/fastsolve.h"
#include "fluid/fluid.h"

static double urand(unsigned *s) {
  *s = *s * 1103515245u + 12345u;
  return ((*s >> 8) & 0xffffff) / (double)0xffffff - 0.5;
}

static ibv_fluid *make(const int n[3], const int per[3], int conv) {
  ibv_grid g;
  ibv_err err;
  const double lo[3] = {-1, -1, -1};
  ck_assert_int_eq(ibv_grid_init(&g, n, 0.25, lo, per, &err), IBV_OK);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.threads = 1;
  p.convection = conv;
  ibv_fluid *fl;
  ck_assert_msg(ibv_fluid_create(&fl, &g, &p, &err) == IBV_OK, "%s", err.msg);
  return fl;
}

static void randomise(ibv_fluid *fl, unsigned seed) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  for (int c = 0; c < 3; c++) {
    double *u = ibv_fluid_velocity(fl, c);
    for (int k = 0; k < ibv_grid_count(g, c, 2); k++)
      for (int j = 0; j < ibv_grid_count(g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(g, c, 0); i++) {
          int ic = c == 0 ? i : c == 1 ? j : k;
          int wall = !g->periodic[c] && (ic == 0 || ic == g->n[c]);
          u[ibv_grid_index(g, c, i, j, k)] = wall ? 0 : urand(&seed);
        }
  }
}

START_TEST(test_projection) {
  for (int mask = 0; mask < 8; mask++) {
    const int per[3] = {mask & 1, (mask >> 1) & 1, (mask >> 2) & 1};
    const int n[3] = {7, 6, 5};
    ibv_fluid *fl = make(n, per, IBV_CONV_UPWIND3);
    ibv_err err;
    randomise(fl, 99u + (unsigned)mask);
    ck_assert(ibv_fluid_max_divergence(fl) > 0.1);
    ck_assert_int_eq(ibv_fluid_project(fl, &err), IBV_OK);
    double d = ibv_fluid_max_divergence(fl);
    ck_assert_msg(d < 1e-12, "per=%d%d%d div %g", per[0], per[1], per[2], d);
    ibv_fluid_free(fl);
  }
  const int n2[3] = {8, 8, 1}, per2[3] = {0, 1, 1};
  ibv_fluid *fl = make(n2, per2, IBV_CONV_CENTRED);
  ibv_err err;
  randomise(fl, 5u);
  ck_assert_int_eq(ibv_fluid_project(fl, &err), IBV_OK);
  ck_assert(ibv_fluid_max_divergence(fl) < 1e-12);
  ibv_fluid_free(fl);
}
END_TEST

START_TEST(test_step_divergence) {
  for (int mask = 0; mask < 8; mask++) {
    const int per[3] = {mask & 1, (mask >> 1) & 1, (mask >> 2) & 1};
    const int n[3] = {6, 7, 8};
    ibv_fluid *fl = make(n, per, mask & 1 ? IBV_CONV_CENTRED : IBV_CONV_UPWIND3);
    ibv_err err;
    randomise(fl, 7u + (unsigned)mask);
    ck_assert_int_eq(ibv_fluid_project(fl, &err), IBV_OK);
    const ibv_grid *g = ibv_fluid_grid(fl);
    double *F = malloc(ibv_grid_size(g, 1) * sizeof *F);
    unsigned s = 3;
    for (size_t i = 0; i < ibv_grid_size(g, 1); i++) F[i] = urand(&s);
    for (int k = 0; k < ibv_grid_count(g, 1, 2); k++) /* walls of v hold 0 */
      for (int i = 0; i < ibv_grid_count(g, 1, 0); i++)
        if (!per[1]) {
          F[ibv_grid_index(g, 1, i, 0, k)] = 0;
          F[ibv_grid_index(g, 1, i, g->n[1], k)] = 0;
        }
    ibv_fluid_forcing f = {{0.1, 0.2, 0.7}, {NULL, F, NULL}};
    for (int step = 0; step < 3; step++) {
      ck_assert_int_eq(ibv_fluid_step(fl, 0.01, &f, &err), IBV_OK);
      double d = ibv_fluid_max_divergence(fl);
      ck_assert_msg(d < 1e-12, "per=%d%d%d step %d div %g", per[0], per[1], per[2], step, d);
    }
    free(F);
    ibv_fluid_free(fl);
  }
}
END_TEST

START_TEST(test_meter_area) {
  ibv_grid g;
  ibv_err err;
  const int n[3] = {36, 36, 8}, per[3] = {0, 0, 1};
  const double lo[3] = {-2.25, -2.25, -4};
  ck_assert_int_eq(ibv_grid_init(&g, n, 0.125, lo, per, &err), IBV_OK);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.convection = IBV_CONV_NONE;
  ibv_fluid *fl;
  ck_assert_int_eq(ibv_fluid_create(&fl, &g, &p, &err), IBV_OK);
  double *w = ibv_fluid_velocity(fl, 2);
  for (size_t i = 0; i < ibv_grid_size(&g, 2); i++) w[i] = 1;
  const double c[3] = {0.1, -0.2, -3.3}; /* the plane between two w layers */
  double q = ibv_fluid_disk_flux(fl, c, 1.25);
  ck_assert_msg(fabs(q - IBV_PI * 1.25 * 1.25) < 1e-12, "disk flux %.15g", q);
  ibv_fluid_free(fl);
}
END_TEST

START_TEST(test_allocates_only_what_is_used) {
  const int n[3] = {8, 8, 8}, per[3] = {0, 0, 1};
  ibv_fluid *a = make(n, per, IBV_CONV_NONE), *b = make(n, per, IBV_CONV_UPWIND3);
  ck_assert(ibv_fluid_bytes(a) < ibv_fluid_bytes(b));
  ibv_fluid_free(a);
  ibv_fluid_free(b);
}
END_TEST

/* Every threaded loop of a step writes disjoint rows and the fast solvers split planes and
 * columns (fastsolve.h): three steps (the two-pass start, then AB2) with convection, a body
 * force and a random face force give the same velocity and pressure bit for bit on 1 and
 * on 3 threads, on a grid above the thread cut-off with the FSI box's walls. */
START_TEST(test_thread_count_independent) {
  const int n[3] = {40, 36, 48}, per[3] = {0, 0, 1};
  ibv_grid g;
  ibv_err err;
  const double lo[3] = {-1, -1, -1};
  ck_assert_int_eq(ibv_grid_init(&g, n, 0.05, lo, per, &err), IBV_OK);
  ck_assert(ibv_grid_size(&g, IBV_CELL) >= IBV_FLUID_OMP_MIN_POINTS);
  double *face[3], *res[2][4];
  unsigned seed = 7u;
  for (int c = 0; c < 3; c++) {
    face[c] = malloc(ibv_grid_size(&g, c) * sizeof(double));
    for (size_t q = 0; q < ibv_grid_size(&g, c); q++) face[c][q] = 100 * urand(&seed);
  }
  for (int t = 0; t < 2; t++) {
    ibv_fluid_params p;
    ibv_fluid_params_default(&p);
    p.fft_estimate = 1;
    p.threads = t == 0 ? 1 : 3;
    ibv_fluid *fl;
    ck_assert_msg(ibv_fluid_create(&fl, &g, &p, &err) == IBV_OK, "%s", err.msg);
    ck_assert_int_eq(ibv_fluid_threads(fl), p.threads);
    ibv_fluid_forcing f = {{0, 0, 50.0}, {face[0], face[1], face[2]}};
    for (int s = 0; s < 3; s++) ck_assert_msg(ibv_fluid_step(fl, 1e-3, &f, &err) == IBV_OK, "%s", err.msg);
    for (int c = 0; c < 4; c++) {
      size_t np = ibv_grid_size(&g, c);
      const double *src = c < 3 ? ibv_fluid_velocity(fl, c) : ibv_fluid_pressure(fl);
      res[t][c] = malloc(np * sizeof(double));
      memcpy(res[t][c], src, np * sizeof(double));
    }
    ibv_fluid_free(fl);
  }
  for (int c = 0; c < 4; c++) {
    ck_assert_msg(memcmp(res[0][c], res[1][c], ibv_grid_size(&g, c) * sizeof(double)) == 0,
                  "field %d: 1 and 3 threads differ", c);
    free(res[0][c]);
    free(res[1][c]);
  }
  for (int c = 0; c < 3; c++) free(face[c]);
}
END_TEST

START_TEST(test_simd_same) {
  const int n[3] = {12, 10, 16};
  const int pers[2][3] = {{0, 0, 1}, {1, 0, 0}};
  const int convs[2] = {IBV_CONV_UPWIND3, IBV_CONV_CENTRED};
  ibv_err err;
  if (!ibv_fluid_has_avx2()) printf("test_simd_same: no AVX2 on this CPU: both runs are SSE2 (a self-comparison)\n");
  for (int q = 0; q < 2; q++)
    for (int v = 0; v < 2; v++) {
      double *res[2][4];
      for (int a = 0; a < 2; a++) {
        ibv_fluid *fl = make(n, pers[q], convs[v]);
        ck_assert_int_eq(ibv_fluid_simd(fl), ibv_fluid_has_avx2()); /* the default: AVX2 where there is */
        ck_assert_int_eq(ibv_fluid_set_simd(fl, a), a && ibv_fluid_has_avx2());
        randomise(fl, 11u + (unsigned)(2 * q + v));
        ck_assert_msg(ibv_fluid_project(fl, &err) == IBV_OK, "%s", err.msg);
        ibv_fluid_forcing f = {{0, 0, 5.0}, {NULL, NULL, NULL}};
        for (int s = 0; s < 3; s++) ck_assert_msg(ibv_fluid_step(fl, 2e-3, &f, &err) == IBV_OK, "%s", err.msg);
        const ibv_grid *g = ibv_fluid_grid(fl);
        for (int c = 0; c < 4; c++) {
          size_t np = ibv_grid_size(g, c);
          const double *src = c < 3 ? ibv_fluid_velocity(fl, c) : ibv_fluid_pressure(fl);
          res[a][c] = malloc(np * sizeof(double));
          memcpy(res[a][c], src, np * sizeof(double));
        }
        if (a == 1) {
          for (int c = 0; c < 4; c++) {
            ck_assert_msg(memcmp(res[0][c], res[1][c], ibv_grid_size(g, c) * sizeof(double)) == 0,
                          "field %d (periodic set %d, scheme %d): SSE2 and AVX2 rows differ", c, q, v);
            free(res[0][c]);
            free(res[1][c]);
          }
        }
        ibv_fluid_free(fl);
      }
    }
}
END_TEST

START_TEST(test_bad_input) {
  ibv_grid g;
  ibv_err err;
  const int n[3] = {4, 4, 4}, per[3] = {1, 1, 1};
  const double lo[3] = {0, 0, 0};
  ck_assert_int_eq(ibv_grid_init(&g, n, 1, lo, per, &err), IBV_OK);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.rho = 0;
  ibv_fluid *fl;
  ck_assert_int_eq(ibv_fluid_create(&fl, &g, &p, &err), IBV_EINPUT);
  ibv_fluid_params_default(&p);
  p.convection = 7;
  ck_assert_int_eq(ibv_fluid_create(&fl, &g, &p, &err), IBV_EINPUT);
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  ck_assert_int_eq(ibv_fluid_create(&fl, &g, &p, &err), IBV_OK);
  ck_assert_int_eq(ibv_fluid_step(fl, -1, NULL, &err), IBV_EINPUT);
  ibv_fluid_free(fl);
}
END_TEST

static Suite *fluid_suite(void) {
  Suite *s = suite_create("fluid");
  TCase *tc = tcase_create("properties");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_projection);
  tcase_add_test(tc, test_step_divergence);
  tcase_add_test(tc, test_meter_area);
  tcase_add_test(tc, test_allocates_only_what_is_used);
  tcase_add_test(tc, test_thread_count_independent);
  tcase_add_test(tc, test_simd_same);
  tcase_add_test(tc, test_bad_input);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(fluid_suite)
