/* kernel.c -- the regularised delta functions phi(r) of kernel.h.
 *
 * IB_3, IB_4, IB_5 and the B-splines are evaluated from closed forms (IB_4 and
 * IB_5 with one square root per point and axis, see ib4_weights, ib5_weights). IB_6 is
 * evaluated from its defining conditions, which is short and self-checking:
 * for s = floor(s) + r, 0 <= r < 1, the six weights w_m = phi(d_m) at the
 * distances d_m = r + 2 - m (m = 0..5) satisfy the five linear conditions
 *     sum w = 1,  sum (-1)^m w = 0,  sum d w = 0,  sum d^2 w = K6,  sum d^3 w = 0
 * and the quadratic one sum w^2 = C6. The linear conditions leave a line
 * w = p + t v: v = (1,-3,2,2,-3,1) kills every cubic in m and has zero
 * alternating sum, and p is the solution orthogonal to v (a 6x6 solve). Then
 * |p|^2 + 28 t^2 = C6 fixes |t|; the sign is the one that makes phi vanish at
 * the support ends (t > 0: at r = 0 it gives w_5 = phi(-3) = 0). C6 itself
 * follows from continuity: at r = 0 the weights are phi(0) = a,
 * phi(+-1) = b, phi(+-2) = c, phi(+-3) = 0, and the linear conditions give
 * b = 1/4, c = (K6 - 1/2)/8, a = 1/2 - 2c, so C6 = a^2 + 2b^2 + 2c^2.
 * With K6 = 59/60 - sqrt(29)/20 (Bao, Kaye & Peskin 2016) this is C^3. */
#include "ib/kernel.h"

#include <math.h>
#include <string.h>
#if defined(__SSE4_1__) && defined(__GNUC__)
#include <smmintrin.h> /* the two-lane IB_5 of ibv_kernel_weights2 (floor per lane: SSE4.1) */
#define IBV_KERNEL_PAIR 1
#if defined(__x86_64__) && !defined(__clang__) && !defined(IBV_NO_AVX2)
#include <immintrin.h> /* the four-lane IB_5 of ibv_kernel_weights4, compiled for AVX2 by a target attribute */
#define IBV_KERNEL_QUAD 1
#endif
#endif

static const char *const kernel_names[IBV_KERNEL_COUNT] = {"IB_3",      "IB_4",      "IB_5",      "IB_6",
                                                           "BSPLINE_3", "BSPLINE_4", "BSPLINE_5", "BSPLINE_6"};
static const int kernel_width[IBV_KERNEL_COUNT] = {3, 4, 5, 6, 3, 4, 5, 6};

/* IB_5 second moment K = (38 - sqrt 69)/60 and IB_6 K6 = 59/60 - sqrt(29)/20. */
/* K written out so that it folds into the arithmetic; test_kernel checks it
 * against (38 - sqrt 69)/60. */
static double ib5_K(void) { return 0.49488960228469875; }
static double ib6_K(void) { return 59.0 / 60.0 - sqrt(29.0) / 20.0; }
static double ib6_C(void) {
  double K = ib6_K(), c = (K - 0.5) / 8.0, a = 0.5 - 2.0 * c, b = 0.25;
  return a * a + 2.0 * b * b + 2.0 * c * c;
}

static double sqrt0(double x) { return x > 0.0 ? sqrt(x) : 0.0; }

/* Roma, Peskin & Berger three-point kernel. */
static double phi_ib3(double r) {
  r = fabs(r);
  if (r <= 0.5) return (1.0 + sqrt0(1.0 - 3.0 * r * r)) / 3.0;
  if (r < 1.5) {
    double q = 1.0 - r;
    return (5.0 - 3.0 * r - sqrt0(1.0 - 3.0 * q * q)) / 6.0;
  }
  return 0.0;
}

