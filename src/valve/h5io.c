/* h5io.c -- HDF5 writer and reader of the design file (see h5io.h). */
#include "valve/h5io.h"

#include <stdlib.h>

#include "base/h5util.h"

/* /loaded and its attributes (layout in h5io.h). */
static int write_loaded(hid_t file, const ibv_loaded *d) {
  const ibv_leaflet *lf = &d->leaflet;
  int fail = 0;
  hid_t g = H5Gcreate2(file, "loaded", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  hsize_t dimsX[3] = {(hsize_t)lf->K, (hsize_t)lf->N, 3}, dimsD[2] = {(hsize_t)lf->K, (hsize_t)lf->N};
  double pressure = d->params.pressure_mmHg * IBV_MMHG;
  int its = d->newton.iterations;
  fail |= ibv_h5_write_dataset(g, "X", H5T_NATIVE_DOUBLE, 3, dimsX, lf->X);
  fail |= ibv_h5_write_dataset(g, "dirichlet", H5T_NATIVE_UCHAR, 2, dimsD, lf->dirichlet);
  fail |= ibv_h5_write_attr(g, "N", H5T_NATIVE_INT, 1, &lf->N);
  fail |= ibv_h5_write_attr(g, "K", H5T_NATIVE_INT, 1, &lf->K);
  fail |= ibv_h5_write_attr(g, "pressure_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &pressure);
  fail |= ibv_h5_write_attr(g, "free_edge_length_cm", H5T_NATIVE_DOUBLE, 1, &d->free_edge);
  fail |= ibv_h5_write_attr(g, "height_cm", H5T_NATIVE_DOUBLE, 1, &d->height);
  fail |= ibv_h5_write_attr(g, "newton_iterations", H5T_NATIVE_INT, 1, &its);
  fail |= ibv_h5_write_attr(g, "residual_history", H5T_NATIVE_DOUBLE, (hsize_t)its + 1, d->newton.residual);
  H5Gclose(g);
  return fail ? -1 : 0;
}

static int fill_design(hid_t file, const void *ctx, ibv_err *err) {
  (void)err;
  return write_loaded(file, ctx);
}

int ibv_h5_write_design(const char *path, const ibv_loaded *d, ibv_err *err) {
  return ibv_h5_write_file(path, fill_design, d, "HDF5 design file", err);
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
    fail |= ibv_h5_write_dataset(g, "R", H5T_NATIVE_DOUBLE, 3, dims, R);
    fail |= ibv_h5_write_dataset(g, "kappa", H5T_NATIVE_DOUBLE, 3, dims, kappa);
    fail |= ibv_h5_write_dataset(g, "lambda", H5T_NATIVE_DOUBLE, 3, dims, lambda);
    fail |= ibv_h5_write_dataset(g, "law", H5T_NATIVE_INT, 3, dims, law);
    fail |= ibv_h5_write_dataset(g, "sigma_circ", H5T_NATIVE_DOUBLE, 2, dims2, v->sigma_c);
    fail |= ibv_h5_write_dataset(g, "sigma_radial", H5T_NATIVE_DOUBLE, 2, dims2, v->sigma_r);
    fail |= ibv_h5_write_attr(g, "strain_circ", H5T_NATIVE_DOUBLE, 1, &v->constitutive.strain_circ);
    fail |= ibv_h5_write_attr(g, "strain_radial", H5T_NATIVE_DOUBLE, 1, &v->constitutive.strain_radial);
    fail |= ibv_h5_write_attr(g, "thickness_cm", H5T_NATIVE_DOUBLE, 1, &v->constitutive.thickness);
    fail |= ibv_h5_write_attr(g, "free_edge_length_cm", H5T_NATIVE_DOUBLE, 1, &v->ref_free_edge);
    fail |= ibv_h5_write_attr(g, "height_cm", H5T_NATIVE_DOUBLE, 1, &v->ref_height);
    fail |= ibv_h5_write_attr(g, "residual_new_law_dyn", H5T_NATIVE_DOUBLE, 1, &v->residual_new_law);
    fail |= ibv_h5_write_attr(g, "mean_tangent_modulus_circ", H5T_NATIVE_DOUBLE, 1, &v->moduli.circ_mean);
    fail |= ibv_h5_write_attr(g, "mean_tangent_modulus_radial", H5T_NATIVE_DOUBLE, 1, &v->moduli.radial_mean);
  }
  if (g >= 0) H5Gclose(g);
  free(R);
  free(kappa);
  free(lambda);
  free(law);
  return fail ? -1 : 0;
}

static int write_open(hid_t file, const ibv_valve *v) {
  const ibv_leaflet *o = &v->open;
  hid_t g = H5Gcreate2(file, "open", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  hsize_t dimsX[3] = {(hsize_t)o->K, (hsize_t)o->N, 3}, dimsD[2] = {(hsize_t)o->K, (hsize_t)o->N};
  int its = v->open_newton.iterations, fail = 0;
  fail |= ibv_h5_write_dataset(g, "X", H5T_NATIVE_DOUBLE, 3, dimsX, o->X);
  fail |= ibv_h5_write_dataset(g, "dirichlet", H5T_NATIVE_UCHAR, 2, dimsD, o->dirichlet);
  fail |= ibv_h5_write_attr(g, "newton_iterations", H5T_NATIVE_INT, 1, &its);
  fail |= ibv_h5_write_attr(g, "residual_history", H5T_NATIVE_DOUBLE, (hsize_t)its + 1, v->open_newton.residual);
  H5Gclose(g);
  return fail ? -1 : 0;
}

/* /structure (ib/structure.h) and the valve's parts under it. */
static int write_structure(hid_t file, const ibv_structure *s, const ibv_valve_parts *vp, ibv_err *err) {
  int rc = ibv_structure_write_h5(file, s, err);
  if (rc) return rc;
  hid_t g = H5Gopen2(file, "structure", H5P_DEFAULT);
  if (g < 0) return -1;
  int fail = 0;
  hsize_t n1 = vp->n, s1 = vp->ns, m1 = vp->nmeter;
  fail |= ibv_h5_write_attr(g, "layer_spacing_cm", H5T_NATIVE_DOUBLE, 1, &vp->layer_spacing);
  fail |= ibv_h5_write_dataset(g, "group", H5T_NATIVE_INT, 1, &n1, vp->group);
  fail |= ibv_h5_write_dataset(g, "meter", H5T_NATIVE_INT, 1, &m1, vp->meter);
  hid_t sg = H5Gopen2(g, "springs", H5P_DEFAULT);
  if (sg < 0)
    fail = 1;
  else {
    fail |= ibv_h5_write_dataset(sg, "kind", H5T_NATIVE_INT, 1, &s1, vp->kind);
    H5Gclose(sg);
  }
  H5Gclose(g);
  return fail ? -1 : 0;
}

static int fill_valve(hid_t file, const void *ctx, ibv_err *err) {
  const ibv_valve *v = ctx;
  if (v->with_structure && (v->parts.n != v->structure.n || v->parts.ns != v->structure.ns))
    return ibv_fail(err, IBV_EINPUT, "design file: the valve's parts do not match its structure");
  int fail = write_loaded(file, &v->loaded);
  fail |= write_reference(file, v);
  fail |= write_open(file, v);
  if (fail) return -1;
  return v->with_structure ? write_structure(file, &v->structure, &v->parts, err) : 0;
}

int ibv_h5_write_valve(const char *path, const ibv_valve *v, ibv_err *err) {
  return ibv_h5_write_file(path, fill_valve, v, "HDF5 design file", err);
}

int ibv_h5_read_loaded(const char *path, int *N, int *K, double **X, ibv_err *err) {
  *X = NULL;
  hsize_t dims[3] = {0, 0, 0};
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file >= 0) {
    *X = ibv_h5_read_dataset(file, "/loaded/X", H5T_NATIVE_DOUBLE, sizeof(double), 3, dims);
    H5Fclose(file);
  }
  ibv_h5_quiet_end(&q);
  if (!*X || dims[2] != 3 || dims[0] > 0x7fffffff || dims[1] > 0x7fffffff) {
    free(*X);
    *X = NULL;
    return ibv_fail(err, IBV_EIO, "%s: cannot read /loaded/X (K, N, 3)", path);
  }
  *K = (int)dims[0];
  *N = (int)dims[1];
  return IBV_OK;
}
