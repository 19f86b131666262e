/* test_ibstep.c -- the shapes and the midpoint IB step (shapes.h, ibstep.h).
 *
 *  - icosphere: 10*4^L + 2 vertices, 30*4^L springs, volume below 4/3 pi R^3 and
 *    converging to it; ring stack area equals the polygon's (ntheta/2) R^2 sin(2 pi/ntheta);
 *  - a relaxed structure (rest lengths = current lengths) in a fluid at rest stays put
 *    exactly, and the fluid stays at rest;
 *  - a uniform flow U on a triply periodic box (Stokes) carries every marker by U dt
 *    per step to round-off (J reproduces constants);
 *  - the blow-up guard: an absurd stiffness and time step stop the run with IBV_EBLOWUP
 *    and a message naming the step; the positions keep X^n. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"

#define PI 3.14159265358979323846

START_TEST(test_shapes) {
  ibv_structure s;
  double c[3] = {0, 0, 0}, prev = 0;
  for (int L = 0; L <= 3; L++) {
    int *f;
    size_t nf;
    ck_assert_int_eq(ibv_shape_icosphere(&s, c, 1.0, L, 1.0, 0.0, &f, &nf, NULL), IBV_OK);
    ck_assert_uint_eq(s.n, 10u * (1u << (2 * L)) + 2u);
    ck_assert_uint_eq(s.ns, 30u * (1u << (2 * L)));
    ck_assert_uint_eq(nf, 20u * (1u << (2 * L)));
    double v = ibv_shape_volume(s.X, f, nf);
    ck_assert(v > prev && v < 4.0 / 3.0 * PI);
    prev = v;
    free(f);
    ibv_structure_free(&s);
  }
  ck_assert_double_le(4.0 / 3.0 * PI - prev, 0.05);
  ck_assert_int_eq(ibv_shape_rings(&s, 0.5, 0.5, 0.2, 40, 3, 0.0, 0.1, 1.0, 0.0, NULL), IBV_OK);
  ck_assert_double_eq_tol(ibv_shape_ring_area(s.X, 40, 2), 20 * 0.04 * sin(2 * PI / 40), 1e-14);
  ibv_structure_free(&s);
}
END_TEST

static ibv_fluid *make_fluid(int N, const int per[3]) {
  ibv_grid g;
  int n[3] = {N, N, 4};
  double lo[3] = {0, 0, 0};
  ck_assert_int_eq(ibv_grid_init(&g, n, 1.0 / N, lo, per, NULL), IBV_OK);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.threads = 1;
  p.convection = IBV_CONV_NONE;
  p.mu = 0.1;
  ibv_fluid *fl;
  ibv_err err;
  ck_assert_msg(ibv_fluid_create(&fl, &g, &p, &err) == IBV_OK, "%s", err.msg);
  return fl;
}

START_TEST(test_rest_and_advection) {
  const int per[3] = {1, 1, 1};
  ibv_fluid *fl = make_fluid(16, per);
  ibv_structure s;
  ck_assert_int_eq(ibv_shape_rings(&s, 0.5, 0.5, 0.25, 32, 2, 0.0, 0.125, 5.0, 0.0, NULL), IBV_OK);
  for (size_t e = 0; e < s.ns; e++) { /* relaxed: rest length = current length */
    const double *a = s.X + 3 * s.ends[2 * e], *b = s.X + 3 * s.ends[2 * e + 1];
    s.rest[e] = sqrt(pow(b[0] - a[0], 2) + pow(b[1] - a[1], 2) + pow(b[2] - a[2], 2));
  }
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  ibv_ib *ib;
  ibv_err err;
  ck_assert_int_eq(ibv_ib_create(&ib, fl, &s, &k, &err), IBV_OK);
  for (int t = 0; t < 3; t++) ck_assert_msg(ibv_ib_step(ib, 1e-3, NULL, &err) == IBV_OK, "%s", err.msg);
  double d = 0;
  for (size_t q = 0; q < 3 * s.n; q++) d = fmax(d, fabs(ibv_ib_positions(ib)[q] - s.X[q]));
  ck_assert_double_le(d, 1e-15);
  double umax = 0; /* and the fluid stays at rest: the relaxed springs pull on nothing */
  for (int c = 0; c < 3; c++) {
    const double *u = ibv_fluid_velocity(fl, c);
    for (size_t q = 0; q < ibv_grid_size(ibv_fluid_grid(fl), c); q++) umax = fmax(umax, fabs(u[q]));
  }
  ck_assert_double_le(umax, 1e-12);
  /* uniform flow */
  const ibv_grid *g = ibv_fluid_grid(fl);
  const double U[3] = {0.3, -0.2, 0.1};
  for (int c = 0; c < 3; c++) {
    double *u = ibv_fluid_velocity(fl, c);
    for (size_t q = 0; q < ibv_grid_size(g, c); q++) u[q] = U[c];
  }
  ibv_fluid_restart(fl);
  double *X0 = malloc(3 * s.n * sizeof(double));
  memcpy(X0, ibv_ib_positions(ib), 3 * s.n * sizeof(double));
  for (int t = 0; t < 4; t++) ck_assert_msg(ibv_ib_step(ib, 1e-3, NULL, &err) == IBV_OK, "%s", err.msg);
  double e = 0;
  for (size_t m = 0; m < s.n; m++)
    for (int c = 0; c < 3; c++) e = fmax(e, fabs(ibv_ib_positions(ib)[3 * m + c] - X0[3 * m + c] - 4e-3 * U[c]));
  ck_assert_double_le(e, 1e-13);
  ck_assert_int_eq(ibv_ib_steps(ib), 7);
  free(X0);
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
}
END_TEST