/* IB_5 (model.md §S4): phi0 on |r| <= 1/2; the outer pieces are in ib5_weights. */
static double ib5_phi0(double r) {
  double K = ib5_K(), r2 = r * r, r4 = r2 * r2, r6 = r4 * r2;
  double disc = 3123.0 - 6840.0 * K + 3600.0 * K * K - 12440.0 * r2 + 25680.0 * K * r2 - 12600.0 * K * K * r2 +
                8080.0 * r4 - 8400.0 * K * r4 - 1400.0 * r6;
  return (136.0 - 40.0 * K - 40.0 * r2 + sqrt(2.0) * sqrt0(disc)) / 280.0;
}
/* Cardinal B-spline weights of order n in one O(n^2) pass. With B_n the
 * B-spline on [0, n] (B_1 = indicator of [0,1)) and the recursion
 *   B_k(y) = [y B_{k-1}(y) + (k - y) B_{k-1}(y - 1)] / (k - 1),
 * the n nonzero values at y = t + i (t in [0,1), i = 0..n-1) are built
 * order by order: v[i] = B_k(t + i). The centred M_n(x) = B_n(x + n/2). */
static void bspline_values(int n, double t, double *v) {
  v[0] = 1.0;
  for (int k = 2; k <= n; k++) {
    v[k - 1] = 0.0;
    for (int i = k - 1; i >= 0; i--) {
      double left = (i > 0) ? v[i - 1] : 0.0;
      v[i] = ((t + i) * v[i] + (k - t - i) * left) / (k - 1);
    }
  }
}

/* Solve the n x n system A x = b (row-major, destroyed) by Gaussian
 * elimination with partial pivoting; the systems here are well conditioned. */
static void small_solve(int n, double *A, double *b) {
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(A[r * n + c]) > fabs(A[p * n + c])) p = r;
    if (p != c) {
      for (int j = 0; j < n; j++) {
        double t = A[c * n + j];
        A[c * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
      double t = b[c];
      b[c] = b[p];
      b[p] = t;
    }
    for (int r = c + 1; r < n; r++) {
      double f = A[r * n + c] / A[c * n + c];
      for (int j = c; j < n; j++) A[r * n + j] -= f * A[c * n + j];
      b[r] -= f * b[c];
    }
  }
  for (int c = n - 1; c >= 0; c--) {
    double s = b[c];
    for (int j = c + 1; j < n; j++) s -= A[c * n + j] * b[j];
    b[c] = s / A[c * n + c];
  }
}

/* IB_6 weights at fractional offset r in [0,1): w[m] = phi(r + 2 - m). */
static void ib6_weights(double r, double w[6]) {
  static const double v[6] = {1, -3, 2, 2, -3, 1};
  double A[36], p[6];
  double K = ib6_K();
  for (int m = 0; m < 6; m++) {
    double d = r + 2.0 - m;
    A[0 * 6 + m] = 1.0;
    A[1 * 6 + m] = (m % 2 == 0) ? 1.0 : -1.0;
    A[2 * 6 + m] = d;
    A[3 * 6 + m] = d * d;
    A[4 * 6 + m] = d * d * d;
    A[5 * 6 + m] = v[m];
  }
  p[0] = 1.0;
  p[1] = 0.0;
  p[2] = 0.0;
  p[3] = K;
  p[4] = 0.0;
  p[5] = 0.0;
  small_solve(6, A, p);
  double pp = 0.0;
  for (int m = 0; m < 6; m++) pp += p[m] * p[m];
  double t = sqrt0((ib6_C() - pp) / 28.0);
  for (int m = 0; m < 6; m++) w[m] = p[m] + t * v[m];
}

int ibv_kernel_from_id(int id, ibv_kernel *k, ibv_err *err) {
  if (id < 0 || id >= IBV_KERNEL_COUNT)
    return ibv_fail(err, IBV_EINPUT, "kernel id %d out of range 0..%d", id, IBV_KERNEL_COUNT - 1);
  k->id = id;
  k->width = kernel_width[id];
  k->name = kernel_names[id];
  return IBV_OK;
}

int ibv_kernel_from_name(const char *name, ibv_kernel *k, ibv_err *err) {
  if (!name) return ibv_fail(err, IBV_EINPUT, "kernel name missing");
  for (int id = 0; id < IBV_KERNEL_COUNT; id++)
    if (strcmp(name, kernel_names[id]) == 0) return ibv_kernel_from_id(id, k, err);
  return ibv_fail(err, IBV_EINPUT, "unknown kernel \"%s\" (IB_3, IB_4, IB_5, IB_6, BSPLINE_3..BSPLINE_6)", name);
}

