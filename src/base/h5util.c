/* h5util.c -- quiet sections, write-then-rename, dataset and attribute
 * helpers of h5util.h. */
#include "base/h5util.h"

#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

void ibv_h5_quiet_begin(ibv_h5_quiet *q) {
  H5Eget_auto2(H5E_DEFAULT, &q->fn, &q->data);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

void ibv_h5_quiet_end(const ibv_h5_quiet *q) { H5Eset_auto2(H5E_DEFAULT, q->fn, q->data); }

int ibv_h5_write_file(const char *path, ibv_h5_fill fill, const void *ctx, const char *what, ibv_err *err) {
  char tmp[4096];
  if (!path) return ibv_fail(err, IBV_EINPUT, "no output path for the %s", what);
  if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp)
    return ibv_fail(err, IBV_EINPUT, "%s: output path too long", path);
  int rc = 0;
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t file = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) {
    rc = -1;
  } else {
    rc = fill(file, ctx, err);
    if (H5Fclose(file) < 0 && !rc) rc = -1;
  }
  ibv_h5_quiet_end(&q);
  if (rc) {
    remove(tmp);
    return rc > 0 ? rc : ibv_fail(err, IBV_EIO, "%s: cannot write the %s", tmp, what);
  }
  /* the data on disk before the name: a crash after the rename finds a complete file */
  int fd = open(tmp, O_RDONLY);
  if (fd < 0 || fsync(fd) != 0) {
    if (fd >= 0) close(fd);
    remove(tmp);
    return ibv_fail(err, IBV_EIO, "%s: cannot flush %s to disk", path, tmp);
  }
  close(fd);
  if (rename(tmp, path) != 0) {
    remove(tmp);
    return ibv_fail(err, IBV_EIO, "%s: cannot rename %s into place", path, tmp);
  }
  return IBV_OK;
}

/* The little-endian file type of a native memory type (a copy; close it). */
static hid_t file_type(hid_t type) {
  hid_t t = H5Tcopy(type);
  if (t >= 0 && H5Tget_class(t) != H5T_STRING && H5Tset_order(t, H5T_ORDER_LE) < 0) {
    H5Tclose(t);
    return -1;
  }
  return t;
}

int ibv_h5_write_dataset(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims, const void *data) {
  hsize_t count = 1;
  for (int r = 0; r < rank; r++) count *= dims[r];
  hid_t ft = file_type(type);
  hid_t space = ft < 0 ? -1 : H5Screate_simple(rank, dims, NULL);
  hid_t ds = space < 0 ? -1 : H5Dcreate2(loc, name, ft, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = ds < 0 ? -1 : count ? H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  if (ds >= 0) H5Dclose(ds);
  if (space >= 0) H5Sclose(space);
  if (ft >= 0) H5Tclose(ft);
  return st < 0 ? -1 : 0;
}

int ibv_h5_write_attr(hid_t obj, const char *name, hid_t type, hsize_t n, const void *data) {
  hid_t ft = file_type(type);
  hid_t space = ft < 0 ? -1 : n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
  hid_t at = space < 0 ? -1 : H5Acreate2(obj, name, ft, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = at < 0 ? -1 : H5Awrite(at, type, data);
  if (at >= 0) H5Aclose(at);
  if (space >= 0) H5Sclose(space);
  if (ft >= 0) H5Tclose(ft);
  return st < 0 ? -1 : 0;
}

void *ibv_h5_read_dataset(hid_t loc, const char *name, hid_t type, size_t elem, int rank, hsize_t *dims) {
  hid_t ds = H5Dopen2(loc, name, H5P_DEFAULT);
  if (ds < 0) return NULL;
  hid_t space = H5Dget_space(ds);
  void *buf = NULL;
  if (space >= 0 && H5Sget_simple_extent_ndims(space) == rank) {
    H5Sget_simple_extent_dims(space, dims, NULL);
    size_t count = 1;
    int fits = 1; /* count * elem must fit a size_t: a crafted file's dimensions may not */
    for (int r = 0; r < rank; r++) {
      if (dims[r] && count > SIZE_MAX / (size_t)dims[r]) fits = 0;
      count *= (size_t)dims[r];
    }
    if (elem && count > SIZE_MAX / elem) fits = 0;
    buf = fits ? malloc(count ? count * elem : 1) : NULL;
    if (buf && count && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
      free(buf);
      buf = NULL;
    }
  }
  if (space >= 0) H5Sclose(space);
  H5Dclose(ds);
  return buf;
}

long ibv_h5_attr_points(hid_t attr) {
  hid_t sp = H5Aget_space(attr);
  long n = sp >= 0 ? (long)H5Sget_simple_extent_npoints(sp) : -1;
  if (sp >= 0) H5Sclose(sp);
  return n;
}
