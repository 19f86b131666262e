/* structure.c -- allocation, checks and the HDF5 reader and writer of structure.h.
 *
 * The HDF5 library's own error printing is switched off around every call
 * sequence here (ibv_h5_quiet_*, and restored afterwards), so that failures
 * come back only through ibv_err. */
#include "ib/structure.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void ibv_structure_free(ibv_structure *s) {
  if (!s) return;
  free(s->X);
  free(s->ends);
  free(s->kappa);
  free(s->rest);
  free(s->law);
  free(s->tindex);
  free(s->tkappa);
  free(s->tX);
  memset(s, 0, sizeof *s);
}

int ibv_structure_alloc(ibv_structure *s, size_t n, size_t ns, size_t nt, ibv_err *err) {
  memset(s, 0, sizeof *s);
  s->n = n;
  s->ns = ns;
  s->nt = nt;
  s->lambda_circ = IBV_LAMBDA_CIRC;
  s->lambda_radial = IBV_LAMBDA_RADIAL;
  /* calloc(0) may return NULL; allocate at least one element so NULL means failure */
  s->X = calloc(3 * n + 1, sizeof(double));
  s->ends = calloc(2 * ns + 1, sizeof(int));
  s->kappa = calloc(ns + 1, sizeof(double));
  s->rest = calloc(ns + 1, sizeof(double));
  s->law = calloc(ns + 1, sizeof(int));
  s->tindex = calloc(nt + 1, sizeof(int));
  s->tkappa = calloc(nt + 1, sizeof(double));
  s->tX = calloc(3 * nt + 1, sizeof(double));
  if (!s->X || !s->ends || !s->kappa || !s->rest || !s->law || !s->tindex || !s->tkappa || !s->tX) {
    ibv_structure_free(s);
    return ibv_fail(err, IBV_ENOMEM, "structure: out of memory for %zu vertices, %zu springs", n, ns);
  }
  return IBV_OK;
}

int ibv_structure_check(const ibv_structure *s, ibv_err *err) {
  if (s->n > (size_t)0x7fffffff) return ibv_fail(err, IBV_EINPUT, "structure: %zu vertices is too many", s->n);
  for (size_t i = 0; i < 3 * s->n; i++)
    if (!isfinite(s->X[i]))
      return ibv_fail(err, IBV_EINPUT, "structure: vertex %zu has a non-finite coordinate", i / 3);
  for (size_t e = 0; e < s->ns; e++) {
    int a = s->ends[2 * e], b = s->ends[2 * e + 1], law = s->law[e];
    if (a < 0 || b < 0 || (size_t)a >= s->n || (size_t)b >= s->n || a == b)
      return ibv_fail(err, IBV_EINPUT, "structure: spring %zu joins vertices %d and %d (n = %zu)", e, a, b, s->n);
    if (law != IBV_SPRING_LINEAR && law != IBV_SPRING_EXP_CIRC && law != IBV_SPRING_EXP_RADIAL)
      return ibv_fail(err, IBV_EINPUT, "structure: spring %zu has unknown law id %d (0, 2, 3)", e, law);
    if (!isfinite(s->kappa[e]) || s->kappa[e] < 0 || !isfinite(s->rest[e]) || s->rest[e] < 0)
      return ibv_fail(err, IBV_EINPUT, "structure: spring %zu has kappa %g, rest length %g", e, s->kappa[e],
                      s->rest[e]);
    if (law != IBV_SPRING_LINEAR && !(s->rest[e] > 0))
      return ibv_fail(err, IBV_EINPUT, "structure: exponential spring %zu needs a positive rest length", e);
    /* a rate of 0 is allowed while no spring uses it (the linear-law valve writes 0, 0) */
    double rate = law == IBV_SPRING_EXP_CIRC ? s->lambda_circ : s->lambda_radial;
    if (law != IBV_SPRING_LINEAR && (!(rate > 0) || !isfinite(rate)))
      return ibv_fail(err, IBV_EINPUT, "structure: spring %zu has law %d but %s = %g, expected > 0", e, law,
                      law == IBV_SPRING_EXP_CIRC ? "lambda_circ" : "lambda_radial", rate);
  }
  if (!(s->lambda_circ >= 0) || !(s->lambda_radial >= 0) || !isfinite(s->lambda_circ) || !isfinite(s->lambda_radial))
    return ibv_fail(err, IBV_EINPUT, "structure: rates lambda_circ = %g, lambda_radial = %g, expected finite and >= 0",
                    s->lambda_circ, s->lambda_radial);
  for (size_t t = 0; t < s->nt; t++) {
    int a = s->tindex[t];
    if (a < 0 || (size_t)a >= s->n)
      return ibv_fail(err, IBV_EINPUT, "structure: target %zu names vertex %d (n = %zu)", t, a, s->n);
    if (!isfinite(s->tkappa[t]) || s->tkappa[t] < 0 || !isfinite(s->tX[3 * t]) || !isfinite(s->tX[3 * t + 1]) ||
        !isfinite(s->tX[3 * t + 2]))
      return ibv_fail(err, IBV_EINPUT, "structure: target %zu has a bad stiffness or position", t);
  }
  return IBV_OK;
}