ibv_kernel_info ibv_kernel_get_info(const ibv_kernel *k) {
  ibv_kernel_info in = {NAN, 0.0, NAN, 0};
  switch (k->id) {
    case IBV_KERNEL_IB3:
      in.sumsq = 0.5;
      in.m3 = NAN;
      break;
    case IBV_KERNEL_IB4:
      in.sumsq = 0.375;
      in.even_odd = 1;
      in.m3 = NAN;
      break;
    case IBV_KERNEL_IB5:
      in.m2 = ib5_K();
      in.sumsq = 0.392548;
      break;
    case IBV_KERNEL_IB6:
      in.m2 = ib6_K();
      in.sumsq = ib6_C();
      in.even_odd = 1;
      break;
    default: /* B-splines reproduce polynomials of degree < n: moments below n are constant */
      in.m2 = (k->width) / 12.0;
      in.m3 = (k->width >= 4) ? 0.0 : NAN;
      break;
  }
  return in;
}

/* IB_4 from one square root: with r = s - floor(s) in [0,1) the four
 * distances r+1, r, r-1, r-2 all reduce to q = sqrt(1 + 4r - 4r^2). */
static void ib4_weights(double r, double w[4]) {
  double q = sqrt0(1.0 + 4.0 * r - 4.0 * r * r);
  w[0] = (3.0 - 2.0 * r - q) / 8.0; /* phi(r + 1) */
  w[1] = (3.0 - 2.0 * r + q) / 8.0; /* phi(r) */
  w[2] = (1.0 + 2.0 * r + q) / 8.0; /* phi(r - 1) */
  w[3] = (1.0 + 2.0 * r - q) / 8.0; /* phi(r - 2) */
}

/* IB_5 from one phi0: with r = s - round(s) in [-1/2, 1/2] the distances are
 * r+2, r+1, r, r-1, r-2; model.md §S4's outer pieces evaluated at |d| - 1 = +-r
 * and |d| - 2 = +-r all need phi0(r) only (phi0 is even). */
static void ib5_weights(double r, double w[5]) {
  double K = ib5_K(), p = ib5_phi0(r), r2 = r * r, r3 = r2 * r;
  double a = -r, a2 = r2, a3 = -r3; /* the outer pieces on the left see |d| - n = -r */
  w[0] = (-2.0 + 2.0 * p + 2.0 * K + r - 3.0 * K * r + 2.0 * r2 - r3) / 12.0; /* d = r + 2 */
  w[1] = (4.0 - 4.0 * p - K - 4.0 * r + 3.0 * K * r - r2 + r3) / 6.0;         /* d = r + 1 */
  w[2] = p;                                                                   /* d = r */
  w[3] = (4.0 - 4.0 * p - K - 4.0 * a + 3.0 * K * a - a2 + a3) / 6.0;         /* d = r - 1 */
  w[4] = (-2.0 + 2.0 * p + 2.0 * K + a - 3.0 * K * a + 2.0 * a2 - a3) / 12.0; /* d = r - 2 */
}

void ibv_kernel_weights(const ibv_kernel *k, double s, int *first, double *w) {
  int W = k->width;
  if (k->id == IBV_KERNEL_IB4) {
    double fl = floor(s);
    *first = (int)fl - 1;
    ib4_weights(s - fl, w);
    return;
  }
  if (k->id == IBV_KERNEL_IB5) {
    double rn = floor(s + 0.5);
    *first = (int)rn - 2;
    ib5_weights(s - rn, w);
    return;
  }
  if (k->id == IBV_KERNEL_IB6) {
    double fl = floor(s);
    *first = (int)fl - 2;
    ib6_weights(s - fl, w);
    return;
  }
  /* Even width: the W points around floor(s); odd width: around round(s). */
  double base = (W % 2 == 0) ? floor(s) : floor(s + 0.5);
  int f = (W % 2 == 0) ? (int)base - W / 2 + 1 : (int)base - (W - 1) / 2;
  *first = f;
  if (k->id == IBV_KERNEL_IB3) {
    for (int m = 0; m < W; m++) w[m] = phi_ib3(s - (double)(f + m));
    return;
  }
  /* B-splines: w_m = B_n(s - f - m + n/2) = B_n(t + n - 1 - m), with t = s - floor(s)
   * for even n and t = s - round(s) + 1/2 for odd n, both in [0, 1). */
  double t = (W % 2 == 0) ? s - base : s - base + 0.5, v[IBV_KERNEL_MAXW];
  bspline_values(W, t, v);
  for (int m = 0; m < W; m++) w[m] = v[W - 1 - m];
}

