/* test_checkpoint.c -- checkpoint and restart of an FSI run (cardio/checkpoint.h).
 *
 * The property: a run of 2n steps and a run of n steps, checkpointed, read back into a
 * new simulation and continued for n steps, agree bit for bit, in every step's report
 * (the _bc.dat row), the marker positions and every fluid field. A run that starts
 * again from a checkpoint at step 0 does the midpoint start like a fresh one. Also: an
 * interrupted write (a truncated <path>.tmp beside the checkpoint) or a failed one leaves
 * the previous checkpoint readable; corrupt, foreign and mismatched files are refused
 * with a message naming what is wrong. The structure is a small pre-stretched sphere on an
 * 8 x 8 x 16 or 24 x 24 x 48 box (seconds); the command-line level, across processes and with the
 * valve, is tests/cli_restart.sh. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cardio/checkpoint.h"
#include "check_main.h"
#include "fluid/fluid.h"
#include "ib/shapes.h"

static void path_in_tmp(char *buf, size_t n, const char *name) {
  mkdir(ibv_test_tmpdir(), 0777);
  snprintf(buf, n, "%s/%s", ibv_test_tmpdir(), name);
}

static void params(ibv_fsi_params *p) {
  ibv_fsi_params_default(p);
  p->nx = 8;
  p->dt = 2e-4;
  p->threads = 1;
  p->fft_estimate = 1;
}

static void sphere(ibv_structure *s) {
  ibv_err err;
  const double c[3] = {0.1, -0.05, 0.3};
  ck_assert_int_eq(ibv_shape_icosphere(s, c, 1.0, 1, 2e3, 0.3, NULL, NULL, &err), IBV_OK);
}

static ibv_checkpoint_run run_info(void) {
  ibv_checkpoint_run r;
  memset(&r, 0, sizeof r);
  strcpy(r.structure, "sphere");
  strcpy(r.output, "test");
  r.t_end = 1;
  r.output_interval = r.checkpoint_interval = 0.01;
  return r;
}

/* n steps, recording each step's report */
static void steps(ibv_fsi *f, int n, ibv_fsi_state *rec) {
  ibv_err err;
  for (int q = 0; q < n; q++) {
    ck_assert_msg(ibv_fsi_step(f, &err) == IBV_OK, "%s", err.msg);
    ibv_fsi_state_get(f, &rec[q]);
  }
}

static void same_state(ibv_fsi *a, ibv_fsi *b, const ibv_structure *s) {
  ibv_fluid *fa = ibv_fsi_fluid(a), *fb = ibv_fsi_fluid(b);
  const ibv_grid *g = ibv_fluid_grid(fa);
  for (int c = 0; c < 3; c++) {
    size_t m = ibv_grid_size(g, c) * sizeof(double);
    ck_assert_msg(memcmp(ibv_fluid_velocity(fa, c), ibv_fluid_velocity(fb, c), m) == 0, "velocity %d differs", c);
    ck_assert_msg(memcmp(ibv_fluid_history(fa, c), ibv_fluid_history(fb, c), m) == 0, "history %d differs", c);
  }
  ck_assert(memcmp(ibv_fluid_pressure(fa), ibv_fluid_pressure(fb), ibv_grid_size(g, IBV_CELL) * sizeof(double)) == 0);
  if (s) ck_assert(memcmp(ibv_fsi_positions(a), ibv_fsi_positions(b), 3 * s->n * sizeof(double)) == 0);
  ck_assert(ibv_fluid_time(fa) == ibv_fluid_time(fb));
}

/* Restart from path: read, check, import wisdom, create, restore. */
static ibv_fsi *restart(const char *path, const ibv_structure *s) {
  ibv_checkpoint ck;
  ibv_err err;
  ck_assert_msg(ibv_checkpoint_read(path, &ck, &err) == IBV_OK, "%s", err.msg);
  ck_assert_msg(ibv_checkpoint_check(&ck, &ck.p, s, &err) == IBV_OK, "%s", err.msg);
  ck_assert_int_eq(ibv_checkpoint_import_wisdom(&ck, &err), IBV_OK);
  ibv_fsi *f;
  ck_assert_msg(ibv_fsi_create(&f, &ck.p, s, &err) == IBV_OK, "%s", err.msg);
  ck_assert_msg(ibv_checkpoint_restore(path, &ck, f, &err) == IBV_OK, "%s", err.msg);
  ck_assert_str_eq(ck.run.structure, "sphere");
  ck_assert(ck.run.t_end == 1);
  ibv_checkpoint_free(&ck);
  return f;
}