/* ---- HDF5 helpers ---- */

/* Open dataset `name` under loc, check rank and trailing dimension (cols = 0:
 * rank 1), and return its row count in *rows. */
static int ds_shape(hid_t loc, const char *name, int cols, size_t *rows, hid_t *ds, ibv_err *err) {
  *ds = H5Dopen2(loc, name, H5P_DEFAULT);
  if (*ds < 0) return ibv_fail(err, IBV_EINPUT, "structure file: dataset %s missing", name);
  hid_t sp = H5Dget_space(*ds);
  int rank = H5Sget_simple_extent_ndims(sp);
  hsize_t dims[2] = {0, 0};
  int want = cols ? 2 : 1;
  if (rank == want) H5Sget_simple_extent_dims(sp, dims, NULL);
  H5Sclose(sp);
  if (rank != want || (cols && dims[1] != (hsize_t)cols)) {
    H5Dclose(*ds);
    if (cols) return ibv_fail(err, IBV_EINPUT, "structure file: %s must have shape (rows, %d)", name, cols);
    return ibv_fail(err, IBV_EINPUT, "structure file: %s must be one-dimensional", name);
  }
  *rows = (size_t)dims[0];
  return IBV_OK;
}

static int read_doubles(hid_t loc, const char *name, int cols, size_t rows, double *out, ibv_err *err) {
  size_t r;
  hid_t ds;
  int st = ds_shape(loc, name, cols, &r, &ds, err);
  if (st) return st;
  if (r != rows) {
    H5Dclose(ds);
    return ibv_fail(err, IBV_EINPUT, "structure file: %s has %zu rows, expected %zu", name, r, rows);
  }
  herr_t h = rows ? H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) : 0;
  H5Dclose(ds);
  if (h < 0) return ibv_fail(err, IBV_EIO, "structure file: cannot read %s", name);
  return IBV_OK;
}

static int read_ints(hid_t loc, const char *name, int cols, size_t rows, int *out, ibv_err *err) {
  size_t r;
  hid_t ds;
  int st = ds_shape(loc, name, cols, &r, &ds, err);
  if (st) return st;
  size_t cnt = rows * (size_t)(cols ? cols : 1);
  long long *tmp = malloc((cnt + 1) * sizeof(long long));
  if (!tmp) {
    H5Dclose(ds);
    return ibv_fail(err, IBV_ENOMEM, "structure file: out of memory reading %s", name);
  }
  herr_t h = (r == rows && rows) ? H5Dread(ds, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, tmp) : 0;
  H5Dclose(ds);
  if (r != rows)
    st = ibv_fail(err, IBV_EINPUT, "structure file: %s has %zu rows, expected %zu", name, r, rows);
  else if (h < 0)
    st = ibv_fail(err, IBV_EIO, "structure file: cannot read %s", name);
  for (size_t i = 0; !st && i < cnt; i++) {
    if (tmp[i] < -0x7fffffffLL || tmp[i] > 0x7fffffffLL)
      st = ibv_fail(err, IBV_EINPUT, "structure file: %s entry %zu = %lld out of range", name, i, tmp[i]);
    else
      out[i] = (int)tmp[i];
  }
  free(tmp);
  return st;
}

static int rows_of(hid_t loc, const char *name, int cols, size_t *rows, ibv_err *err) {
  hid_t ds;
  int st = ds_shape(loc, name, cols, rows, &ds, err);
  if (!st) H5Dclose(ds);
  return st;
}