/* Two-lane IB_5 (ibv_kernel_weights2): ib5_phi0 and ib5_weights written again on
 * __m128d values, expression by expression, with GCC's vector operators (a
 * scalar operand is broadcast, and the scalar sub-expressions such as 2.0 * K
 * stay scalar and fold as they do above). IEEE addition, multiplication,
 * division, square root and floor are exact per lane, so each lane is bitwise
 * the scalar result; test_kernel checks it over many shifts. */
#ifdef IBV_KERNEL_PAIR
/* sqrt0 per lane: max(x, 0) is 0 for x <= 0 and for NaN (as sqrt0), and no lane takes
 * the root of a negative number. */
static __m128d sqrt0_pair(__m128d x) { return _mm_sqrt_pd(_mm_max_pd(x, _mm_setzero_pd())); }
static __m128d ib5_phi0_pair(__m128d r) {
  double K = ib5_K();
  __m128d r2 = r * r, r4 = r2 * r2, r6 = r4 * r2;
  __m128d disc = 3123.0 - 6840.0 * K + 3600.0 * K * K - 12440.0 * r2 + 25680.0 * K * r2 - 12600.0 * K * K * r2 +
                 8080.0 * r4 - 8400.0 * K * r4 - 1400.0 * r6;
  return (136.0 - 40.0 * K - 40.0 * r2 + sqrt(2.0) * sqrt0_pair(disc)) / 280.0;
}
static void ib5_weights_pair(__m128d s, int first[2], double *w0, double *w1) {
  __m128d rn = _mm_floor_pd(s + 0.5);
  __m128i fi = _mm_cvttpd_epi32(rn); /* rn is an integer: (int)rn */
  first[0] = _mm_cvtsi128_si32(fi) - 2;
  first[1] = _mm_cvtsi128_si32(_mm_shuffle_epi32(fi, 1)) - 2;
  __m128d r = s - rn;
  double K = ib5_K();
  __m128d p = ib5_phi0_pair(r), r2 = r * r, r3 = r2 * r;
  __m128d a = -r, a2 = r2, a3 = -r3;
  __m128d w[5];
  w[0] = (-2.0 + 2.0 * p + 2.0 * K + r - 3.0 * K * r + 2.0 * r2 - r3) / 12.0;
  w[1] = (4.0 - 4.0 * p - K - 4.0 * r + 3.0 * K * r - r2 + r3) / 6.0;
  w[2] = p;
  w[3] = (4.0 - 4.0 * p - K - 4.0 * a + 3.0 * K * a - a2 + a3) / 6.0;
  w[4] = (-2.0 + 2.0 * p + 2.0 * K + a - 3.0 * K * a + 2.0 * a2 - a3) / 12.0;
  for (int m = 0; m < 5; m++) {
    _mm_storel_pd(w0 + m, w[m]);
    _mm_storeh_pd(w1 + m, w[m]);
  }
}
#endif

void ibv_kernel_weights2(const ibv_kernel *k, const double s[2], int first[2], double *w0, double *w1) {
#ifdef IBV_KERNEL_PAIR
  if (k->id == IBV_KERNEL_IB5) {
    ib5_weights_pair(_mm_loadu_pd(s), first, w0, w1);
    return;
  }
#endif
  ibv_kernel_weights(k, s[0], &first[0], w0);
  ibv_kernel_weights(k, s[1], &first[1], w1);
}

