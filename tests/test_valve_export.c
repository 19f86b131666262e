/* test_valve_export.c -- the valve structure built for the FSI solver: normals
 * of a known surface, the splitting rule, layer spacing, counts of targets
 * and springs against the formulas of paper/model.md §C8-§C15, and the HDF5 export and
 * import round trip. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5util.h"
#include "check_main.h"
#include "valve/h5io.h"
#include "valve/valve.h"
#include "valve/valve_structure.h"

static double dist(const double *a, const double *b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* On the cylinder X = (R cos th_j, R sin th_j, z_k), u counter-clockwise and
 * v upward, A x B points along e_theta x e_z = e_r: the outward normal, at
 * every point including the one-sided rows k = 0 and K-1. */
START_TEST(normals_of_a_cylinder) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = 48;
  ibv_leaflet lf;
  ibv_err e;
  ck_assert_int_eq(ibv_leaflet_create(&lf, &p, &e), IBV_OK);
  double R = 0.8;
  for (int k = 0; k < lf.K; k++)
    for (int j = 0; j < lf.N; j++) {
      double th = 2 * IBV_PI * j / lf.N, *x = lf.X + 3 * ibv_pt(&lf, j, k);
      x[0] = R * cos(th);
      x[1] = R * sin(th);
      x[2] = 0.03 * k * k; /* uneven rows */
    }
  double *n = malloc(sizeof(double) * 3 * (size_t)lf.N * lf.K);
  ibv_leaflet_normals(&lf, n);
  for (int k = 0; k < lf.K; k++)
    for (int j = 0; j < lf.N; j++) {
      double th = 2 * IBV_PI * j / lf.N, *v = n + 3 * ibv_pt(&lf, j, k);
      ck_assert_double_eq_tol(v[0], cos(th), 1e-14);
      ck_assert_double_eq_tol(v[1], sin(th), 1e-14);
      ck_assert_double_eq_tol(v[2], 0, 1e-14);
    }
  free(n);
  ibv_leaflet_free(&lf);
}
END_TEST

/* A link of length L = 3.7 ds at strain E: 3 pieces of length L/3 on the
 * segment, rest length R/3 each, so every piece keeps the strain E; a link
 * shorter than 2 ds is not split. */
START_TEST(splitting_preserves_strain) {
  double a[3] = {0.1, -0.2, 0.3}, dir[3] = {2, -1, 2}, ds = 0.02, E = 0.54;
  double L = 3.7 * ds, b[3], mid[9], R = L / (1 + E), Rs;
  for (int d = 0; d < 3; d++) b[d] = a[d] + L * dir[d] / 3;
  int n = ibv_split_link(a, b, R, ds, mid, &Rs);
  ck_assert_int_eq(n, 3);
  const double *pts[4] = {a, mid, mid + 3, b};
  for (int q = 0; q < 3; q++) {
    double l = dist(pts[q], pts[q + 1]);
    ck_assert_double_eq_tol(l, L / 3, 1e-15);
    ck_assert_double_eq_tol(l / Rs - 1, E, 1e-13);
  }
  for (int d = 0; d < 3; d++) b[d] = a[d] + 1.99 * ds * dir[d] / 3;
  ck_assert_int_eq(ibv_split_link(a, b, R, ds, mid, &Rs), 1);
  ck_assert(Rs == R);
}
END_TEST

static ibv_valve make_valve(int N) {
  ibv_valve_params p;
  ibv_valve_params_default(&p);
  p.loaded.N = N;
  ibv_valve v;
  ibv_err e;
  ck_assert_msg(ibv_valve_design(&v, &p, &e) == IBV_OK, "%s", e.msg);
  return v;
}

/* Counts from paper/model.md §C8-§C15 as formulas in N and K, layer spacing exact, every
 * leaflet spring at a strain of the open configuration. */
