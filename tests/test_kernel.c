/* test_kernel.c -- the moment conditions of every regularised delta (kernel.h).
 *
 * For each kernel and 2000 random shifts s the weights w_m = phi(s - j_m) must
 * satisfy sum w = 1 and sum d w = 0 (d = s - j), and, where kernel.h says so,
 * sum d^2 w = m2, sum d^3 w = m3, sum w^2 = sumsq and the even/odd sums 1/2,
 * all to round-off. phi must be even, vanish outside |r| < w/2, be
 * continuous at the piece boundaries, and agree with ibv_kernel_weights; the
 * two-point ibv_kernel_weights2 must give bitwise two ibv_kernel_weights calls, and the
 * four-point ibv_kernel_weights4 four (AVX2 lanes where the CPU has them). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_main.h"
#include "ib/kernel.h"

static double urand(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return (*state >> 8) / 16777216.0;
}

START_TEST(test_moments) {
  unsigned seed = 12345u + (unsigned)_i;
  ibv_kernel k;
  ck_assert_int_eq(ibv_kernel_from_id(_i, &k, NULL), IBV_OK);
  ibv_kernel_info in = ibv_kernel_get_info(&k);
  for (int t = 0; t < 2000; t++) {
    double s = -50.0 + 100.0 * urand(&seed);
    int f;
    double w[IBV_KERNEL_MAXW];
    ibv_kernel_weights(&k, s, &f, w);
    double m0 = 0, m1 = 0, m2 = 0, m3 = 0, sq = 0, ev = 0;
    for (int m = 0; m < k.width; m++) {
      double d = s - (f + m);
      ck_assert(fabs(d) <= 0.5 * k.width);
      ck_assert(w[m] >= -1e-14);
      m0 += w[m];
      m1 += d * w[m];
      m2 += d * d * w[m];
      m3 += d * d * d * w[m];
      sq += w[m] * w[m];
      if ((f + m) % 2 == 0) ev += w[m];
      ck_assert_double_eq_tol(ibv_kernel_phi(&k, d), w[m], 1e-13); /* phi agrees with the weights */
    }
    ck_assert_double_eq_tol(m0, 1.0, 1e-13);
    ck_assert_double_eq_tol(m1, 0.0, 1e-13);
    if (!isnan(in.m2)) ck_assert_double_eq_tol(m2, in.m2, 1e-12);
    if (!isnan(in.m3)) ck_assert_double_eq_tol(m3, in.m3, 1e-12);
    if (!isnan(in.sumsq)) ck_assert_double_eq_tol(sq, in.sumsq, k.id == IBV_KERNEL_IB5 ? 1e-6 : 1e-12);
    if (in.even_odd) ck_assert_double_eq_tol(ev, 0.5, 1e-13);
    /* the points just outside the support carry no weight */
    ck_assert_double_eq(ibv_kernel_phi(&k, s - (f - 1)), 0.0);
    ck_assert_double_eq(ibv_kernel_phi(&k, s - (f + k.width)), 0.0);
  }
}
END_TEST

START_TEST(test_shape) {
  ibv_kernel k;
  ck_assert_int_eq(ibv_kernel_from_id(_i, &k, NULL), IBV_OK);
  double half = 0.5 * k.width, e = 1e-9;
  for (int t = 0; t <= 600; t++) {
    double r = -half - 0.5 + (2 * half + 1.0) * t / 600.0;
    double p = ibv_kernel_phi(&k, r);
    ck_assert_double_eq_tol(p, ibv_kernel_phi(&k, -r), 1e-14); /* even */
    if (fabs(r) >= half) ck_assert_double_eq(p, 0.0);          /* support */
  }
  /* continuity at the half-integer and integer piece boundaries, and at the ends */
  for (int q = -2 * k.width; q <= 2 * k.width; q++) {
    double x = 0.5 * q;
    ck_assert_double_le(fabs(ibv_kernel_phi(&k, x - e) - ibv_kernel_phi(&k, x + e)), 1e-6);
  }
  ck_assert_double_le(ibv_kernel_phi(&k, half - 1e-6), 1e-5);
}
END_TEST

/* Reference forms written straight from the formulas (Peskin 2002; paper/model.md §S4),
 * evaluated point by point, to check the one-square-root paths of kernel.c. */
