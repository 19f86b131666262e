/* test_ibscene.c -- general IB scenes: the line shape, the scene reader, the run's traces.
 *
 *  - line: n markers per layer evenly from `from` to `to`, layers offset along the normal,
 *    (n - 1) springs per layer, plus n - 2 (i, i+2) springs for one layer with bend, or a truss
 *    of (L - 1)(3n - 2) springs for L layers; the initial shape is stress-free (every force
 *    exactly 0), and a uniform stretch by (1 + e) of a one-layer line loads its two ends with
 *    +-modulus e (the chain's tension), interior markers with 0;
 *  - the reader: a 2-D box becomes a one-cell z-periodic slab with lo_z = 0, h = size/cells,
 *    and the marker plane z = h/2; a bad key or value names the line;
 *  - the run: the trace of a circle under tension has the columns the scene asked for, the
 *    enclosed area at t = 0 is the polygon's (n R^2 sin(2 pi / n) / 2), and the elastic energy
 *    per unit depth of the zero-rest springs is sum kappa L^2 / 2 / D = T P / 2 (P the
 *    polygon's perimeter).
 *  - the cylinder entry: in a 3-D box its length defaults to the box's z length and its rings
 *    to length / (spacing h), centred on centre_z; the run's markers are rings * n, the trace's
 *    area_0 (the mean ring area) is the polygon's; in a 2-D box it is refused with its line. */
#include <math.h>
#include <string.h>

#include "cardio/ibrun.h"
#include "cardio/ibscene.h"
#include "check_main.h"
#include "ib/forces.h"
#include "ib/shapes.h"

START_TEST(test_line_counts_and_rest) {
  ibv_err err;
  ibv_structure s;
  ibv_line_params p = {{0.1, 0.2, 0.05}, {0.1, 1.2, 0.05}, 11, 1, 0.0, 2.0, 0.5, 3, 7.0};
  ck_assert_msg(ibv_shape_line(&s, &p, &err) == IBV_OK, "%s", err.msg);
  ck_assert_uint_eq(s.n, 11);
  ck_assert_uint_eq(s.ns, 10 + 9);
  ck_assert_uint_eq(s.nt, 3);
  ck_assert_double_eq_tol(s.X[3 * 10 + 1], 1.2, 1e-15);
  double F[33], E;
  ck_assert_int_eq(ibv_structure_forces(&s, s.X, IBV_FORCE_ALL, F, &E, &err), IBV_OK);
  for (int q = 0; q < 33; q++) ck_assert(F[q] == 0.0);
  ck_assert(E == 0.0);
  /* stretch along y by 1 + e about the first marker: the ends carry +-modulus e */
  double X[33], e = 0.01;
  memcpy(X, s.X, sizeof X);
  for (int m = 0; m < 11; m++) X[3 * m + 1] = 0.2 + (s.X[3 * m + 1] - 0.2) * (1 + e);
  ibv_line_params q = p;
  q.bend_modulus = 0;
  q.clamp = 0;
  ibv_structure c;
  ck_assert_int_eq(ibv_shape_line(&c, &q, &err), IBV_OK);
  ck_assert_int_eq(ibv_structure_forces(&c, X, IBV_FORCE_ALL, F, NULL, &err), IBV_OK);
  ck_assert_double_eq_tol(F[1], 2.0 * e, 1e-12);
  ck_assert_double_eq_tol(F[3 * 10 + 1], -2.0 * e, 1e-12);
  for (int m = 1; m < 10; m++) ck_assert_double_eq_tol(F[3 * m + 1], 0.0, 1e-12);
  ibv_structure_free(&s);
  ibv_structure_free(&c);
  /* three layers with a truss, offset along the normal (-t_y, t_x) = (-1, 0) */
  p.layers = 3;
  p.offset = 0.05;
  ck_assert_int_eq(ibv_shape_line(&s, &p, &err), IBV_OK);
  ck_assert_uint_eq(s.n, 33);
  ck_assert_uint_eq(s.ns, 3 * 10 + 2 * (3 * 11 - 2));
  ck_assert_uint_eq(s.nt, 9);
  ck_assert_double_eq_tol(s.X[3 * 22], 0.1 - 2 * 0.05, 1e-15);
  ibv_structure_free(&s);
  p.n = 1;
  ck_assert_int_eq(ibv_shape_line(&s, &p, &err), IBV_EINPUT);
}
END_TEST

static const char *circle =
    "version = 1;\n"
    "box = { cells = [32, 32]; size = [1.0, 1.0]; };\n"
    "time = { dt = 1e-3; t_end = 0.0; };\n"
    "structure = ( { shape = \"ellipse\"; centre = [0.5, 0.5]; radius = 0.25; n = 64; tension = 2.0; } );\n"
    "output = { trace = [\"energy\", \"area\"]; };\n";

