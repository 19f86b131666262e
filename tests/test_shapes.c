/* test_shapes.c -- the closed curve of shapes.h (ibv_shape_curve) against exact geometry.
 *
 *  - perimeter: the polygon of n markers on a circle of radius R has perimeter
 *    2 n R sin(pi/n) (exact); on an ellipse the polygon's perimeter converges to the
 *    ellipse's at second order, checked against Ramanujan's second formula (error ~ 2e-9 for
 *    b/a = 1/2, far below the polygon's 1e-4) at n = 64, 128, 256: observed order in [1.9, 2.1];
 *  - tension: a circle under tension T (per unit depth) with markers of depth D loads each
 *    marker with the inward normal force 2 T D sin(pi/n); per unit length (2 pi R / n) and
 *    depth that is T/R (1 - pi^2/(6 n^2) + ...): checked to be within pi^2/(6 n^2) of T/R,
 *    purely radial, and summing to zero;
 *  - modulus: with rest_fraction 1 the initial shape is stress-free; dilated by (1 + e) every
 *    spring carries K D e, the same T/R load with T = K e;
 *  - bad input is refused.
 * The cylinder sheet (ibv_shape_cylinder), against its definition:
 *  - n nz markers, n nz ring springs and n (nz - 1) axial ones, 2 n (nz - 1) triangles;
 *  - every marker on the circle of radius R about the axis (to the rounding of cos, sin:
 *    1e-15 R), ring l at exactly z_0 + l dz, marker (l, i) above (0, i);
 *  - ring springs: tension law with depth dz, kappa L = T dz for each; axial springs join
 *    (l, i)-(l + 1, i) at rest length dz (stress-free: their length is dz), and kappa dz
 *    summed over one ring is K_a times the ring's polygon perimeter;
 *  - the triangles' normals point away from the axis (outward);
 *  - bad input is refused. */
#include <math.h>
#include <stdlib.h>

#include "check_main.h"
#include "ib/forces.h"
#include "ib/shapes.h"

static const double PI = 3.14159265358979323846;

START_TEST(test_curve_perimeter) {
  ibv_err err;
  ibv_structure s;
  ibv_curve_params p = {{0.3, -0.2, 0.05}, 0.7, 0.7, 40, 0.1, 2.0, 0, 1};
  ck_assert_msg(ibv_shape_curve(&s, &p, &err) == IBV_OK, "%s", err.msg);
  ck_assert_uint_eq(s.n, 40);
  ck_assert_uint_eq(s.ns, 40);
  double P = ibv_shape_perimeter(s.X, 40), Pe = 2 * 40 * 0.7 * sin(PI / 40);
  ck_assert_msg(fabs(P - Pe) < 1e-14 * Pe, "circle polygon perimeter %.17g vs %.17g", P, Pe);
  for (size_t i = 0; i < s.n; i++) {
    ck_assert(s.X[3 * i + 2] == 0.05);
    ck_assert_msg(fabs(hypot(s.X[3 * i] - 0.3, s.X[3 * i + 1] + 0.2) - 0.7) < 1e-15, "off circle");
  }
  ibv_structure_free(&s);
  /* ellipse a = 1, b = 1/2: second-order convergence to Ramanujan's perimeter */
  const double a = 1, b = 0.5, hh = (a - b) * (a - b) / ((a + b) * (a + b));
  const double Pr = PI * (a + b) * (1 + 3 * hh / (10 + sqrt(4 - 3 * hh)));
  double e[3];
  for (int q = 0; q < 3; q++) {
    ibv_curve_params pe = {{0, 0, 0}, a, b, 64 << q, 1, 1, 0, 1};
    ck_assert_int_eq(ibv_shape_curve(&s, &pe, &err), IBV_OK);
    e[q] = Pr - ibv_shape_perimeter(s.X, pe.n);
    ck_assert_msg(e[q] > 0, "an inscribed polygon is shorter: %g", e[q]);
    ibv_structure_free(&s);
  }
  for (int q = 0; q < 2; q++) {
    double order = log2(e[q] / e[q + 1]);
    ck_assert_msg(order > 1.9 && order < 2.1, "perimeter order %g (errors %g %g)", order, e[q], e[q + 1]);
  }
}
END_TEST

/* Force on marker i of a circle; checks its direction is radial to round-off relative to
 * the spring force scale f0 (the load is a small difference of two spring forces) and
 * returns its inward magnitude. */
static double inward_load(double f0, const double *X, const double *F, size_t i, const double c[2]) {
  double rx = X[3 * i] - c[0], ry = X[3 * i + 1] - c[1], r = hypot(rx, ry);
  double fr = (F[3 * i] * rx + F[3 * i + 1] * ry) / r;
  double ft = (-F[3 * i] * ry + F[3 * i + 1] * rx) / r;
  ck_assert_msg(fabs(ft) < 1e-13 * f0, "marker %zu: tangential force %g (radial %g)", i, ft, fr);
  ck_assert(F[3 * i + 2] == 0);
  return -fr;
}

