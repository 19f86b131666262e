/* test_structure.c -- the structure HDF5 layout (structure.h): write, read back, compare;
 * refuse broken files and bad records. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <hdf5.h>

#include "check_main.h"
#include "ib/structure.h"

static void path_in_tmp(char *buf, size_t n, const char *name) {
  mkdir(ibv_test_tmpdir(), 0777);
  snprintf(buf, n, "%s/%s", ibv_test_tmpdir(), name);
}

static void make_small(ibv_structure *s) {
  ck_assert_int_eq(ibv_structure_alloc(s, 5, 4, 2, NULL), IBV_OK);
  for (int i = 0; i < 15; i++) s->X[i] = 0.1 * i - 0.3;
  int ends[8] = {0, 1, 1, 2, 2, 3, 3, 4}, law[4] = {0, 2, 3, 0};
  for (int e = 0; e < 4; e++) {
    s->ends[2 * e] = ends[2 * e];
    s->ends[2 * e + 1] = ends[2 * e + 1];
    s->law[e] = law[e];
    s->kappa[e] = 1.5 + e;
    s->rest[e] = 0.17 + 0.01 * e;
  }
  s->tindex[0] = 0;
  s->tindex[1] = 4;
  s->tkappa[0] = 58229.5;
  s->tkappa[1] = 7.1175e5;
  for (int i = 0; i < 6; i++) s->tX[i] = 1.0 / (i + 1.0);
}

START_TEST(test_round_trip) {
  char path[512];
  path_in_tmp(path, sizeof path, "structure_roundtrip.h5");
  ibv_structure a, b;
  make_small(&a);
  a.lambda_circ = 2 * IBV_LAMBDA_CIRC; /* a double-rate variant keeps its rates */
  a.lambda_radial = 0.5 * IBV_LAMBDA_RADIAL;
  ibv_err err;
  ck_assert_int_eq(ibv_structure_write(path, &a, 0, &err), IBV_OK);
  ck_assert_int_eq(ibv_structure_read(path, &b, &err), IBV_OK);
  ck_assert_double_eq(b.lambda_circ, a.lambda_circ);
  ck_assert_double_eq(b.lambda_radial, a.lambda_radial);
  ck_assert_uint_eq(b.n, a.n);
  ck_assert_uint_eq(b.ns, a.ns);
  ck_assert_uint_eq(b.nt, a.nt);
  ck_assert(memcmp(a.X, b.X, 3 * a.n * sizeof(double)) == 0);
  ck_assert(memcmp(a.ends, b.ends, 2 * a.ns * sizeof(int)) == 0);
  ck_assert(memcmp(a.law, b.law, a.ns * sizeof(int)) == 0);
  ck_assert(memcmp(a.kappa, b.kappa, a.ns * sizeof(double)) == 0);
  ck_assert(memcmp(a.rest, b.rest, a.ns * sizeof(double)) == 0);
  ck_assert(memcmp(a.tindex, b.tindex, a.nt * sizeof(int)) == 0);
  ck_assert(memcmp(a.tkappa, b.tkappa, a.nt * sizeof(double)) == 0);
  ck_assert(memcmp(a.tX, b.tX, 3 * a.nt * sizeof(double)) == 0);
  /* appending a second /structure is refused; appending to a file without one works */
  ck_assert_int_eq(ibv_structure_write(path, &a, 1, &err), IBV_EINPUT);
  ibv_structure_free(&b);
  char path2[512];
  path_in_tmp(path2, sizeof path2, "structure_append.h5");
  hid_t f = H5Fcreate(path2, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t g = H5Gcreate2(f, "/design", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(g);
  H5Fclose(f);
  ck_assert_int_eq(ibv_structure_write(path2, &a, 1, &err), IBV_OK);
  ck_assert_int_eq(ibv_structure_read(path2, &b, &err), IBV_OK);
  ck_assert_uint_eq(b.ns, a.ns);
  ibv_structure_free(&b);
  ibv_structure_free(&a);
}
END_TEST

START_TEST(test_refuse) {
  char path[512];
  path_in_tmp(path, sizeof path, "structure_bad.h5");
  ibv_structure a, b;
  ibv_err err;
  make_small(&a);
  a.ends[3] = 5; /* vertex out of range */
  ck_assert_int_eq(ibv_structure_write(path, &a, 0, &err), IBV_EINPUT);
  a.ends[3] = 2;
  a.law[1] = 1; /* mitral law: not supported */
  ck_assert_int_eq(ibv_structure_check(&a, &err), IBV_EINPUT);
  ck_assert(strstr(err.msg, "law") != NULL);
  a.law[1] = 2;
  a.rest[1] = 0.0; /* exponential law without a rest length */
  ck_assert_int_eq(ibv_structure_check(&a, &err), IBV_EINPUT);
  ibv_structure_free(&a);
  ck_assert_int_eq(ibv_structure_read("/nonexistent/x.h5", &b, &err), IBV_EIO);
  FILE *f = fopen(path, "w");
  fputs("not hdf5\n", f);
  fclose(f);
  ck_assert_int_eq(ibv_structure_read(path, &b, &err), IBV_EIO);
}
END_TEST

/* The linear-law valve has no exponential springs and writes the rates 0, 0: the reader takes
 * them; a rate of 0 that a spring uses, or a negative rate, is refused. */
START_TEST(test_zero_rates) {
  char path[512];
  path_in_tmp(path, sizeof path, "structure_linear.h5");
  ibv_structure a, b;
  ibv_err err;
  make_small(&a);
  a.law[1] = a.law[2] = IBV_SPRING_LINEAR;
  a.lambda_circ = a.lambda_radial = 0;
  ck_assert_int_eq(ibv_structure_write(path, &a, 0, &err), IBV_OK);
  ck_assert_int_eq(ibv_structure_read(path, &b, &err), IBV_OK);
  ck_assert(b.lambda_circ == 0 && b.lambda_radial == 0);
  ibv_structure_free(&b);
  a.law[2] = IBV_SPRING_EXP_RADIAL; /* a radial spring with lambda_radial = 0 */
  ck_assert_int_eq(ibv_structure_check(&a, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "spring 2") && strstr(err.msg, "lambda_radial = 0"), "%s", err.msg);
  a.lambda_radial = IBV_LAMBDA_RADIAL;
  ck_assert_int_eq(ibv_structure_check(&a, &err), IBV_OK);
  a.lambda_circ = -1; /* unused but negative */
  ck_assert_int_eq(ibv_structure_check(&a, &err), IBV_EINPUT);
  ibv_structure_free(&a);
}
END_TEST

/* The hash sees every array and the rates: any one changed bit changes it. */
START_TEST(test_hash) {
  ibv_structure a;
  make_small(&a);
  uint64_t h0 = ibv_structure_hash(&a);
  ck_assert(h0 == ibv_structure_hash(&a));
  double *d[6] = {&a.X[14], &a.kappa[3], &a.rest[0], &a.tkappa[1], &a.tX[5], &a.lambda_radial};
  for (int q = 0; q < 6; q++) {
    double keep = *d[q];
    *d[q] = nextafter(keep, 1e300);
    ck_assert_msg(ibv_structure_hash(&a) != h0, "double %d", q);
    *d[q] = keep;
  }
  int *i[3] = {&a.ends[7], &a.law[3], &a.tindex[1]};
  for (int q = 0; q < 3; q++) {
    int keep = *i[q];
    *i[q] = keep == 0 ? 2 : 0;
    ck_assert_msg(ibv_structure_hash(&a) != h0, "int %d", q);
    *i[q] = keep;
  }
  ck_assert(ibv_structure_hash(&a) == h0);
  ibv_structure_free(&a);
}
END_TEST

static Suite *structure_suite(void) {
  Suite *s = suite_create("structure");
  TCase *tc = tcase_create("structure");
  tcase_add_test(tc, test_round_trip);
  tcase_add_test(tc, test_refuse);
  tcase_add_test(tc, test_zero_rates);
  tcase_add_test(tc, test_hash);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(structure_suite)