static double ref_ib4(double r) {
  r = fabs(r);
  if (r <= 1.0) return (3.0 - 2.0 * r + sqrt(1.0 + 4.0 * r - 4.0 * r * r)) / 8.0;
  if (r < 2.0) return (5.0 - 2.0 * r - sqrt(fmax(0.0, -7.0 + 12.0 * r - 4.0 * r * r))) / 8.0;
  return 0.0;
}
static double ref_phi0(double r) {
  double K = (38.0 - sqrt(69.0)) / 60.0, r2 = r * r;
  return (136.0 - 40.0 * K - 40.0 * r2 +
          sqrt(2.0) * sqrt(3123.0 - 6840.0 * K + 3600.0 * K * K - 12440.0 * r2 + 25680.0 * K * r2 -
                           12600.0 * K * K * r2 + 8080.0 * r2 * r2 - 8400.0 * K * r2 * r2 - 1400.0 * r2 * r2 * r2)) /
         280.0;
}
static double ref_ib5(double x) {
  double K = (38.0 - sqrt(69.0)) / 60.0, a = fabs(x), r;
  if (a <= 0.5) return ref_phi0(a);
  if (a <= 1.5) {
    r = a - 1.0;
    return (4.0 - 4.0 * ref_phi0(r) - K - 4.0 * r + 3.0 * K * r - r * r + r * r * r) / 6.0;
  }
  if (a <= 2.5) {
    r = a - 2.0;
    return (-2.0 + 2.0 * ref_phi0(r) + 2.0 * K + r - 3.0 * K * r + 2.0 * r * r - r * r * r) / 12.0;
  }
  return 0.0;
}

/* Centred B-spline by the truncated-power formula
 * M_n(x) = 1/(n-1)! sum_k (-1)^k C(n,k) (x + n/2 - k)_+^{n-1}. */
static double ref_bspline(int n, double x) {
  double sum = 0.0, binom = 1.0, fact = 1.0;
  for (int k = 1; k < n; k++) fact *= k;
  for (int k = 0; k <= n; k++) {
    double y = x + 0.5 * n - k;
    if (y > 0) sum += ((k % 2) ? -1.0 : 1.0) * binom * pow(y, n - 1);
    binom = binom * (n - k) / (k + 1);
  }
  return sum / fact;
}

START_TEST(test_reference_forms) {
  for (int n = 3; n <= 6; n++) {
    ibv_kernel kb;
    ibv_kernel_from_id(IBV_KERNEL_BSPLINE3 + n - 3, &kb, NULL);
    for (int t = 0; t <= 1000; t++) {
      double r = -3.1 + 6.2 * t / 1000.0;
      ck_assert_double_eq_tol(ibv_kernel_phi(&kb, r), ref_bspline(n, r), 1e-12);
    }
  }
  ibv_kernel k4, k5;
  ibv_kernel_from_name("IB_4", &k4, NULL);
  ibv_kernel_from_name("IB_5", &k5, NULL);
  ck_assert_double_eq_tol(ibv_kernel_get_info(&k5).m2, (38.0 - sqrt(69.0)) / 60.0, 1e-16);
  for (int t = 0; t <= 4000; t++) {
    double r = -2.6 + 5.2 * t / 4000.0;
    ck_assert_double_eq_tol(ibv_kernel_phi(&k4, r), ref_ib4(r), 1e-14);
    ck_assert_double_eq_tol(ibv_kernel_phi(&k5, r), ref_ib5(r), 1e-14);
  }
}
END_TEST

START_TEST(test_ib5_values) {
  ibv_kernel k;
  ck_assert_int_eq(ibv_kernel_from_name("IB_5", &k, NULL), IBV_OK);
  ck_assert_int_eq(k.width, 5);
  ibv_kernel_info in = ibv_kernel_get_info(&k);
  ck_assert_double_eq_tol(in.m2, 0.494890, 1e-6);
  ibv_err err;
  ck_assert_int_eq(ibv_kernel_from_name("IB_7", &k, &err), IBV_EINPUT);
  ck_assert_int_eq(ibv_kernel_from_id(IBV_KERNEL_COUNT, &k, &err), IBV_EINPUT);
}
END_TEST

/* ibv_kernel_weights2 gives bitwise two ibv_kernel_weights calls (its IB_5 form runs the
 * two points through SSE lanes): random shifts over a wide range, and the shifts where the
 * rounding of the first index changes (half-integers, integers, their neighbours). */