START_TEST(test_curve_tension_load) {
  ibv_err err;
  ibv_structure s;
  const double R = 0.25, T = 3.0, D = 0.02, c[2] = {0.51, 0.47};
  for (int n = 16; n <= 256; n *= 4) {
    ibv_curve_params p = {{c[0], c[1], 0.01}, R, R, n, D, T, 0, 1};
    ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_OK);
    double *F = malloc(3 * s.n * sizeof(double)), E;
    ck_assert_int_eq(ibv_structure_forces(&s, s.X, IBV_FORCE_ALL, F, &E, &err), IBV_OK);
    double sum[3] = {0, 0, 0}, worst = 0;
    for (size_t i = 0; i < s.n; i++) {
      for (int d = 0; d < 3; d++) sum[d] += F[3 * i + d];
      double f = inward_load(T * D, s.X, F, i, c), exact = 2 * T * D * sin(PI / n); /* the polygon's */
      ck_assert_msg(fabs(f - exact) < 1e-13 * T * D, "n %d marker %zu: %.15g vs %.15g", n, i, f, exact);
      double load = f / (2 * PI * R / n) / D; /* per unit length and depth */
      worst = fmax(worst, fabs(load - T / R) / (T / R));
    }
    ck_assert_msg(worst < PI * PI / (6.0 * n * n), "n %d: load off T/R by %g", n, worst);
    ck_assert_msg(worst > 0.5 * PI * PI / (6.0 * n * n), "n %d: load error %g below the polygon's", n, worst);
    for (int d = 0; d < 3; d++) ck_assert_msg(fabs(sum[d]) < 1e-12 * T * D, "net force %g", sum[d]);
    free(F);
    ibv_structure_free(&s);
  }
}
END_TEST

START_TEST(test_curve_modulus) {
  ibv_err err;
  ibv_structure s;
  const double R = 0.4, K = 50.0, D = 0.1, ex = 0.01, c[2] = {0, 0};
  const int n = 128;
  ibv_curve_params p = {{0, 0, 0}, R, R, n, D, 0, K, 1};
  ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_OK);
  double *F = malloc(3 * s.n * sizeof(double)), *X = malloc(3 * s.n * sizeof(double)), E;
  ck_assert_int_eq(ibv_structure_forces(&s, s.X, IBV_FORCE_ALL, F, &E, &err), IBV_OK);
  for (size_t q = 0; q < 3 * s.n; q++) ck_assert_msg(fabs(F[q]) < 1e-12 * K * D, "not stress-free: %g", F[q]);
  for (size_t q = 0; q < 3 * s.n; q++) X[q] = (1 + ex) * s.X[q];
  ck_assert_int_eq(ibv_structure_forces(&s, X, IBV_FORCE_ALL, F, &E, &err), IBV_OK);
  const double T = K * ex; /* tension per unit depth at strain ex (round-off: K D eps in L - R) */
  for (size_t i = 0; i < s.n; i++) {
    double load = inward_load(K * D, X, F, i, c), exact = 2 * T * D * sin(PI / n);
    ck_assert_msg(fabs(load - exact) < 1e-9 * exact, "marker %zu: %.15g vs %.15g", i, load, exact);
  }
  /* energy of n springs, (kappa/2)(L - R_i)^2 with kappa = K D / R_i */
  double Li = 2 * R * sin(PI / n), Ee = n * 0.5 * (K * D / Li) * (ex * Li) * (ex * Li);
  ck_assert_msg(fabs(E - Ee) < 1e-9 * Ee, "energy %.15g vs %.15g", E, Ee);
  free(F);
  free(X);
  ibv_structure_free(&s);
}
END_TEST

START_TEST(test_curve_bad_input) {
  ibv_err err;
  ibv_structure s;
  ibv_curve_params ok = {{0, 0, 0}, 1, 1, 8, 1, 1, 0, 1}, p;
  p = ok, p.n = 2;
  ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_EINPUT);
  p = ok, p.b = 0;
  ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_EINPUT);
  p = ok, p.depth = 0;
  ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_EINPUT);
  p = ok, p.tension = 0, p.rest_fraction = 1.5;
  ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_EINPUT);
  p = ok, p.tension = -1;
  ck_assert_int_eq(ibv_shape_curve(&s, &p, &err), IBV_EINPUT);
}
END_TEST

