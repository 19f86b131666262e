/* test_orifice.c -- the geometric orifice area, the free-edge slack and the prolapse depth
 * (orifice.h) on synthetic valves with known answers: every polygon below has an exact area,
 * every free edge an exact length and every mesh an exact lowest point, so the checks are to
 * rounding (a few ulps times the number of terms), not a tolerance fitted to the result. */
#include <math.h>
#include <stdlib.h>

#include "cardio/orifice.h"
#include "check_main.h"

#define TOL 1e-12

/* A mesh of N columns and K rows: row 0 the annulus, a circle of radius R at z = 0; the rows
 * between straight interpolations towards the free edge; the free edge given by free(j) -> (x, y)
 * at height z = 1.5 + sin(j) (the projection must ignore z). sense = -1 numbers the columns
 * clockwise. */
typedef void (*edge_fn)(int j, int N, double R, double rho, double *x, double *y);

static double *mesh(int N, int K, double R, double rho, int sense, edge_fn edge) {
  double *X = calloc(3 * (size_t)N * (size_t)K, sizeof *X);
  for (int j = 0; j < N; j++) {
    double th = sense * 2 * IBV_PI * j / N, ex, ey;
    edge(sense > 0 ? j : (N - j) % N, N, R, rho, &ex, &ey);
    for (int k = 0; k < K; k++) {
      double s = (double)k / (K - 1), *p = X + 3 * ((size_t)k * N + j);
      p[0] = (1 - s) * R * cos(th) + s * ex;
      p[1] = (1 - s) * R * sin(th) + s * ey;
      p[2] = 1.5 * s + (k == K - 1 ? sin(j) : 0);
    }
  }
  return X;
}

/* Open valve: the free edge on the annulus circle itself (leaflets folded flat against the
 * wall): A_o = the regular N-gon's area N R^2 sin(2 pi / N) / 2. */
static void edge_circle(int j, int N, double R, double rho, double *x, double *y) {
  (void)rho;
  *x = R * cos(2 * IBV_PI * j / N);
  *y = R * sin(2 * IBV_PI * j / N);
}

/* Star: each leaflet's free edge two straight pieces, commissure (radius R, angles 0, 120,
 * 240 degrees) -> a point at radius rho on the leaflet's mid-angle -> next commissure, N/3
 * columns a leaflet sampled uniformly along the pieces. The hexagon has area
 * 6 * (1/2) R rho sin(60 deg) = (3 sqrt 3 / 2) R rho; rho = 0: closed, A_o = 0. */
static void edge_star(int j, int N, double R, double rho, double *x, double *y) {
  int m = N / 3, l = j / m, i = j % m;
  double c0 = 2 * IBV_PI * l / 3, mid = c0 + IBV_PI / 3, c1 = c0 + 2 * IBV_PI / 3;
  double s = 2.0 * i / m; /* 0 .. 2 over the leaflet */
  double ax = R * cos(c0), ay = R * sin(c0), bx = rho * cos(mid), by = rho * sin(mid);
  double cx = R * cos(c1), cy = R * sin(c1);
  if (s <= 1) {
    *x = ax + s * (bx - ax);
    *y = ay + s * (by - ay);
  } else {
    *x = bx + (s - 1) * (cx - bx);
    *y = by + (s - 1) * (cy - by);
  }
}

START_TEST(polygon_area_exact) {
  double sq[8] = {0, 0, 2, 0, 2, 3, 0, 3}; /* 2 x 3 rectangle, counter-clockwise */
  ck_assert_double_eq_tol(ibv_polygon_area(sq, 4, 2), 6, TOL);
  double cw[8] = {0, 0, 0, 3, 2, 3, 2, 0};
  ck_assert_double_eq_tol(ibv_polygon_area(cw, 4, 2), -6, TOL);
  double far[8] = {1e6, 1e6, 1e6 + 2, 1e6, 1e6 + 2, 1e6 + 3, 1e6, 1e6 + 3}; /* far from the origin */
  ck_assert_double_eq_tol(ibv_polygon_area(far, 4, 2), 6, 1e-9);
  double bow[8] = {0, 0, 1, 1, 1, 0, 0, 1}; /* a bow tie: winding +1 and -1 lobes cancel */
  ck_assert_double_eq_tol(ibv_polygon_area(bow, 4, 2), 0, TOL);
  ck_assert_double_eq(ibv_polygon_area(sq, 2, 2), 0);
}
END_TEST

START_TEST(open_circle) {
  const int N = 48, K = 9;
  const double R = 1.25, ngon = 0.5 * N * R * R * sin(2 * IBV_PI / N);
  for (int sense = -1; sense <= 1; sense += 2) {
    double *X = mesh(N, K, R, 0, sense, edge_circle), Ao, Aa;
    ibv_err e;
    ck_assert_int_eq(ibv_orifice_area(X, N, K, &Ao, &Aa, &e), IBV_OK);
    ck_assert_double_eq_tol(Aa, ngon, TOL);
    ck_assert_double_eq_tol(Ao, ngon, TOL); /* the sign follows the annulus's sense */
    free(X);
  }
}
END_TEST

