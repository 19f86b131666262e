/* test_fsi.c -- the fsi parameters are validated in one place (ibv_fsi_params_check, and
 * ibv_scene_fsi_check for a scene's run control): the defaults pass; each parameter out of
 * range is refused with IBV_EINPUT and a message that names it; ibv_fsi_create refuses the
 * same parameters before building anything. */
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

static Suite *fsi_suite(void) {
  Suite *s = suite_create("fsi");
  TCase *tc = tcase_create("params");
  tcase_add_test(tc, test_params_check);
  tcase_add_test(tc, test_scene_fsi_check);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(fsi_suite)