START_TEST(test_guard) {
  const int per[3] = {0, 0, 1};
  ibv_fluid *fl = make_fluid(16, per);
  ibv_structure s;
  /* an ellipse-like start: zero rest length, enormous stiffness */
  ck_assert_int_eq(ibv_shape_rings(&s, 0.5, 0.5, 0.3, 40, 2, 0.0, 0.125, 1e7, 0.0, NULL), IBV_OK);
  ibv_kernel k;
  ibv_kernel_from_name("IB_4", &k, NULL);
  ibv_ib *ib;
  ibv_err err;
  ck_assert_int_eq(ibv_ib_create(&ib, fl, &s, &k, &err), IBV_OK);
  int st = IBV_OK;
  long t;
  double *Xn = malloc(3 * s.n * sizeof(double)); /* X^n before each step */
  for (t = 0; t < 50 && st == IBV_OK; t++) {
    memcpy(Xn, ibv_ib_positions(ib), 3 * s.n * sizeof(double));
    st = ibv_ib_step(ib, 1e-2, NULL, &err);
  }
  ck_assert_int_eq(st, IBV_EBLOWUP);
  ck_assert_msg(strstr(err.msg, "step") && strstr(err.msg, "max |u|") && strstr(err.msg, "marker"), "%s", err.msg);
  /* the failed step left the positions at X^n, bit for bit */
  ck_assert_int_eq(memcmp(Xn, ibv_ib_positions(ib), 3 * s.n * sizeof(double)), 0);
  free(Xn);
  ck_assert_int_eq(ibv_ib_step(ib, -1.0, NULL, &err), IBV_EINPUT);
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
}
END_TEST

/* The step with the stencil workspace and with the one-shot operators
 * (ibv_ib_set_oneshot) gives bitwise the same positions: the same weights
 * and the same order of every sum. A stretched ring next to the x walls. */
START_TEST(test_oneshot_same) {
  const int per[3] = {0, 0, 1};
  ibv_structure s;
  ck_assert_int_eq(ibv_shape_rings(&s, 0.5, 0.5, 0.42, 60, 2, 0.0, 0.125, 50.0, 0.0, NULL), IBV_OK);
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  double *Xa = malloc(3 * s.n * sizeof(double));
  for (int oneshot = 0; oneshot < 2; oneshot++) {
    ibv_fluid *fl = make_fluid(16, per);
    ibv_ib *ib;
    ibv_err err;
    ck_assert_int_eq(ibv_ib_create(&ib, fl, &s, &k, &err), IBV_OK);
    ibv_ib_set_oneshot(ib, oneshot);
    const double body[3] = {0, 0, 5.0};
    for (int t = 0; t < 5; t++) ck_assert_msg(ibv_ib_step(ib, 1e-3, body, &err) == IBV_OK, "%s", err.msg);
    if (!oneshot)
      memcpy(Xa, ibv_ib_positions(ib), 3 * s.n * sizeof(double));
    else
      ck_assert(memcmp(Xa, ibv_ib_positions(ib), 3 * s.n * sizeof(double)) == 0);
    ibv_ib_times tm;
    ibv_ib_get_times(ib, &tm);
    ck_assert_int_eq(tm.steps, 5);
    ibv_ib_free(ib);
    ibv_fluid_free(fl);
  }
  free(Xa);
  ibv_structure_free(&s);
}
END_TEST

static Suite *ibstep_suite(void) {
  Suite *s = suite_create("ibstep");
  TCase *tc = tcase_create("ibstep");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_shapes);
  tcase_add_test(tc, test_rest_and_advection);
  tcase_add_test(tc, test_guard);
  tcase_add_test(tc, test_oneshot_same);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(ibstep_suite)