START_TEST(star_partly_open_and_closed) {
  const int N = 192, K = 5;
  const double R = 1.25;
  for (int sense = -1; sense <= 1; sense += 2)
    for (double rho = 0; rho <= 1.0; rho += 0.25) {
      double *X = mesh(N, K, R, rho, sense, edge_star), Ao, Aa;
      ibv_err e;
      ck_assert_int_eq(ibv_orifice_area(X, N, K, &Ao, &Aa, &e), IBV_OK);
      ck_assert_double_eq_tol(Ao, 1.5 * sqrt(3.0) * R * rho, TOL);
      ck_assert_double_eq_tol(Aa, 0.5 * N * R * R * sin(2 * IBV_PI / N), TOL);
      free(X);
    }
}
END_TEST

/* Overlapping coaptation: the free edge passes the centre by -rho (each leaflet's mid point on
 * the far side), so every lobe is crossed: the winding number is -1 on the hexagon and
 * A_o = -(3 sqrt 3 / 2) R rho, reported as it is. */
START_TEST(crossed_closure_negative) {
  const int N = 96, K = 3;
  const double R = 1.25, rho = 0.1;
  double *X = mesh(N, K, R, -rho, 1, edge_star), Ao, Aa;
  ibv_err e;
  ck_assert_int_eq(ibv_orifice_area(X, N, K, &Ao, &Aa, &e), IBV_OK);
  ck_assert_double_eq_tol(Ao, -1.5 * sqrt(3.0) * R * rho, TOL);
  free(X);
}
END_TEST

/* Free edges in 3-D at the height z_e: leaflet l from commissure A (radius R, angle 120 l deg)
 * to C (radius rho on the leaflet's mid-angle, z_e - sag) to the next commissure B, m = N/3
 * columns a leaflet; with kink > 0 the first piece goes A -> D -> C instead, D the midpoint of
 * A C raised by kink along z. Rows below: the annulus circle (any finite values do). */
static double *star3(int N, int K, double R, double rho, double sag, double kink) {
  double *X = calloc(3 * (size_t)N * (size_t)K, sizeof *X);
  const int m = N / 3;
  const double ze = 1.5;
  for (int j = 0; j < N; j++) {
    for (int k = 0; k + 1 < K; k++) {
      double *p = X + 3 * ((size_t)k * N + j);
      p[0] = R * cos(2 * IBV_PI * j / N), p[1] = R * sin(2 * IBV_PI * j / N), p[2] = 1.5 * k / (K - 1);
    }
    int l = j / m, i = j % m;
    double c0 = 2 * IBV_PI * l / 3, mid = c0 + IBV_PI / 3, c1 = c0 + 2 * IBV_PI / 3;
    double A[3] = {R * cos(c0), R * sin(c0), ze}, C[3] = {rho * cos(mid), rho * sin(mid), ze - sag};
    double B[3] = {R * cos(c1), R * sin(c1), ze}, D[3];
    for (int a = 0; a < 3; a++) D[a] = 0.5 * (A[a] + C[a]) + (a == 2 ? kink : 0);
    double s = 2.0 * i / m, *p = X + 3 * ((size_t)(K - 1) * N + j);
    for (int a = 0; a < 3; a++) {
      if (s <= 1 && kink > 0)
        p[a] = s <= 0.5 ? A[a] + 2 * s * (D[a] - A[a]) : D[a] + (2 * s - 1) * (C[a] - D[a]);
      else if (s <= 1)
        p[a] = A[a] + s * (C[a] - A[a]);
      else
        p[a] = C[a] + (s - 1) * (B[a] - C[a]);
    }
  }
  return X;
}

START_TEST(free_edge_straight_and_kinked) {
  const int N = 96, K = 4;
  const double R = 1.25, rho = 0.1, sag = 0.8;
  ibv_err e;
  double L[3], s[3];
  /* straight pieces to the centre: the length is the path, slack 0 */
  double *X = star3(N, K, R, rho, sag, 0);
  ck_assert_int_eq(ibv_free_edge_slack(X, N, K, L, s, &e), IBV_OK);
  double half = sqrt(R * R + rho * rho - 2 * R * rho * cos(IBV_PI / 3) + sag * sag); /* |A C| = |C B| */
  for (int l = 0; l < 3; l++) {
    ck_assert_double_eq_tol(L[l], 2 * half, TOL);
    ck_assert_double_eq_tol(s[l], 0, TOL);
  }
  free(X);
  /* a kink of 0.5 cm on the first piece: L = |A D| + |D C| + |C B|, slack L / (2 half) - 1;
   * A D = A C / 2 + kink z and D C = A C / 2 - kink z, where A C has the z part -sag */
  const double kink = 0.5;
  X = star3(N, K, R, rho, sag, kink);
  ck_assert_int_eq(ibv_free_edge_slack(X, N, K, L, s, &e), IBV_OK);
  double ad = sqrt(0.25 * half * half + kink * kink - kink * sag);
  double dc = sqrt(0.25 * half * half + kink * kink + kink * sag), want = ad + dc + half;
  for (int l = 0; l < 3; l++) {
    ck_assert_double_eq_tol(L[l], want, TOL);
    ck_assert_double_eq_tol(s[l], want / (2 * half) - 1, TOL);
    ck_assert(s[l] > 0.05); /* the kink is not small: a check that can fail */
  }
  free(X);
}
END_TEST