START_TEST(structure_counts_and_spacing) {
  ibv_valve v = make_valve(48);
  const ibv_structure *s = &v.structure;
  const ibv_valve_parts *vp = &v.parts;
  int N = v.open.N, K = v.open.K;
  double r = 1.25, ds = 2 * IBV_PI * r / N;
  ck_assert_int_eq(vp->targets_per_layer[0], N + 3 * (K - 1));
  ck_assert_int_eq(vp->targets_per_layer[1], N + 9 * (K - 1));
  ck_assert_int_eq(vp->targets_per_layer[2], N + 9 * (K - 1));
  ck_assert_int_eq(vp->leaflet_springs[0][0], N * (K - 1));
  ck_assert_int_eq(vp->leaflet_springs[0][1], (N - 3) * (K - 1));
  ck_assert_int_eq(vp->leaflet_springs[1][0], (N - 6) * (K - 1));
  ck_assert_int_eq(vp->leaflet_springs[1][1], (N - 9) * (K - 1));
  ck_assert_int_eq(vp->springs_per_kind[IBV_KIND_CROSS_LAYER], 2 * N * K);
  int rings = (int)floor((2.25 - r) / ds);
  ck_assert_uint_eq(ibv_valve_parts_count_group(vp, IBV_GROUP_POLAR), (size_t)rings * N);
  ck_assert_uint_eq(ibv_valve_parts_count_group(vp, IBV_GROUP_POLAR + 2), (size_t)rings * N);
  ck_assert_uint_eq(ibv_valve_parts_count_group(vp, IBV_GROUP_TRACER), 1024);
  ck_assert_uint_eq(vp->nmeter, (size_t)N);
  for (size_t i = 0; i < vp->nmeter; i++) {
    const double *x = s->X + 3 * vp->meter[i];
    ck_assert_double_eq_tol(hypot(x[0], x[1]), r, 1e-14);
    ck_assert(x[2] == 0);
  }
  int nth = N, nz = (int)floor((IBV_PI / 3) * r / ds);
  ck_assert_uint_eq(ibv_valve_parts_count_group(vp, IBV_GROUP_CYLINDER), (size_t)nth * 3 * nz);
  ck_assert_int_eq(vp->springs_per_kind[IBV_KIND_CYLINDER], (long)nth * (3 * nz + 2 * nz + 3 * (nz - 1)));
  /* every vertex that is not a leaflet, split or tracer vertex is a target */
  size_t held = vp->targets_per_layer[0] + vp->targets_per_layer[1] + vp->targets_per_layer[2];
  for (size_t i = 0; i < s->n; i++) held += vp->group[i] >= IBV_GROUP_POLAR && vp->group[i] <= IBV_GROUP_CYLINDER;
  ck_assert_uint_eq(s->nt, held);
  double worst = 0,
         Emin = v.open_strain_circ.min < v.open_strain_radial.min ? v.open_strain_circ.min : v.open_strain_radial.min;
  double Emax = fmax(v.open_strain_circ.max, v.open_strain_radial.max);
  for (size_t q = 0; q < s->ns; q++) {
    double L = dist(s->X + 3 * s->ends[2 * q], s->X + 3 * s->ends[2 * q + 1]);
    ck_assert(s->ends[2 * q] < s->ends[2 * q + 1]);
    if (vp->kind[q] == IBV_KIND_CROSS_LAYER) worst = fmax(worst, fabs(L - 0.022));
    if (vp->kind[q] == IBV_KIND_PARTITION || vp->kind[q] == IBV_KIND_CYLINDER)
      ck_assert_double_eq_tol(L, s->rest[q], 1e-14);
    if (vp->group[s->ends[2 * q]] == IBV_GROUP_LEAFLET && vp->kind[q] <= IBV_KIND_LEAFLET_RADIAL) {
      double E = L / s->rest[q] - 1; /* layer 1 sits at the open configuration itself */
      ck_assert_msg(E >= Emin - 1e-12 && E <= Emax + 1e-12, "spring %zu strain %g outside [%g, %g]", q, E, Emin, Emax);
      ck_assert(s->law[q] == (vp->kind[q] ? IBV_SPRING_EXP_RADIAL : IBV_SPRING_EXP_CIRC));
    }
  }
  ck_assert_msg(worst < 1e-12, "cross-layer spacing off by %g cm", worst);
  ibv_valve_free(&v);
}
END_TEST

/* One int32 dataset of the valve's parts, read with the library's HDF5 helper. */
static int *read_part(hid_t file, const char *name, size_t *count) {
  hsize_t dims[1] = {0};
  int *buf = ibv_h5_read_dataset(file, name, H5T_NATIVE_INT, sizeof(int), 1, dims);
  *count = (size_t)dims[0];
  return buf;
}

