/* test_fsi.c -- the fsi parameters are validated in one place (ibv_fsi_params_check, and
 * ibv_scene_fsi_check for a scene's run control): the defaults pass; each parameter out of
 * range is refused with IBV_EINPUT and a message that names it; ibv_fsi_create refuses the
 * same parameters before building anything. A structure that leaves the box: a marker
 * outside the walls is refused at creation (IBV_EINPUT, naming the marker and the box),
 * and a marker driven out by a huge dt is stopped by the guard at the first step
 * (IBV_EBLOWUP, naming that marker, positions kept). */
#include <math.h>
#include <string.h>

#include "cardio/fsi.h"
#include "cardio/scene.h"
#include "check_main.h"

static void expect_refused(const ibv_fsi_params *p, const char *name) {
  ibv_err err;
  err.msg[0] = 0;
  ck_assert_int_eq(ibv_fsi_params_check(p, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, name) != NULL, "message '%s' does not name %s", err.msg, name);
  ibv_fsi *f = NULL;
  ck_assert_int_eq(ibv_fsi_create(&f, p, NULL, &err), IBV_EINPUT);
  ck_assert_ptr_null(f);
  ck_assert_msg(strstr(err.msg, name) != NULL, "create: '%s' does not name %s", err.msg, name);
}

START_TEST(test_params_check) {
  ibv_fsi_params d, p;
  ibv_err err;
  ibv_fsi_params_default(&d);
  ck_assert_msg(ibv_fsi_params_check(&d, &err) == IBV_OK, "%s", err.msg);
  p = d, p.nx = 3;
  expect_refused(&p, "nx >= 4");
  p = d, p.half_width = 0;
  expect_refused(&p, "half_width");
  p = d, p.dt = 0;
  expect_refused(&p, "dt");
  p = d, p.rho = -1;
  expect_refused(&p, "rho");
  p = d, p.mu = -0.1;
  expect_refused(&p, "mu");
  p = d, strcpy(p.kernel, "IB_9");
  expect_refused(&p, "kernel");
  p = d, p.straightener = 2;
  expect_refused(&p, "straightener");
  p = d, p.meter_radius = 0;
  expect_refused(&p, "meter_radius");
  p = d, p.meter_z = 5.5; /* the default box is [-4, 5] in z */
  expect_refused(&p, "meter_z");
  p = d, p.meter_z = 5.0;
  ck_assert_int_eq(ibv_fsi_params_check(&p, &err), IBV_OK);
  p = d, p.threads = 0;
  expect_refused(&p, "threads");
}
END_TEST

START_TEST(test_scene_fsi_check) {
  ibv_scene sc;
  ibv_err err;
  ck_assert_int_eq(ibv_scene_read_string(&sc, "version = 1;\nfsi = { nx = 8; };\n", "s", &err), IBV_OK);
  ck_assert_int_eq(ibv_scene_fsi_check(&sc, &err), IBV_OK);
  sc.fsi_t_end = -1;
  ck_assert_int_eq(ibv_scene_fsi_check(&sc, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "t_end") != NULL, "%s", err.msg);
  sc.fsi_t_end = 0;
  sc.fsi_output_interval = 0;
  ck_assert_int_eq(ibv_scene_fsi_check(&sc, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "output_interval") != NULL, "%s", err.msg);
  /* the reader uses the same check and adds the file and line */
  ck_assert_int_eq(ibv_scene_read_string(&sc, "version = 1;\nfsi = {\n dt = -1.0; };\n", "s", &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "s:2: fsi: dt = -1, expected dt > 0") != NULL, "%s", err.msg);
}
END_TEST

/* three markers; marker 2 at (x2, 0.1, 0.3), pulled toward x = 10 cm (outside the
 * [-2.25, 2.25] walls) by a target of stiffness kt */
static void three_markers(ibv_structure *s, double x2, double kt) {
  ibv_err err;
  ck_assert_int_eq(ibv_structure_alloc(s, 3, 0, 1, &err), IBV_OK);
  const double X[9] = {-1, 0, 0, 0, 1, 0, x2, 0.1, 0.3};
  memcpy(s->X, X, sizeof X);
  s->tindex[0] = 2, s->tkappa[0] = kt;
  s->tX[0] = 10, s->tX[1] = 0.1, s->tX[2] = 0.3;
}

START_TEST(test_structure_leaves_box) {
  ibv_fsi_params p;
  ibv_fsi_params_default(&p);
  p.nx = 8, p.threads = 1, p.fft_estimate = 1;
  ibv_structure s;
  ibv_err err;
  ibv_fsi *f = NULL;
  /* outside the walls at t = 0 (and a non-finite marker): refused, nothing built */
  const double bad[2] = {3.0, NAN};
  for (int q = 0; q < 2; q++) {
    three_markers(&s, bad[q], 1e5);
    err.msg[0] = 0;
    ck_assert_int_eq(ibv_fsi_create(&f, &p, &s, &err), IBV_EINPUT);
    ck_assert_ptr_null(f);
    if (q == 0) /* ibstep.c */
      ck_assert_msg(
          strstr(err.msg, "marker 2 at (3, 0.1, 0.3)") && strstr(err.msg, "box [-2.25, 2.25] x [-2.25, 2.25]"),
          "message '%s' does not name marker 2 and the box", err.msg);
    else /* structure.c's check, first */
      ck_assert_msg(strstr(err.msg, "vertex 2 has a non-finite"), "message '%s' does not name vertex 2", err.msg);
    ibv_structure_free(&s);
  }
  /* just inside: accepted; driven out with dt = 0.05 s (2000 x the default): the
   * guard stops the first step and names the marker */
  three_markers(&s, 1.5, 1e5);
  p.dt = 0.05;
  ck_assert_msg(ibv_fsi_create(&f, &p, &s, &err) == IBV_OK, "%s", err.msg);
  err.msg[0] = 0;
  ck_assert_int_eq(ibv_fsi_step(f, &err), IBV_EBLOWUP);
  ck_assert_msg(strstr(err.msg, "step 1,") && strstr(err.msg, "marker 2 "), "guard: '%s' does not name marker 2",
                err.msg);
  ibv_fsi_state st;
  ibv_fsi_state_get(f, &st);
  ck_assert_int_eq(st.step, 0);
  const double *X = ibv_fsi_positions(f); /* kept at X^0 = the structure's own */
  ck_assert_ptr_nonnull(X);
  ck_assert_int_eq(memcmp(X, s.X, 9 * sizeof(double)), 0);
  ibv_fsi_free(f);
  ibv_structure_free(&s);
}
END_TEST

static Suite *fsi_suite(void) {
  Suite *s = suite_create("fsi");
  TCase *tc = tcase_create("params");
  tcase_add_test(tc, test_params_check);
  tcase_add_test(tc, test_scene_fsi_check);
  tcase_add_test(tc, test_structure_leaves_box);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(fsi_suite)