static int exists(hid_t loc, const char *name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

static int read_open(hid_t f, ibv_structure *s, ibv_err *err) {
  if (!exists(f, "/structure")) return ibv_fail(err, IBV_EINPUT, "structure file: group /structure missing");
  hid_t g = H5Gopen2(f, "/structure", H5P_DEFAULT);
  if (g < 0) return ibv_fail(err, IBV_EINPUT, "structure file: cannot open /structure");
  int st = IBV_OK;
  if (H5Aexists(g, "layout_version") > 0) {
    int ver = 0;
    hid_t at = H5Aopen(g, "layout_version", H5P_DEFAULT);
    if (at < 0 || ibv_h5_attr_points(at) != 1 || H5Aread(at, H5T_NATIVE_INT, &ver) < 0)
      st = ibv_fail(err, IBV_EIO, "structure file: cannot read layout_version");
    else if (ver != IBV_STRUCTURE_LAYOUT_VERSION)
      st = ibv_fail(err, IBV_EINPUT, "structure file: layout_version %d, this reader knows %d", ver,
                    IBV_STRUCTURE_LAYOUT_VERSION);
    if (at >= 0) H5Aclose(at);
  }
  size_t n = 0, ns = 0, nt = 0;
  int has_s = exists(g, "springs"), has_t = exists(g, "targets");
  if (!st) st = rows_of(g, "X", 3, &n, err);
  if (!st && has_s) st = rows_of(g, "springs/ends", 2, &ns, err);
  if (!st && has_t) st = rows_of(g, "targets/index", 0, &nt, err);
  if (!st) st = ibv_structure_alloc(s, n, ns, nt, err);
  if (!st) st = read_doubles(g, "X", 3, n, s->X, err);
  const char *rate_name[2] = {"lambda_circ", "lambda_radial"};
  double *rate[2] = {&s->lambda_circ, &s->lambda_radial};
  for (int q = 0; q < 2 && !st; q++)
    if (H5Aexists(g, rate_name[q]) > 0) {
      hid_t ra = H5Aopen(g, rate_name[q], H5P_DEFAULT);
      if (ra < 0 || ibv_h5_attr_points(ra) != 1 || H5Aread(ra, H5T_NATIVE_DOUBLE, rate[q]) < 0 || !(*rate[q] >= 0) ||
          !isfinite(*rate[q]))
        st = ibv_fail(err, IBV_EINPUT, "structure file: attribute %s must be a finite number >= 0", rate_name[q]);
      if (ra >= 0) H5Aclose(ra);
    }
  if (!st && has_s) {
    st = read_ints(g, "springs/ends", 2, ns, s->ends, err);
    if (!st) st = read_doubles(g, "springs/kappa", 0, ns, s->kappa, err);
    if (!st) st = read_doubles(g, "springs/rest", 0, ns, s->rest, err);
    if (!st) st = read_ints(g, "springs/law", 0, ns, s->law, err);
  }
  if (!st && has_t) {
    st = read_ints(g, "targets/index", 0, nt, s->tindex, err);
    if (!st) st = read_doubles(g, "targets/kappa", 0, nt, s->tkappa, err);
    if (!st) st = read_doubles(g, "targets/X", 3, nt, s->tX, err);
  }
  H5Gclose(g);
  return st;
}

int ibv_structure_read(const char *path, ibv_structure *s, ibv_err *err) {
  memset(s, 0, sizeof *s);
  if (!path) return ibv_fail(err, IBV_EINPUT, "structure file: no path");
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  int st;
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    st = ibv_fail(err, IBV_EIO, "structure file %s: cannot open as HDF5", path);
  else {
    st = read_open(f, s, err);
    H5Fclose(f);
  }
  ibv_h5_quiet_end(&q);
  if (!st) st = ibv_structure_check(s, err);
  if (st) ibv_structure_free(s);
  return st;
}

static int write_ds(hid_t loc, const char *name, hid_t type, size_t rows, int cols, const void *data, ibv_err *err) {
  hsize_t dims[2] = {(hsize_t)rows, (hsize_t)cols};
  if (ibv_h5_write_dataset(loc, name, type, cols ? 2 : 1, dims, data))
    return ibv_fail(err, IBV_EIO, "structure file: cannot write %s", name);
  return IBV_OK;
}

static int write_open(hid_t f, const ibv_structure *s, ibv_err *err) {
  if (exists(f, "/structure")) return ibv_fail(err, IBV_EINPUT, "structure file: /structure already present");
  hid_t g = H5Gcreate2(f, "/structure", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return ibv_fail(err, IBV_EIO, "structure file: cannot create /structure");
  int st = IBV_OK, ver = IBV_STRUCTURE_LAYOUT_VERSION;
  if (ibv_h5_write_attr(g, "layout_version", H5T_NATIVE_INT, 1, &ver))
    st = ibv_fail(err, IBV_EIO, "structure file: cannot write layout_version");
  const char *rate_name[2] = {"lambda_circ", "lambda_radial"};
  const double rate[2] = {s->lambda_circ, s->lambda_radial};
  for (int q = 0; q < 2 && !st; q++)
    if (ibv_h5_write_attr(g, rate_name[q], H5T_NATIVE_DOUBLE, 1, &rate[q]))
      st = ibv_fail(err, IBV_EIO, "structure file: cannot write %s", rate_name[q]);
  hid_t gs = -1, gt = -1;
  if (!st) st = write_ds(g, "X", H5T_NATIVE_DOUBLE, s->n, 3, s->X, err);
  if (!st && (gs = H5Gcreate2(g, "springs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0)
    st = ibv_fail(err, IBV_EIO, "structure file: cannot create springs");
  if (!st) st = write_ds(gs, "ends", H5T_NATIVE_INT, s->ns, 2, s->ends, err);
  if (!st) st = write_ds(gs, "kappa", H5T_NATIVE_DOUBLE, s->ns, 0, s->kappa, err);
  if (!st) st = write_ds(gs, "rest", H5T_NATIVE_DOUBLE, s->ns, 0, s->rest, err);
  if (!st) st = write_ds(gs, "law", H5T_NATIVE_INT, s->ns, 0, s->law, err);
  if (!st && (gt = H5Gcreate2(g, "targets", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0)
    st = ibv_fail(err, IBV_EIO, "structure file: cannot create targets");
  if (!st) st = write_ds(gt, "index", H5T_NATIVE_INT, s->nt, 0, s->tindex, err);
  if (!st) st = write_ds(gt, "kappa", H5T_NATIVE_DOUBLE, s->nt, 0, s->tkappa, err);
  if (!st) st = write_ds(gt, "X", H5T_NATIVE_DOUBLE, s->nt, 3, s->tX, err);
  if (gs >= 0) H5Gclose(gs);
  if (gt >= 0) H5Gclose(gt);
  H5Gclose(g);
  return st;
}

int ibv_structure_write_h5(hid_t file, const ibv_structure *s, ibv_err *err) {
  int st = ibv_structure_check(s, err);
  if (st) return st;
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  st = write_open(file, s, err);
  ibv_h5_quiet_end(&q);
  return st;
}

int ibv_structure_write(const char *path, const ibv_structure *s, int append, ibv_err *err) {
  if (!path) return ibv_fail(err, IBV_EINPUT, "structure file: no path");
  int st = ibv_structure_check(s, err);
  if (st) return st;
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t f =
      append ? H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT) : H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0)
    st = ibv_fail(err, IBV_EIO, "structure file %s: cannot %s", path, append ? "open for appending" : "create");
  else {
    st = write_open(f, s, err);
    if (H5Fclose(f) < 0 && !st) st = ibv_fail(err, IBV_EIO, "structure file %s: close failed", path);
  }
  ibv_h5_quiet_end(&q);
  return st;
}

/* FNV-1a, 64 bits, over little-endian bytes. */
static uint64_t fnv_bytes(uint64_t h, const unsigned char *b, size_t n) {
  for (size_t i = 0; i < n; i++) {
    h ^= b[i];
    h *= 1099511628211ULL;
  }
  return h;
}

static uint64_t fnv_u64(uint64_t h, uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; i++) b[i] = (unsigned char)(v >> (8 * i));
  return fnv_bytes(h, b, 8);
}

static uint64_t fnv_doubles(uint64_t h, const double *x, size_t n) {
  for (size_t i = 0; i < n; i++) {
    uint64_t v;
    memcpy(&v, &x[i], sizeof v);
    h = fnv_u64(h, v);
  }
  return h;
}

static uint64_t fnv_ints(uint64_t h, const int *x, size_t n) {
  for (size_t i = 0; i < n; i++) h = fnv_u64(h, (uint64_t)(int64_t)x[i]);
  return h;
}

uint64_t ibv_structure_hash(const ibv_structure *s) {
  uint64_t h = 14695981039346656037ULL;
  h = fnv_u64(h, IBV_STRUCTURE_LAYOUT_VERSION);
  h = fnv_u64(h, s->n);
  h = fnv_u64(h, s->ns);
  h = fnv_u64(h, s->nt);
  h = fnv_doubles(h, s->X, 3 * s->n);
  h = fnv_ints(h, s->ends, 2 * s->ns);
  h = fnv_doubles(h, s->kappa, s->ns);
  h = fnv_doubles(h, s->rest, s->ns);
  h = fnv_ints(h, s->law, s->ns);
  h = fnv_ints(h, s->tindex, s->nt);
  h = fnv_doubles(h, s->tkappa, s->nt);
  h = fnv_doubles(h, s->tX, 3 * s->nt);
  double rates[2] = {s->lambda_circ, s->lambda_radial};
  return fnv_doubles(h, rates, 2);
}