/* Write the whole design, read /structure back with the one structure reader
 * (ib/structure.h) and the valve's parts beside it: identical arrays. */
START_TEST(structure_h5_round_trip) {
  ibv_valve v = make_valve(24);
  char path[1024];
  snprintf(path, sizeof path, "%s/test_structure_roundtrip.h5", ibv_test_tmpdir());
  ibv_err e;
  ck_assert_msg(ibv_h5_write_valve(path, &v, &e) == IBV_OK, "%s", e.msg);
  ibv_structure r;
  ck_assert_msg(ibv_structure_read(path, &r, &e) == IBV_OK, "%s", e.msg);
  const ibv_structure *s = &v.structure;
  const ibv_valve_parts *vp = &v.parts;
  ck_assert_uint_eq(r.n, s->n);
  ck_assert_uint_eq(r.ns, s->ns);
  ck_assert_uint_eq(r.nt, s->nt);
  ck_assert_mem_eq(r.X, s->X, 3 * s->n * sizeof(double));
  ck_assert_mem_eq(r.ends, s->ends, 2 * s->ns * sizeof(int));
  ck_assert_mem_eq(r.kappa, s->kappa, s->ns * sizeof(double));
  ck_assert_mem_eq(r.rest, s->rest, s->ns * sizeof(double));
  ck_assert_mem_eq(r.law, s->law, s->ns * sizeof(int));
  ck_assert_mem_eq(r.tindex, s->tindex, s->nt * sizeof(int));
  ck_assert_mem_eq(r.tkappa, s->tkappa, s->nt * sizeof(double));
  ck_assert_mem_eq(r.tX, s->tX, 3 * s->nt * sizeof(double));
  ck_assert(r.lambda_circ == s->lambda_circ && r.lambda_radial == s->lambda_radial);
  ibv_structure_free(&r);

  hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert(file >= 0);
  size_t n_group, n_kind, n_meter;
  int *group = read_part(file, "/structure/group", &n_group);
  int *kind = read_part(file, "/structure/springs/kind", &n_kind);
  int *meter = read_part(file, "/structure/meter", &n_meter);
  double spacing = 0;
  hid_t g = H5Gopen2(file, "structure", H5P_DEFAULT);
  hid_t at = H5Aopen(g, "layer_spacing_cm", H5P_DEFAULT);
  ck_assert(at >= 0 && H5Aread(at, H5T_NATIVE_DOUBLE, &spacing) >= 0);
  H5Aclose(at);
  H5Gclose(g);
  H5Fclose(file);
  ck_assert(group && kind && meter);
  ck_assert_uint_eq(n_group, s->n);
  ck_assert_uint_eq(n_kind, s->ns);
  ck_assert_uint_eq(n_meter, vp->nmeter);
  ck_assert_mem_eq(group, vp->group, s->n * sizeof(int));
  ck_assert_mem_eq(kind, vp->kind, s->ns * sizeof(int));
  ck_assert_mem_eq(meter, vp->meter, vp->nmeter * sizeof(int));
  ck_assert(spacing == vp->layer_spacing);
  free(group);
  free(kind);
  free(meter);

  int N, K;
  double *X;
  ck_assert_int_eq(ibv_h5_read_loaded(path, &N, &K, &X, &e), IBV_OK);
  ck_assert_mem_eq(X, v.loaded.leaflet.X, sizeof(double) * 3 * (size_t)N * K);
  free(X);
  remove(path);
  ck_assert_int_eq(ibv_h5_write_valve("no/such/dir/x.h5", &v, &e), IBV_EIO);
  ck_assert_int_eq(ibv_structure_read("no/such/file.h5", &r, &e), IBV_EIO);
  ibv_valve_free(&v);
}
END_TEST

static Suite *valve_export_suite(void) {
  Suite *s = suite_create("valve_export");
  TCase *tc = tcase_create("thicken");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, normals_of_a_cylinder);
  tcase_add_test(tc, splitting_preserves_strain);
  tcase_add_test(tc, structure_counts_and_spacing);
  tcase_add_test(tc, structure_h5_round_trip);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(valve_export_suite)