START_TEST(bad_input) {
  double X[3 * 6] = {0}, Ao, Aa;
  ibv_err e;
  ck_assert_int_eq(ibv_orifice_area(X, 2, 3, &Ao, &Aa, &e), IBV_EINPUT);
  ck_assert_int_eq(ibv_orifice_area(X, 3, 1, &Ao, &Aa, &e), IBV_EINPUT);
  ck_assert_int_eq(ibv_orifice_area(NULL, 3, 2, &Ao, &Aa, &e), IBV_EINPUT);
  ck_assert_int_eq(ibv_orifice_area(X, 3, 2, &Ao, &Aa, &e), IBV_EINPUT); /* zero annulus */
  double *M = mesh(6, 2, 1, 0.5, 1, edge_star);
  M[4] = NAN;
  ck_assert_int_eq(ibv_orifice_area(M, 6, 2, &Ao, &Aa, &e), IBV_EINPUT);
  double L[3], sl[3];
  ck_assert_int_eq(ibv_free_edge_slack(M, 6, 2, L, sl, &e), IBV_OK); /* the NaN is on the annulus: not read */
  M[3 * 6 + 1] = NAN;                                                /* now on the free edge */
  ck_assert_int_eq(ibv_free_edge_slack(M, 6, 2, L, sl, &e), IBV_EINPUT);
  free(M);
  double *S = star3(12, 3, 1.25, 0.1, 0.5, 0);
  ck_assert_int_eq(ibv_free_edge_slack(S, 12, 3, L, sl, &e), IBV_OK);
  ck_assert_int_eq(ibv_free_edge_slack(S, 10, 3, L, sl, &e), IBV_EINPUT); /* not a multiple of 3 */
  ck_assert_int_eq(ibv_free_edge_slack(S, 12, 1, L, sl, &e), IBV_EINPUT);
  ck_assert_int_eq(ibv_free_edge_slack(NULL, 12, 3, L, sl, &e), IBV_EINPUT);
  free(S);
}
END_TEST

/* Prolapse on the mesh() valve: the annulus at z = 0, every other row higher (row 1 the lowest,
 * z = 1.5 / (K - 1); the free edge z = 1.5 + sin j >= 0.5), so the depth is -1.5 / (K - 1);
 * then one belly vertex pushed to z = -0.3 (depth 0.3), then the annulus waved to
 * z = 0.2 cos 3 theta (its lowest point -0.2, returned as annulus_z: depth 0.1). */
START_TEST(prolapse_depth_exact) {
  const int N = 48, K = 7;
  double *X = mesh(N, K, 1.25, 0.1, 1, edge_star), d;
  ibv_err e;
  ck_assert_int_eq(ibv_prolapse_depth(X, N, K, &d, NULL, &e), IBV_OK);
  ck_assert_double_eq_tol(d, -1.5 / (K - 1), TOL);
  X[3 * (2 * N + 5) + 2] = -0.3;
  ck_assert_int_eq(ibv_prolapse_depth(X, N, K, &d, NULL, &e), IBV_OK);
  ck_assert_double_eq_tol(d, 0.3, TOL);
  for (int j = 0; j < N; j++) X[3 * j + 2] = 0.2 * cos(3 * 2 * IBV_PI * j / N);
  double za = 0;
  ck_assert_int_eq(ibv_prolapse_depth(X, N, K, &d, &za, &e), IBV_OK);
  ck_assert_double_eq_tol(d, 0.1, TOL);
  ck_assert_double_eq_tol(za, -0.2, TOL); /* j = N/6: cos pi */
  ck_assert_int_eq(ibv_prolapse_depth(X, N, 1, &d, NULL, &e), IBV_EINPUT);
  ck_assert_int_eq(ibv_prolapse_depth(NULL, N, K, &d, NULL, &e), IBV_EINPUT);
  X[3 * (3 * N) + 2] = INFINITY;
  ck_assert_int_eq(ibv_prolapse_depth(X, N, K, &d, NULL, &e), IBV_EINPUT);
  free(X);
}
END_TEST

static Suite *orifice_suite(void) {
  Suite *s = suite_create("orifice");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, polygon_area_exact);
  tcase_add_test(tc, open_circle);
  tcase_add_test(tc, star_partly_open_and_closed);
  tcase_add_test(tc, crossed_closure_negative);
  tcase_add_test(tc, free_edge_straight_and_kinked);
  tcase_add_test(tc, bad_input);
  tcase_add_test(tc, prolapse_depth_exact);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(orifice_suite)