START_TEST(test_reader_slab) {
  ibv_ibscene sc;
  ibv_err err;
  ck_assert_msg(ibv_ibscene_read_string(&sc, circle, "c", &err) == IBV_OK, "%s", err.msg);
  ck_assert_int_eq(sc.dim, 2);
  ck_assert_int_eq(sc.cells[2], 1);
  ck_assert_int_eq(sc.periodic[2], 1);
  ck_assert(sc.h == 1.0 / 32);
  ck_assert(sc.shape[0].centre[2] == 0.5 / 32);
  ck_assert_int_eq(ibv_ibscene_read_string(&sc,
                                           "version = 1;\nbox = { cells = [4, 4]; size = [1, 1]; };\n"
                                           "fluid = {\n rho = -1.0; };\n",
                                           "bad", &err),
                   IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "bad:3: fluid") != NULL, "%s", err.msg);
  ck_assert_int_eq(ibv_ibscene_read_string(&sc,
                                           "version = 1;\nbox = { cells = [4, 4]; size = [1, 1]; };\n"
                                           "output = { trace = [\"speed\"]; };\n",
                                           "bad", &err),
                   IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "trace 'speed'") != NULL, "%s", err.msg);
}
END_TEST

START_TEST(test_cylinder_entry) {
  const char *text =
      "version = 1;\nbox = { cells = [8, 8, 4]; size = [1.0, 1.0, 0.5]; };\n"
      "time = { dt = 1e-3; t_end = 0.0; };\n"
      "structure = ( { shape = \"cylinder\"; centre = [0.5, 0.5, 0.25]; radius = 0.25;\n"
      "  n = 16; tension = 1.0; } );\noutput = { trace = [\"area\", \"extent\"]; };\n";
  ibv_ibscene sc;
  ibv_err err;
  ck_assert_msg(ibv_ibscene_read_string(&sc, text, "cyl", &err) == IBV_OK, "%s", err.msg);
  ck_assert(sc.shape[0].length == 0.5);
  ibv_ibrun *r;
  ck_assert_msg(ibv_ibrun_create(&r, &sc, &err) == IBV_OK, "%s", err.msg);
  const ibv_structure *s = ibv_ibrun_structure(r);
  ck_assert_uint_eq(s->n, 16 * 8); /* rings = 0.5 / (0.5 h) = 8 */
  ck_assert_uint_eq(ibv_ibrun_triangle_count(r), 2 * 16 * 7);
  ck_assert_double_eq_tol(s->X[2], 0.25 - 0.25 + 0.5 / 16, 1e-15);
  ck_assert_double_eq_tol(s->X[3 * (16 * 7) + 2], 0.5 - 0.5 / 16, 1e-15);
  double row[8];
  ibv_ibrun_trace(r, row);
  ck_assert_double_eq_tol(row[1], 0.5 * 16 * 0.25 * 0.25 * sin(2 * IBV_PI / 16), 1e-15);
  ck_assert_double_eq_tol(row[2], 0.25, 1e-15);
  ibv_ibrun_free(r);
  ck_assert_int_eq(
      ibv_ibscene_read_string(&sc,
                              "version = 1;\nbox = { cells = [4, 4]; size = [1, 1]; };\n"
                              "structure = (\n { shape = \"cylinder\"; radius = 0.2; tension = 1.0; } );\n",
                              "flat", &err),
      IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "flat:4: structure: a cylinder needs a 3-D box") != NULL, "%s", err.msg);
}
END_TEST

START_TEST(test_run_trace) {
  ibv_ibscene sc;
  ibv_err err;
  ck_assert_int_eq(ibv_ibscene_read_string(&sc, circle, "c", &err), IBV_OK);
  ibv_ibrun *r;
  ck_assert_msg(ibv_ibrun_create(&r, &sc, &err) == IBV_OK, "%s", err.msg);
  ck_assert_int_eq(ibv_ibrun_trace_count(r), 4);
  ck_assert_str_eq(ibv_ibrun_trace_name(r, 1), "area_0");
  ck_assert_str_eq(ibv_ibrun_trace_name(r, 2), "E_el");
  double row[4];
  ibv_ibrun_trace(r, row);
  double n = 64, R = 0.25, P = 2 * n * R * sin(IBV_PI / n);
  ck_assert_double_eq_tol(row[1], 0.5 * n * R * R * sin(2 * IBV_PI / n), 1e-14);
  ck_assert_double_eq_tol(row[2], 2.0 * P / 2, 1e-12);
  ck_assert(row[3] == 0.0);
  ibv_ibrun_free(r);
}
END_TEST

static Suite *ibscene_suite(void) {
  Suite *s = suite_create("ibscene");
  TCase *tc = tcase_create("ibscene");
  tcase_add_test(tc, test_line_counts_and_rest);
  tcase_add_test(tc, test_reader_slab);
  tcase_add_test(tc, test_run_trace);
  tcase_add_test(tc, test_cylinder_entry);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(ibscene_suite)
