/* h5io.c -- HDF5 writer and reader of the design file (see h5io.h). */
#include "valve/h5io.h"

#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int write_dataset(hid_t group, const char *name, hid_t type, int rank, const hsize_t *dims,
                         const void *data) {
  hid_t space = H5Screate_simple(rank, dims, NULL);
  if (space < 0) return -1;
  hid_t ds = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = ds < 0 ? -1 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  return st < 0 ? -1 : 0;
}

static int write_attr(hid_t obj, const char *name, hid_t type, hsize_t n, const void *data) {
  hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
  if (space < 0) return -1;
  hid_t at = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = at < 0 ? -1 : H5Awrite(at, type, data);
  if (at >= 0) H5Aclose(at);
  H5Sclose(space);
  return st < 0 ? -1 : 0;
}

/* /loaded and its attributes (layout in h5io.h). */
static int write_loaded(hid_t file, const ibv_loaded *d) {
  const ibv_leaflet *lf = &d->leaflet;
  int fail = 0;
  hid_t g = H5Gcreate2(file, "loaded", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  hsize_t dimsX[3] = {(hsize_t)lf->K, (hsize_t)lf->N, 3}, dimsD[2] = {(hsize_t)lf->K, (hsize_t)lf->N};
  double pressure = d->params.pressure_mmHg * IBV_MMHG;
  int its = d->newton.iterations;
  fail |= write_dataset(g, "X", H5T_NATIVE_DOUBLE, 3, dimsX, lf->X);
  fail |= write_dataset(g, "dirichlet", H5T_NATIVE_UCHAR, 2, dimsD, lf->dirichlet);
  fail |= write_attr(g, "N", H5T_NATIVE_INT, 1, &lf->N);
  fail |= write_attr(g, "K", H5T_NATIVE_INT, 1, &lf->K);
  fail |= write_attr(g, "pressure_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &pressure);
  fail |= write_attr(g, "free_edge_length_cm", H5T_NATIVE_DOUBLE, 1, &d->free_edge);
  fail |= write_attr(g, "height_cm", H5T_NATIVE_DOUBLE, 1, &d->height);
  fail |= write_attr(g, "newton_iterations", H5T_NATIVE_INT, 1, &its);
  fail |= write_attr(g, "residual_history", H5T_NATIVE_DOUBLE, (hsize_t)its + 1, d->newton.residual);
  H5Gclose(g);
  return fail ? -1 : 0;
}

/* Create path.tmp, let write() fill it, rename into place. */
static int write_file(const char *path, int (*write)(hid_t, const void *), const void *ctx, ibv_err *err) {
  char tmp[4096];
  if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp)
    return ibv_fail(err, IBV_EINPUT, "%s: output path too long", path);
  int fail = 0;
  H5E_BEGIN_TRY {
    hid_t file = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) {
      fail = 1;
    } else {
      fail = write(file, ctx) != 0;
      if (H5Fclose(file) < 0) fail = 1;
    }
  } H5E_END_TRY;
  if (fail) {
    remove(tmp);
    return ibv_fail(err, IBV_EIO, "%s: cannot write the HDF5 design file", tmp);
  }
  if (rename(tmp, path) != 0) {
    remove(tmp);
    return ibv_fail(err, IBV_EIO, "%s: cannot rename %s into place", path, tmp);
  }
  return IBV_OK;
}

static int write_design_only(hid_t file, const void *ctx) { return write_loaded(file, ctx); }

int ibv_h5_write_design(const char *path, const ibv_loaded *d, ibv_err *err) {
  return write_file(path, write_design_only, d, err);
}

/* /reference: per-link rest length, stiffness, rate and law, (2, K, N),
 * index 0 the circumferential link (j,k)-(j+1,k), 1 the radial link (j,k)-(j,k+1). */