/* Four-lane IB_5 (ibv_kernel_weights4): the two-lane code above once more on __m256d
 * values, compiled for AVX2 (a target attribute; the rest of the library stays
 * x86-64-v2) and called only where the CPU has AVX2. AVX2 without FMA: every
 * product and sum is a separate IEEE operation (ISO C mode contracts nothing), so each
 * lane is bitwise the scalar result; test_kernel checks it. */
#ifdef IBV_KERNEL_QUAD
#define IBV_AVX2_FN static __attribute__((target("avx2")))
IBV_AVX2_FN __m256d sqrt0_quad(__m256d x) { return _mm256_sqrt_pd(_mm256_max_pd(x, _mm256_setzero_pd())); }
IBV_AVX2_FN __m256d ib5_phi0_quad(__m256d r) {
  double K = ib5_K();
  __m256d r2 = r * r, r4 = r2 * r2, r6 = r4 * r2;
  __m256d disc = 3123.0 - 6840.0 * K + 3600.0 * K * K - 12440.0 * r2 + 25680.0 * K * r2 - 12600.0 * K * K * r2 +
                 8080.0 * r4 - 8400.0 * K * r4 - 1400.0 * r6;
  return (136.0 - 40.0 * K - 40.0 * r2 + sqrt(2.0) * sqrt0_quad(disc)) / 280.0;
}
IBV_AVX2_FN void ib5_weights_quad(const double *sp, int first[4], double *const w[4]) {
  __m256d s = _mm256_loadu_pd(sp);
  __m256d rn = _mm256_floor_pd(s + 0.5);
  __m128i fi = _mm256_cvttpd_epi32(rn); /* rn is an integer: (int)rn */
  _mm_storeu_si128((__m128i *)first, _mm_sub_epi32(fi, _mm_set1_epi32(2)));
  __m256d r = s - rn;
  double K = ib5_K();
  __m256d p = ib5_phi0_quad(r), r2 = r * r, r3 = r2 * r;
  __m256d a = -r, a2 = r2, a3 = -r3;
  double t[5][4];
  _mm256_storeu_pd(t[0], (-2.0 + 2.0 * p + 2.0 * K + r - 3.0 * K * r + 2.0 * r2 - r3) / 12.0);
  _mm256_storeu_pd(t[1], (4.0 - 4.0 * p - K - 4.0 * r + 3.0 * K * r - r2 + r3) / 6.0);
  _mm256_storeu_pd(t[2], p);
  _mm256_storeu_pd(t[3], (4.0 - 4.0 * p - K - 4.0 * a + 3.0 * K * a - a2 + a3) / 6.0);
  _mm256_storeu_pd(t[4], (-2.0 + 2.0 * p + 2.0 * K + a - 3.0 * K * a + 2.0 * a2 - a3) / 12.0);
  for (int l = 0; l < 4; l++)
    for (int m = 0; m < 5; m++) w[l][m] = t[m][l];
}
#endif

int ibv_kernel_has_avx2(void) {
#ifdef IBV_KERNEL_QUAD
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 1 : 0;
#else
  return 0;
#endif
}

int ibv_kernel_has_fma(void) { return ibv_kernel_has_avx2(); }

void ibv_kernel_weights4(const ibv_kernel *k, int avx2, const double s[4], int first[4], double *const w[4]) {
#ifdef IBV_KERNEL_QUAD
  if (avx2 && k->id == IBV_KERNEL_IB5) {
    ib5_weights_quad(s, first, w);
    return;
  }
#else
  (void)avx2;
#endif
  ibv_kernel_weights2(k, s, first, w[0], w[1]);
  ibv_kernel_weights2(k, s + 2, first + 2, w[2], w[3]);
}

double ibv_kernel_phi(const ibv_kernel *k, double r) {
  if (fabs(r) >= 0.5 * k->width) return 0.0;
  double w[IBV_KERNEL_MAXW];
  int first;
  ibv_kernel_weights(k, r, &first, w);
  int m = -first; /* grid index 0 sits at distance r */
  return (m >= 0 && m < k->width) ? w[m] : 0.0;
}
