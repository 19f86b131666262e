/* test_h5util.c -- the shared HDF5 helpers (base/h5util.h): a complete file
 * appears under its name only when its fill succeeded, the temporary file
 * never stays behind, datasets and attributes read back as written, and the
 * caller's HDF5 error printing is restored after a quiet section. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/h5util.h"
#include "check_main.h"

static void path_in_tmp(char *buf, size_t n, const char *name) {
  mkdir(ibv_test_tmpdir(), 0777);
  snprintf(buf, n, "%s/%s", ibv_test_tmpdir(), name);
}

static int exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

static int fill_good(hid_t file, const void *ctx, ibv_err *err) {
  (void)err;
  const int *v = ctx;
  hsize_t dims[2] = {2, 3}, none[1] = {0};
  double x = 2.5, h[3] = {1, 2, 3};
  int fail = ibv_h5_write_dataset(file, "v", H5T_NATIVE_INT, 2, dims, v);
  fail |= ibv_h5_write_dataset(file, "empty", H5T_NATIVE_DOUBLE, 1, none, NULL);
  fail |= ibv_h5_write_attr(file, "x", H5T_NATIVE_DOUBLE, 1, &x);
  fail |= ibv_h5_write_attr(file, "h", H5T_NATIVE_DOUBLE, 3, h);
  return fail ? -1 : 0;
}

static int fill_hdf5_failure(hid_t file, const void *ctx, ibv_err *err) {
  (void)ctx;
  (void)err;
  hsize_t dims[1] = {1};
  int one = 1;
  /* the second dataset of the same name fails inside HDF5 */
  int fail = ibv_h5_write_dataset(file, "d", H5T_NATIVE_INT, 1, dims, &one);
  fail |= ibv_h5_write_dataset(file, "d", H5T_NATIVE_INT, 1, dims, &one);
  return fail ? -1 : 0;
}

static int fill_own_error(hid_t file, const void *ctx, ibv_err *err) {
  (void)file;
  (void)ctx;
  return ibv_fail(err, IBV_EINPUT, "fill refused");
}

START_TEST(write_then_rename) {
  char path[512], tmp[600];
  path_in_tmp(path, sizeof path, "h5util_good.h5");
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  remove(path);
  int v[6] = {1, -2, 3, -4, 5, 2147483647};
  ibv_err e;
  ck_assert_msg(ibv_h5_write_file(path, fill_good, v, "test file", &e) == IBV_OK, "%s", e.msg);
  ck_assert(exists(path) && !exists(tmp));
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert(f >= 0);
  hsize_t dims[2] = {0, 0};
  int *back = ibv_h5_read_dataset(f, "v", H5T_NATIVE_INT, sizeof(int), 2, dims);
  ck_assert(back != NULL);
  ck_assert(dims[0] == 2 && dims[1] == 3);
  ck_assert_mem_eq(back, v, sizeof v);
  free(back);
  double *empty = ibv_h5_read_dataset(f, "empty", H5T_NATIVE_DOUBLE, sizeof(double), 1, dims);
  ck_assert(empty != NULL && dims[0] == 0);
  free(empty);
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  ck_assert(ibv_h5_read_dataset(f, "v", H5T_NATIVE_INT, sizeof(int), 1, dims) == NULL); /* rank */
  ck_assert(ibv_h5_read_dataset(f, "nothing", H5T_NATIVE_INT, sizeof(int), 1, dims) == NULL);
  ibv_h5_quiet_end(&q);
  double x = 0, h[3] = {0, 0, 0};
  hid_t a = H5Aopen(f, "x", H5P_DEFAULT);
  ck_assert(a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, &x) >= 0 && x == 2.5);
  H5Aclose(a);
  a = H5Aopen(f, "h", H5P_DEFAULT);
  ck_assert(a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, h) >= 0 && h[2] == 3);
  H5Aclose(a);
  H5Fclose(f);
  remove(path);
}
END_TEST

START_TEST(failures_leave_nothing) {
  char path[512], tmp[600];
  path_in_tmp(path, sizeof path, "h5util_bad.h5");
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  remove(path);
  ibv_err e;
  ck_assert_int_eq(ibv_h5_write_file(path, fill_hdf5_failure, NULL, "test file", &e), IBV_EIO);
  ck_assert(strstr(e.msg, "cannot write the test file") != NULL);
  ck_assert(!exists(path) && !exists(tmp));
  ck_assert_int_eq(ibv_h5_write_file(path, fill_own_error, NULL, "test file", &e), IBV_EINPUT);
  ck_assert_str_eq(e.msg, "fill refused");
  ck_assert(!exists(path) && !exists(tmp));
  ck_assert_int_eq(ibv_h5_write_file("no/such/dir/x.h5", fill_good, NULL, "test file", &e), IBV_EIO);
  /* the caller's error printing is back after every quiet section */
  H5E_auto2_t fn;
  void *data;
  H5Eget_auto2(H5E_DEFAULT, &fn, &data);
  ck_assert(fn != NULL);
}
END_TEST

static Suite *h5util_suite(void) {
  Suite *s = suite_create("h5util");
  TCase *tc = tcase_create("files");
  tcase_add_test(tc, write_then_rename);
  tcase_add_test(tc, failures_leave_nothing);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(h5util_suite)