static int write_reference(hid_t file, const ibv_valve *v) {
  const ibv_leaflet *ref = &v->reference;
  size_t np = (size_t)ref->N * ref->K;
  double *R = malloc(2 * np * sizeof(double)), *kappa = malloc(2 * np * sizeof(double));
  double *lambda = malloc(2 * np * sizeof(double));
  int *law = malloc(2 * np * sizeof(int));
  int fail = !R || !kappa || !lambda || !law;
  hid_t g = fail ? -1 : H5Gcreate2(file, "reference", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail = 1;
  if (!fail) {
    for (size_t i = 0; i < np; i++)
      for (int q = 0; q < 2; q++) {
        const ibv_link *l = q ? &ref->radial[i] : &ref->circ[i];
        int used = l->law == IBV_LINK_EXP || l->law == IBV_LINK_LINEAR;
        R[q * np + i] = used ? l->p2 : 0;
        kappa[q * np + i] = used ? l->p1 : 0;
        lambda[q * np + i] = used ? l->lambda : 0;
        law[q * np + i] = (int)l->law;
      }
    hsize_t dims[3] = {2, (hsize_t)ref->K, (hsize_t)ref->N}, dims2[2] = {(hsize_t)ref->K, (hsize_t)ref->N};
    fail |= write_dataset(g, "R", H5T_NATIVE_DOUBLE, 3, dims, R);
    fail |= write_dataset(g, "kappa", H5T_NATIVE_DOUBLE, 3, dims, kappa);
    fail |= write_dataset(g, "lambda", H5T_NATIVE_DOUBLE, 3, dims, lambda);
    fail |= write_dataset(g, "law", H5T_NATIVE_INT, 3, dims, law);
    fail |= write_dataset(g, "sigma_circ", H5T_NATIVE_DOUBLE, 2, dims2, v->sigma_c);
    fail |= write_dataset(g, "sigma_radial", H5T_NATIVE_DOUBLE, 2, dims2, v->sigma_r);
    fail |= write_attr(g, "strain_circ", H5T_NATIVE_DOUBLE, 1, &v->law.strain_circ);
    fail |= write_attr(g, "strain_radial", H5T_NATIVE_DOUBLE, 1, &v->law.strain_radial);
    fail |= write_attr(g, "thickness_cm", H5T_NATIVE_DOUBLE, 1, &v->law.thickness);
    fail |= write_attr(g, "free_edge_length_cm", H5T_NATIVE_DOUBLE, 1, &v->ref_free_edge);
    fail |= write_attr(g, "height_cm", H5T_NATIVE_DOUBLE, 1, &v->ref_height);
    fail |= write_attr(g, "residual_new_law_dyn", H5T_NATIVE_DOUBLE, 1, &v->residual_new_law);
    fail |= write_attr(g, "mean_tangent_modulus_circ", H5T_NATIVE_DOUBLE, 1, &v->moduli.circ_mean);
    fail |= write_attr(g, "mean_tangent_modulus_radial", H5T_NATIVE_DOUBLE, 1, &v->moduli.radial_mean);
  }
  if (g >= 0) H5Gclose(g);
  free(R); free(kappa); free(lambda); free(law);
  return fail ? -1 : 0;
}

static int write_open(hid_t file, const ibv_valve *v) {
  const ibv_leaflet *o = &v->open;
  hid_t g = H5Gcreate2(file, "open", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  hsize_t dimsX[3] = {(hsize_t)o->K, (hsize_t)o->N, 3}, dimsD[2] = {(hsize_t)o->K, (hsize_t)o->N};
  int its = v->open_newton.iterations, fail = 0;
  fail |= write_dataset(g, "X", H5T_NATIVE_DOUBLE, 3, dimsX, o->X);
  fail |= write_dataset(g, "dirichlet", H5T_NATIVE_UCHAR, 2, dimsD, o->dirichlet);
  fail |= write_attr(g, "newton_iterations", H5T_NATIVE_INT, 1, &its);
  fail |= write_attr(g, "residual_history", H5T_NATIVE_DOUBLE, (hsize_t)its + 1, v->open_newton.residual);
  H5Gclose(g);
  return fail ? -1 : 0;
}

static int write_structure(hid_t file, const ibv_valve_structure *s) {
  hid_t g = H5Gcreate2(file, "structure", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  int fail = 0, version = IBV_VALVE_STRUCTURE_LAYOUT_VERSION;
  hsize_t n3[2] = {s->n, 3}, n1 = s->n, s2[2] = {s->ns, 2}, s1 = s->ns, t1 = s->nt, t3[2] = {s->nt, 3},
          m1 = s->nmeter;
  fail |= write_attr(g, "layout_version", H5T_NATIVE_INT, 1, &version);
  fail |= write_attr(g, "lambda_circ", H5T_NATIVE_DOUBLE, 1, &s->lambda_circ);
  fail |= write_attr(g, "lambda_radial", H5T_NATIVE_DOUBLE, 1, &s->lambda_radial);
  fail |= write_attr(g, "layer_spacing_cm", H5T_NATIVE_DOUBLE, 1, &s->layer_spacing);
  fail |= write_dataset(g, "X", H5T_NATIVE_DOUBLE, 2, n3, s->X);
  fail |= write_dataset(g, "group", H5T_NATIVE_INT, 1, &n1, s->group);
  fail |= write_dataset(g, "meter", H5T_NATIVE_INT, 1, &m1, s->meter);
  hid_t sg = H5Gcreate2(g, "springs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (sg < 0) fail = 1;
  else {
    fail |= write_dataset(sg, "ends", H5T_NATIVE_INT, 2, s2, s->ends);
    fail |= write_dataset(sg, "kappa", H5T_NATIVE_DOUBLE, 1, &s1, s->kappa);
    fail |= write_dataset(sg, "rest", H5T_NATIVE_DOUBLE, 1, &s1, s->rest);
    fail |= write_dataset(sg, "law", H5T_NATIVE_INT, 1, &s1, s->law);
    fail |= write_dataset(sg, "kind", H5T_NATIVE_INT, 1, &s1, s->kind);
    H5Gclose(sg);
  }
  hid_t tg = H5Gcreate2(g, "targets", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (tg < 0) fail = 1;
  else {
    fail |= write_dataset(tg, "index", H5T_NATIVE_INT, 1, &t1, s->tindex);
    fail |= write_dataset(tg, "kappa", H5T_NATIVE_DOUBLE, 1, &t1, s->tkappa);
    fail |= write_dataset(tg, "X", H5T_NATIVE_DOUBLE, 2, t3, s->tX);
    H5Gclose(tg);
  }
  H5Gclose(g);
  return fail ? -1 : 0;
}

static int write_valve(hid_t file, const void *ctx) {
  const ibv_valve *v = ctx;
  int fail = write_loaded(file, &v->loaded);
  fail |= write_reference(file, v);
  fail |= write_open(file, v);
  if (v->with_structure) fail |= write_structure(file, &v->structure);
  return fail;
}

int ibv_h5_write_valve(const char *path, const ibv_valve *v, ibv_err *err) {
  return write_file(path, write_valve, v, err);
}

/* Read a whole dataset of the given rank into a malloc'ed buffer; dims out. */
static void *read_dataset(hid_t file, const char *name, hid_t type, size_t elem, int rank, hsize_t *dims) {
  hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  if (ds < 0) return NULL;
  hid_t space = H5Dget_space(ds);
  void *buf = NULL;
  if (space >= 0 && H5Sget_simple_extent_ndims(space) == rank) {
    H5Sget_simple_extent_dims(space, dims, NULL);
    size_t count = 1;
    for (int r = 0; r < rank; r++) count *= dims[r];
    buf = malloc(count ? count * elem : 1);
    if (buf && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) { free(buf); buf = NULL; }
  }
  if (space >= 0) H5Sclose(space);
  H5Dclose(ds);
  return buf;
}

int ibv_h5_read_structure(const char *path, ibv_valve_structure *s, ibv_err *err) {
  memset(s, 0, sizeof *s);
  int fail = 0;
  H5E_BEGIN_TRY {
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) {
      fail = 1;
    } else {
      hsize_t d[2] = {0, 0}, e[2] = {0, 0};
      s->X = read_dataset(file, "/structure/X", H5T_NATIVE_DOUBLE, sizeof(double), 2, d);
      s->n = (size_t)d[0];
      fail |= !s->X || d[1] != 3;
      s->group = read_dataset(file, "/structure/group", H5T_NATIVE_INT, sizeof(int), 1, e);
      fail |= !s->group || e[0] != s->n;
      s->ends = read_dataset(file, "/structure/springs/ends", H5T_NATIVE_INT, sizeof(int), 2, d);
      s->ns = (size_t)d[0];
      fail |= !s->ends || d[1] != 2;
      s->kappa = read_dataset(file, "/structure/springs/kappa", H5T_NATIVE_DOUBLE, sizeof(double), 1, e);
      fail |= !s->kappa || e[0] != s->ns;
      s->rest = read_dataset(file, "/structure/springs/rest", H5T_NATIVE_DOUBLE, sizeof(double), 1, e);
      fail |= !s->rest || e[0] != s->ns;
      s->law = read_dataset(file, "/structure/springs/law", H5T_NATIVE_INT, sizeof(int), 1, e);
      fail |= !s->law || e[0] != s->ns;
      s->kind = read_dataset(file, "/structure/springs/kind", H5T_NATIVE_INT, sizeof(int), 1, e);
      fail |= !s->kind || e[0] != s->ns;
      s->tindex = read_dataset(file, "/structure/targets/index", H5T_NATIVE_INT, sizeof(int), 1, e);
      s->nt = (size_t)e[0];
      fail |= !s->tindex;
      s->tkappa = read_dataset(file, "/structure/targets/kappa", H5T_NATIVE_DOUBLE, sizeof(double), 1, e);
      fail |= !s->tkappa || e[0] != s->nt;
      s->tX = read_dataset(file, "/structure/targets/X", H5T_NATIVE_DOUBLE, sizeof(double), 2, d);
      fail |= !s->tX || d[0] != s->nt || d[1] != 3;
      s->meter = read_dataset(file, "/structure/meter", H5T_NATIVE_INT, sizeof(int), 1, e);
      s->nmeter = (size_t)e[0];
      fail |= !s->meter;
      hid_t g = H5Gopen2(file, "structure", H5P_DEFAULT);
      if (g < 0) fail = 1;
      else {
        const char *names[3] = {"lambda_circ", "lambda_radial", "layer_spacing_cm"};
        double *dst[3] = {&s->lambda_circ, &s->lambda_radial, &s->layer_spacing};
        for (int q = 0; q < 3; q++) {
          hid_t at = H5Aopen(g, names[q], H5P_DEFAULT);
          if (at < 0 || H5Aread(at, H5T_NATIVE_DOUBLE, dst[q]) < 0) fail = 1;
          if (at >= 0) H5Aclose(at);
        }
        H5Gclose(g);
      }
      H5Fclose(file);
    }
  } H5E_END_TRY;
  if (fail) {
    ibv_valve_structure_free(s);
    return ibv_fail(err, IBV_EIO, "%s: cannot read /structure (layout version %d)", path,
                    IBV_VALVE_STRUCTURE_LAYOUT_VERSION);
  }
  for (size_t i = 0; i < 2 * s->ns; i++)
    if (s->ends[i] < 0 || (size_t)s->ends[i] >= s->n) {
      ibv_valve_structure_free(s);
      return ibv_fail(err, IBV_EIO, "%s: /structure/springs/ends holds an index outside 0..n-1", path);
    }
  return IBV_OK;
}

int ibv_h5_read_loaded(const char *path, int *N, int *K, double **X, ibv_err *err) {
  *X = NULL;
  int fail = 0;
  H5E_BEGIN_TRY {
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) {
      fail = 1;
    } else {
      hid_t ds = H5Dopen2(file, "/loaded/X", H5P_DEFAULT);
      hid_t space = ds < 0 ? -1 : H5Dget_space(ds);
      hsize_t dims[3] = {0, 0, 0};
      if (space < 0 || H5Sget_simple_extent_ndims(space) != 3) fail = 1;
      else H5Sget_simple_extent_dims(space, dims, NULL);
      if (!fail && dims[2] == 3) {
        *K = (int)dims[0];
        *N = (int)dims[1];
        *X = malloc(sizeof(double) * dims[0] * dims[1] * 3);
        if (!*X || H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *X) < 0) fail = 1;
      } else {
        fail = 1;
      }
      if (space >= 0) H5Sclose(space);
      if (ds >= 0) H5Dclose(ds);
      H5Fclose(file);
    }
  } H5E_END_TRY;
  if (fail) {
    free(*X);
    *X = NULL;
    return ibv_fail(err, IBV_EIO, "%s: cannot read /loaded/X (K, N, 3)", path);
  }
  return IBV_OK;
}