START_TEST(test_weights2) {
  ibv_kernel k;
  ibv_kernel_from_id(_i, &k, NULL);
  unsigned seed = 991u;
  enum { NS = 10000 }; /* 2000 at the break points, the rest random (fast enough under ASan) */
  long bad = 0;
  double bad_s = 0.0;
  for (int t = 0; t < NS; t++) {
    double s[2];
    for (int l = 0; l < 2; l++) {
      if (t < 2000) { /* near the break points j/2, one ulp either side or on them */
        double b = 0.5 * (double)((int)(urand(&seed) * 200.0) - 100);
        int e = (int)(urand(&seed) * 3.0) - 1;
        s[l] = e < 0 ? nextafter(b, -1e9) : e > 0 ? nextafter(b, 1e9) : b;
      } else
        s[l] = -60.0 + 120.0 * urand(&seed);
    }
    int f2[2], f1;
    double w0[IBV_KERNEL_MAXW], w1[IBV_KERNEL_MAXW], w[IBV_KERNEL_MAXW];
    ibv_kernel_weights2(&k, s, f2, w0, w1);
    for (int l = 0; l < 2; l++) {
      ibv_kernel_weights(&k, s[l], &f1, w);
      if (f1 != f2[l] || memcmp(w, l ? w1 : w0, (size_t)k.width * sizeof(double))) {
        if (!bad++) bad_s = s[l];
      }
    }
  }
  ck_assert_msg(bad == 0, "%s: %ld of %d shifts differ from the scalar weights (first at s = %.17g)", k.name, bad,
                2 * NS, bad_s);
}
END_TEST

/* ibv_kernel_weights4 gives bitwise four ibv_kernel_weights calls, with the AVX2 lanes
 * (where the CPU has AVX2; skipped with a message where not) and without, on the same
 * shifts as test_weights2. */
START_TEST(test_weights4) {
  ibv_kernel k;
  ibv_kernel_from_id(_i, &k, NULL);
  const int avx2 = ibv_kernel_has_avx2();
  if (!avx2 && _i == 0)
    printf(
        "test_kernel: no AVX2 here (this CPU, or a build without the AVX2 paths): the four-lane weights run as two "
        "pairs\n");
  unsigned seed = 4243u;
  enum { NS = 5000 }; /* two paths of four points: the work of test_weights2 */
  long bad = 0;
  double bad_s = 0.0;
  for (int t = 0; t < NS; t++) {
    double s[4];
    for (int l = 0; l < 4; l++) {
      if (t < 2000) {
        double b = 0.5 * (double)((int)(urand(&seed) * 200.0) - 100);
        int e = (int)(urand(&seed) * 3.0) - 1;
        s[l] = e < 0 ? nextafter(b, -1e9) : e > 0 ? nextafter(b, 1e9) : b;
      } else
        s[l] = -60.0 + 120.0 * urand(&seed);
    }
    for (int path = 0; path <= avx2; path++) {
      int f4[4], f1;
      double wl[4][IBV_KERNEL_MAXW], w[IBV_KERNEL_MAXW];
      double *const wp[4] = {wl[0], wl[1], wl[2], wl[3]};
      ibv_kernel_weights4(&k, path, s, f4, wp);
      for (int l = 0; l < 4; l++) {
        ibv_kernel_weights(&k, s[l], &f1, w);
        if (f1 != f4[l] || memcmp(w, wl[l], (size_t)k.width * sizeof(double))) {
          if (!bad++) bad_s = s[l];
        }
      }
    }
  }
  ck_assert_msg(bad == 0, "%s: %ld four-lane weights differ from the scalar ones (first at s = %.17g)", k.name, bad,
                bad_s);
}
END_TEST

static Suite *kernel_suite(void) {
  Suite *s = suite_create("kernel");
  TCase *tc = tcase_create("kernel");
  tcase_add_loop_test(tc, test_moments, 0, IBV_KERNEL_COUNT);
  tcase_add_loop_test(tc, test_shape, 0, IBV_KERNEL_COUNT);
  tcase_add_test(tc, test_ib5_values);
  tcase_add_loop_test(tc, test_weights2, 0, IBV_KERNEL_COUNT);
  tcase_add_loop_test(tc, test_weights4, 0, IBV_KERNEL_COUNT);
  tcase_add_test(tc, test_reference_forms);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(kernel_suite)