START_TEST(test_cylinder) {
  ibv_err err;
  ibv_structure s;
  const int n = 24, nz = 5;
  const double R = 0.25, dz = 0.03, T = 2.0, Ka = 3.0, z0 = -0.1;
  ibv_cylinder_params p = {{{0.4, 0.6, z0}, R, R, n, 0, T, 0, 1}, nz, dz, Ka};
  int *faces = NULL;
  size_t nf = 0;
  ck_assert_msg(ibv_shape_cylinder(&s, &p, &faces, &nf, &err) == IBV_OK, "%s", err.msg);
  ck_assert_uint_eq(s.n, (size_t)(n * nz));
  ck_assert_uint_eq(s.ns, (size_t)(n * nz + n * (nz - 1)));
  ck_assert_uint_eq(s.nt, 0);
  ck_assert_uint_eq(nf, (size_t)(2 * n * (nz - 1)));
  for (int l = 0; l < nz; l++)
    for (int i = 0; i < n; i++) {
      const double *x = s.X + 3 * (l * n + i);
      ck_assert_double_eq_tol(hypot(x[0] - 0.4, x[1] - 0.6), R, 1e-15 * R);
      ck_assert(x[2] == z0 + l * dz);
      ck_assert(x[0] == s.X[3 * i] && x[1] == s.X[3 * i + 1]);
    }
  for (int e = 0; e < n * nz; e++) {
    int a = s.ends[2 * e], b = s.ends[2 * e + 1];
    ck_assert_int_eq(a, e);
    ck_assert_int_eq(b, (e / n) * n + (e % n + 1) % n);
    double L = ibv_dist3(s.X + 3 * a, s.X + 3 * b);
    ck_assert(s.rest[e] == 0);
    ck_assert_double_eq_tol(s.kappa[e] * L, T * dz, 1e-14 * T * dz);
  }
  double sum = 0;
  for (int q = 0; q < n * (nz - 1); q++) {
    int e = n * nz + q, a = s.ends[2 * e], b = s.ends[2 * e + 1];
    ck_assert_int_eq(a, q);
    ck_assert_int_eq(b, q + n);
    ck_assert(s.rest[e] == dz);
    ck_assert_double_eq_tol(ibv_dist3(s.X + 3 * a, s.X + 3 * b), dz, 1e-15);
    if (q < n) sum += s.kappa[e] * dz;
  }
  ck_assert_double_eq_tol(sum, Ka * ibv_shape_perimeter(s.X, n), 1e-14 * sum);
  for (size_t f = 0; f < nf; f++) {
    const double *A = s.X + 3 * faces[3 * f], *B = s.X + 3 * faces[3 * f + 1], *C = s.X + 3 * faces[3 * f + 2];
    double u[3], v[3], N[3], m[3];
    for (int d = 0; d < 3; d++) u[d] = B[d] - A[d], v[d] = C[d] - A[d], m[d] = (A[d] + B[d] + C[d]) / 3;
    N[0] = u[1] * v[2] - u[2] * v[1];
    N[1] = u[2] * v[0] - u[0] * v[2];
    N[2] = u[0] * v[1] - u[1] * v[0];
    ck_assert_msg(N[0] * (m[0] - 0.4) + N[1] * (m[1] - 0.6) > 0, "face %zu points inward", f);
  }
  free(faces);
  ibv_structure_free(&s);
  /* without axial springs or faces */
  p.axial_modulus = 0;
  ck_assert_int_eq(ibv_shape_cylinder(&s, &p, NULL, NULL, &err), IBV_OK);
  ck_assert_uint_eq(s.ns, (size_t)(n * nz));
  ibv_structure_free(&s);
  ibv_cylinder_params bad = p;
  bad.nz = 0;
  ck_assert_int_eq(ibv_shape_cylinder(&s, &bad, NULL, NULL, &err), IBV_EINPUT);
  bad = p, bad.dz = 0;
  ck_assert_int_eq(ibv_shape_cylinder(&s, &bad, NULL, NULL, &err), IBV_EINPUT);
  bad = p, bad.axial_modulus = -1;
  ck_assert_int_eq(ibv_shape_cylinder(&s, &bad, NULL, NULL, &err), IBV_EINPUT);
  bad = p, bad.ring.n = 2;
  ck_assert_int_eq(ibv_shape_cylinder(&s, &bad, NULL, NULL, &err), IBV_EINPUT);
}
END_TEST

static Suite *shapes_suite(void) {
  Suite *s = suite_create("shapes");
  TCase *tc = tcase_create("curve");
  tcase_add_test(tc, test_curve_perimeter);
  tcase_add_test(tc, test_curve_tension_load);
  tcase_add_test(tc, test_curve_modulus);
  tcase_add_test(tc, test_curve_bad_input);
  tcase_add_test(tc, test_cylinder);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(shapes_suite)