/* 2n steps against n + checkpoint + restart + n, with a structure and without; n = 0 too. */
static void split_run(int with_structure, int n, int nx) {
  ibv_fsi_params p;
  params(&p);
  p.nx = nx;
  ibv_structure s;
  memset(&s, 0, sizeof s);
  if (with_structure) sphere(&s);
  const ibv_structure *sp = with_structure ? &s : NULL;
  ibv_err err;
  ibv_fsi *a, *b;
  ck_assert_int_eq(ibv_fsi_create(&a, &p, sp, &err), IBV_OK);
  ck_assert_int_eq(ibv_fsi_create(&b, &p, sp, &err), IBV_OK);
  ibv_fsi_state ra[128], rb[128];
  steps(a, 2 * n + 2, ra);
  steps(b, n, rb);
  char path[512];
  path_in_tmp(path, sizeof path, "ckpt_split.h5");
  ibv_checkpoint_run r = run_info();
  ck_assert_msg(ibv_checkpoint_write(path, b, &r, &err) == IBV_OK, "%s", err.msg);
  ibv_fsi_free(b);
  ibv_fsi *c = restart(path, sp);
  steps(c, n + 2, rb + n);
  ck_assert(memcmp(ra, rb, (size_t)(2 * n + 2) * sizeof ra[0]) == 0);
  same_state(a, c, sp);
  ibv_fsi_free(a);
  ibv_fsi_free(c);
  ibv_structure_free(&s);
}

/* The markers' cell order fixes the summation order of spreading, so it is part of the
 * state: a run whose order was changed (here reversed, as a re-sort every IBV_IB_RESORT
 * steps would change it) continues bitwise only if the restart restores that order. */
START_TEST(test_order_restored) {
  ibv_fsi_params p;
  params(&p);
  ibv_structure s;
  sphere(&s);
  ibv_err err;
  ibv_fsi *a, *b;
  ck_assert_int_eq(ibv_fsi_create(&a, &p, &s, &err), IBV_OK);
  ck_assert_int_eq(ibv_fsi_create(&b, &p, &s, &err), IBV_OK);
  size_t *rev = malloc(s.n * sizeof *rev), bad[3] = {0, 0, 1};
  for (size_t m = 0; m < s.n; m++) rev[m] = ibv_ib_order(ibv_fsi_ib(a))[s.n - 1 - m];
  ibv_fsi_state ra[16], rb[16];
  steps(a, 3, ra);
  steps(b, 3, rb);
  ck_assert_int_eq(ibv_ib_set_order(ibv_fsi_ib(a), rev, &err), IBV_OK);
  ck_assert_int_eq(ibv_ib_set_order(ibv_fsi_ib(b), rev, &err), IBV_OK);
  ck_assert_int_eq(ibv_ib_set_order(ibv_fsi_ib(b), bad, &err), IBV_EINPUT); /* not a permutation */
  steps(a, 5, ra + 3);
  char path[512];
  path_in_tmp(path, sizeof path, "ckpt_order.h5");
  ibv_checkpoint_run r = run_info();
  ck_assert_msg(ibv_checkpoint_write(path, b, &r, &err) == IBV_OK, "%s", err.msg);
  ibv_fsi_free(b);
  ibv_fsi *c = restart(path, &s);
  ck_assert(memcmp(ibv_ib_order(ibv_fsi_ib(c)), rev, s.n * sizeof *rev) == 0);
  steps(c, 5, rb + 3);
  ck_assert(memcmp(ra, rb, 8 * sizeof ra[0]) == 0);
  same_state(a, c, &s);
  free(rev);
  ibv_fsi_free(a);
  ibv_fsi_free(c);
  ibv_structure_free(&s);
}
END_TEST

/* Restarted past the start-up clamp (0.01 s), where the straightener reads the stored flux,
 * on a grid fine enough (h = 0.1875 cm) for its 0.2 cm slab to hold a layer of faces. */
START_TEST(test_bitwise_restart) { split_run(1, 52, 24); }
END_TEST
START_TEST(test_bitwise_restart_channel) { split_run(0, 8, 8); }
END_TEST
START_TEST(test_restart_at_zero) { split_run(1, 0, 8); }
END_TEST

static long step_of(const char *path) {
  ibv_checkpoint ck;
  ibv_err err;
  ck_assert_msg(ibv_checkpoint_read(path, &ck, &err) == IBV_OK, "%s", err.msg);
  long n = ck.st.step;
  ibv_checkpoint_free(&ck);
  return n;
}

/* What a write interrupted by a kill leaves (a partial <path>.tmp), and a write that
 * fails, keep the previous checkpoint in place and readable. */
