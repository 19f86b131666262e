/* test_harness.c -- the verification harness cannot pass what it should fail.
 *
 * verify/harness.c (compiled in here) and verify/run_verify.sh are the judges
 * of `make verify`; these tests feed them the cases that once slipped through:
 *   - a NaN error: fmax(e, NAN) is e, so a running max-norm counted a NaN as
 *     zero; vh_max propagates it, and vh_check records any non-finite value
 *     as FAIL, even when the caller's verdict or an INFO bound says otherwise;
 *   - a program that records no check (exit 0, nothing asserted);
 *   - a program that runs past the per-program time limit;
 * and one honest program, which must pass. The fake programs are shell
 * scripts under $IBV_TMP that append summary lines as vh_check would. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../verify/harness.c"
#include "check_main.h"

/* A fresh results directory, its path written to dir (nd bytes); returns dir.
 * Each test keeps its own dir and hands it to the helpers below. */
static const char *fresh(const char *name, char *dir, size_t nd) {
  snprintf(dir, nd, "%s/harness_%s", ibv_test_tmpdir(), name);
  mkdir(ibv_test_tmpdir(), 0777);
  char cmd[1100];
  snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
  ck_assert_int_eq(system(cmd), 0);
  setenv("IBV_RESULTS", dir, 1);
  return dir;
}

/* Count the lines of dir/summary.tsv with this status. */
static int count_status(const char *dir, const char *status) {
  char path[600], line[1024], pat[32];
  snprintf(path, sizeof path, "%s/summary.tsv", dir);
  snprintf(pat, sizeof pat, "\t%s\t", status);
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  int n = 0;
  while (fgets(line, sizeof line, f))
    if (strstr(line, pat)) n++;
  fclose(f);
  return n;
}

START_TEST(max_propagates_nan) {
  ck_assert(isnan(vh_max(1.0, NAN)));
  ck_assert(isnan(vh_max(NAN, 1.0)));
  ck_assert(isnan(vh_min(1.0, NAN)));
  ck_assert(isnan(vh_min(NAN, 1.0)));
  ck_assert(vh_max(1.0, 2.0) == 2.0 && vh_min(1.0, 2.0) == 1.0);
  double e = 0, a[4] = {1e-3, NAN, 2e-3, 0};
  for (int i = 0; i < 4; i++) e = vh_max(e, a[i]);
  ck_assert(isnan(e));
}
END_TEST

START_TEST(check_fails_non_finite) {
  char dir[512];
  fresh("nan", dir, sizeof dir);
  ck_assert_int_eq(vh_check("t", "nan, caller says pass", NAN, "<= 1", 1, 0), 0);
  ck_assert_int_eq(vh_check("t", "inf, caller says pass", INFINITY, "<= 1", 1, 0), 0);
  ck_assert_int_eq(vh_check("t", "nan, info", NAN, "reported", 1, 0), 0);
  ck_assert_int_eq(vh_check("t", "finite pass", 0.5, "<= 1", 0.5 <= 1, 0), 1);
  ck_assert_int_eq(vh_check("t", "finite info", 0.5, "reported", 1, 0), 1);
  ck_assert_int_eq(count_status(dir, "FAIL"), 3);
  ck_assert_int_eq(count_status(dir, "PASS"), 1);
  ck_assert_int_eq(count_status(dir, "INFO"), 1);
}
END_TEST

/* Write an executable shell script `name` in dir with the body; returns its path. */
static void script(const char *dir, const char *name, const char *body, char *path, size_t np) {
  snprintf(path, np, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  ck_assert_ptr_nonnull(f);
  fprintf(f, "#!/bin/sh\n%s\n", body);
  fclose(f);
  chmod(path, 0755);
}

/* Run run_verify.sh on one program with a 2-second limit, its output in dir; returns its exit status. */
static int run_suite(const char *dir, const char *prog) {
  char cmd[1400];
  snprintf(cmd, sizeof cmd, "IBV_TIME_LIMIT=2 SCALE=ci sh verify/run_verify.sh '%s' > '%s/out.txt' 2>&1", prog, dir);
  int st = system(cmd);
  return st;
}

static const char *pass_line = "printf 'c\\tq\\t1\\t<= 2\\tPASS\\t0\\n' >> \"$IBV_RESULTS/summary.tsv\"";

START_TEST(suite_passes_honest_program) {
  char dir[512];
  fresh("honest", dir, sizeof dir);
  char p[700];
  script(dir, "honest", pass_line, p, sizeof p);
  ck_assert_int_eq(run_suite(dir, p), 0);
}
END_TEST

START_TEST(suite_fails_program_without_checks) {
  char dir[512];
  fresh("silent", dir, sizeof dir);
  char p[700];
  script(dir, "silent", "echo 'I verified everything'; exit 0", p, sizeof p);
  ck_assert_int_ne(run_suite(dir, p), 0);
  ck_assert_int_eq(count_status(dir, "FAIL"), 1);
  /* INFO lines alone assert nothing either */
  fresh("infoonly", dir, sizeof dir);
  script(dir, "infoonly", "printf 'c\\tq\\t1\\treported\\tINFO\\t0\\n' >> \"$IBV_RESULTS/summary.tsv\"", p, sizeof p);
  ck_assert_int_ne(run_suite(dir, p), 0);
}
END_TEST

START_TEST(suite_fails_program_past_limit) {
  char dir[512];
  fresh("slow", dir, sizeof dir);
  char p[700], body[400];
  snprintf(body, sizeof body, "%s\nexec sleep 30", pass_line);
  script(dir, "slow", body, p, sizeof p);
  ck_assert_int_ne(run_suite(dir, p), 0);
  ck_assert_int_eq(count_status(dir, "FAIL"), 1);
}
END_TEST

static Suite *harness_suite(void) {
  Suite *s = suite_create("harness");
  TCase *tc = tcase_create("harness");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, max_propagates_nan);
  tcase_add_test(tc, check_fails_non_finite);
  tcase_add_test(tc, suite_passes_honest_program);
  tcase_add_test(tc, suite_fails_program_without_checks);
  tcase_add_test(tc, suite_fails_program_past_limit);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(harness_suite)