START_TEST(test_interrupted_write) {
  ibv_fsi_params p;
  params(&p);
  ibv_structure s;
  sphere(&s);
  ibv_err err;
  ibv_fsi *f;
  ck_assert_int_eq(ibv_fsi_create(&f, &p, &s, &err), IBV_OK);
  ibv_fsi_state rec[3];
  steps(f, 3, rec);
  char path[512], tmp[600];
  path_in_tmp(path, sizeof path, "ckpt_interrupt.h5");
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  remove(tmp);
  rmdir(tmp);
  ibv_checkpoint_run r = run_info();
  ck_assert_int_eq(ibv_checkpoint_write(path, f, &r, &err), IBV_OK);
  /* a kill during the next write: half of a checkpoint under the temporary name */
  FILE *in = fopen(path, "rb"), *out = fopen(tmp, "wb");
  ck_assert(in && out);
  fseek(in, 0, SEEK_END);
  long size = ftell(in);
  fseek(in, 0, SEEK_SET);
  for (long q = 0; q < size / 2; q++) fputc(fgetc(in), out);
  fclose(in);
  fclose(out);
  ck_assert_int_eq(step_of(path), 3);
  ibv_checkpoint ck;
  ck_assert_int_eq(ibv_checkpoint_read(tmp, &ck, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "corrupt or truncated"), "%s", err.msg);
  /* the next write replaces the stale temporary file */
  steps(f, 1, rec);
  ck_assert_int_eq(ibv_checkpoint_write(path, f, &r, &err), IBV_OK);
  ck_assert_int_eq(step_of(path), 4);
  struct stat sb;
  ck_assert(stat(tmp, &sb) != 0);
  /* a write that fails (the temporary name cannot be created) keeps step 4 */
  ck_assert_int_eq(mkdir(tmp, 0777), 0);
  steps(f, 1, rec);
  ck_assert_int_eq(ibv_checkpoint_write(path, f, &r, &err), IBV_EIO);
  ck_assert_int_eq(step_of(path), 4);
  rmdir(tmp);
  ibv_fsi_free(f);
  ibv_structure_free(&s);
}
END_TEST

/* Corrupt, foreign and mismatched files. */
START_TEST(test_refused) {
  char path[512], text[512], foreign[512];
  path_in_tmp(path, sizeof path, "ckpt_refused.h5");
  path_in_tmp(text, sizeof text, "ckpt_text.h5");
  path_in_tmp(foreign, sizeof foreign, "ckpt_foreign.h5");
  ibv_fsi_params p;
  params(&p);
  ibv_structure s;
  sphere(&s);
  ibv_err err;
  ibv_checkpoint ck;
  ck_assert_int_eq(ibv_checkpoint_read("/nonexistent/ck.h5", &ck, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "cannot open"), "%s", err.msg);
  FILE *t = fopen(text, "w");
  fputs("step 3\n", t);
  fclose(t);
  ck_assert_int_eq(ibv_checkpoint_read(text, &ck, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "not a readable HDF5"), "%s", err.msg);
  ck_assert_int_eq(ibv_structure_write(foreign, &s, 0, &err), IBV_OK); /* HDF5, but a structure file */
  ck_assert_int_eq(ibv_checkpoint_read(foreign, &ck, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "not an ibvalve checkpoint"), "%s", err.msg);
  ibv_fsi *f;
  ck_assert_int_eq(ibv_fsi_create(&f, &p, &s, &err), IBV_OK);
  ibv_checkpoint_run r = run_info();
  ck_assert_int_eq(ibv_checkpoint_write(path, f, &r, &err), IBV_OK);
  ibv_fsi_free(f);
  ck_assert_int_eq(ibv_checkpoint_read(path, &ck, &err), IBV_OK);
  ibv_fsi_params q = ck.p;
  q.nx = 12;
  ck_assert_int_eq(ibv_checkpoint_check(&ck, &q, &s, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "grid is 8x8x16"), "%s", err.msg);
  q = ck.p, q.dt = 1e-4;
  ck_assert_int_eq(ibv_checkpoint_check(&ck, &q, &s, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "dt"), "%s", err.msg);
  q = ck.p, strcpy(q.kernel, "IB_4");
  ck_assert_int_eq(ibv_checkpoint_check(&ck, &q, &s, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "kernel is IB_5"), "%s", err.msg);
  q = ck.p, q.threads = 2; /* threads may change */
  ck_assert_int_eq(ibv_checkpoint_check(&ck, &q, &s, &err), IBV_OK);
  ck_assert_int_eq(ibv_checkpoint_check(&ck, &ck.p, NULL, &err), IBV_EINPUT);
  s.kappa[5] *= 1.0000001; /* same markers, another structure */
  ck_assert_int_eq(ibv_checkpoint_check(&ck, &ck.p, &s, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "hash"), "%s", err.msg);
  /* a simulation of another grid is refused by restore too, before anything is set */
  q = ck.p, q.nx = 12;
  ck_assert_int_eq(ibv_fsi_create(&f, &q, &s, &err), IBV_OK);
  ck_assert_int_eq(ibv_checkpoint_restore(path, &ck, f, &err), IBV_EINPUT);
  ibv_fsi_free(f);
  ibv_checkpoint_free(&ck);
  ibv_structure_free(&s);
}
END_TEST

static Suite *checkpoint_suite(void) {
  Suite *s = suite_create("checkpoint");
  TCase *tc = tcase_create("checkpoint");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_bitwise_restart);
  tcase_add_test(tc, test_bitwise_restart_channel);
  tcase_add_test(tc, test_restart_at_zero);
  tcase_add_test(tc, test_order_restored);
  tcase_add_test(tc, test_interrupted_write);
  tcase_add_test(tc, test_refused);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(checkpoint_suite)
