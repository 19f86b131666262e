/* test_spread.c -- interpolation J and spreading S (spread.h) by their properties.
 *
 * 1. Linear fields u_c = a_c + b_c . x are interpolated exactly at markers
 *    whose support stays inside the stored grid (every kernel has zero first
 *    moment), and a field b (x - x_wall) that vanishes on a wall is exact next
 *    to the wall, through the odd-reflection ghosts.
 * 2. Adjointness  sum_m F_m . (J u)_m = h^3 sum_i u_i . (S F)_i  to round-off
 *    for random u and F, markers anywhere (walls, the periodic seam) and a
 *    slab with fewer cells along z than the kernel support.
 * 3. Conservation  h^3 sum_i (S F)_i = sum_m F_m  on a triply periodic box.
 * 4. Markers outside the walls or not finite are refused.
 * 5. Threads: with enough markers for the parallel paths, 1 and 3 threads give
 *    bitwise the same spread field (each thread owns whole y rows and visits
 *    the markers in order) and the same interpolated velocities.
 * 6. The stencil workspace (weights computed once, an axis's two staggerings
 *    together, indices kept as a first index where consecutive) gives bitwise
 *    the one-shot operators' results, on 1 and 3 threads, for every kernel, on
 *    a grid with walls and a z slab narrower than the support, and on one with
 *    periodic x and z seams and mostly interior markers, and on one with walls
 *    along z too (planes of weight 0 next to them); on both instruction sets
 *    (IBV_SIMD_SSE and, where the CPU has it, IBV_SIMD_AVX2: skipped with a
 *    message where not), each against the one-shot operators, and an odd count
 *    of markers (the AVX2 weights take markers two at a time). The fused interpolation
 *    (IBV_SIMD_FMA: the sums in another order, in fused multiply-adds) on the same
 *    grids agrees with the one-shot values to 64 epsilon (the field is in [0, 1), the
 *    weights' magnitudes sum to about 1 an axis; a wrong or missing term is 1e-3 or
 *    more), and its spreading stays AVX2's, bitwise. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <omp.h>
#include <string.h>

#include "check_main.h"
#include "ib/spread.h"

static double urand(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return (*state >> 8) / 16777216.0;
}

typedef struct field3 {
  double *u[3];
} field3;

static field3 field_alloc(const ibv_grid *g) {
  field3 f;
  for (int c = 0; c < 3; c++) f.u[c] = calloc(ibv_grid_size(g, c), sizeof(double));
  return f;
}
static void field_free(field3 *f) {
  for (int c = 0; c < 3; c++) free(f->u[c]);
}

static void make_grid(ibv_grid *g, int nx, int ny, int nz, int px, int py, int pz) {
  int n[3] = {nx, ny, nz}, per[3] = {px, py, pz};
  double lo[3] = {-0.6, -0.5, 0.25};
  ck_assert_int_eq(ibv_grid_init(g, n, 0.1, lo, per, NULL), IBV_OK);
}

START_TEST(test_linear_exact) {
  ibv_kernel k;
  ibv_kernel_from_id(_i, &k, NULL);
  ibv_grid g;
  make_grid(&g, 16, 14, 18, 0, 0, 1);
  field3 f = field_alloc(&g);
  const double a[3] = {0.3, -1.2, 2.0};
  const double b[3][3] = {{1.0, -2.0, 0.5}, {0.25, 3.0, -1.0}, {-0.7, 0.4, 1.5}};
  for (int c = 0; c < 3; c++)
    for (int kk = 0; kk < ibv_grid_count(&g, c, 2); kk++)
      for (int j = 0; j < ibv_grid_count(&g, c, 1); j++)
        for (int i = 0; i < ibv_grid_count(&g, c, 0); i++) {
          double x = ibv_grid_coord(&g, c, 0, i), y = ibv_grid_coord(&g, c, 1, j), z = ibv_grid_coord(&g, c, 2, kk);
          f.u[c][ibv_grid_index(&g, c, i, j, kk)] = a[c] + b[c][0] * x + b[c][1] * y + b[c][2] * z;
        }
  /* markers with the whole support inside: 4 cells from every boundary */
  unsigned seed = 7u;
  enum { NM = 200 };
  double X[3 * NM], U[3 * NM];
  for (int m = 0; m < NM; m++)
    for (int d = 0; d < 3; d++) X[3 * m + d] = g.lo[d] + (4.0 + (g.n[d] - 8.0) * urand(&seed)) * g.h;
  ck_assert_int_eq(ibv_interp_velocity(&g, &k, (const double *const *)f.u, NM, X, U, NULL), IBV_OK);
  for (int m = 0; m < NM; m++)
    for (int c = 0; c < 3; c++) {
      double ex = a[c] + b[c][0] * X[3 * m] + b[c][1] * X[3 * m + 1] + b[c][2] * X[3 * m + 2];
      ck_assert_double_eq_tol(U[3 * m + c], ex, 1e-12);
    }
  /* a field vanishing on the lower x wall, markers hugging that wall */
  for (int c = 0; c < 3; c++)
    for (size_t q = 0; q < ibv_grid_size(&g, c); q++) {
      int i = (int)(q % (size_t)ibv_grid_count(&g, c, 0));
      f.u[c][q] = (c + 1.0) * (ibv_grid_coord(&g, c, 0, i) - g.lo[0]);
    }
  for (int m = 0; m < NM; m++) {
    X[3 * m] = g.lo[0] + 2.0 * g.h * urand(&seed);
    for (int d = 1; d < 3; d++) X[3 * m + d] = g.lo[d] + (4.0 + (g.n[d] - 8.0) * urand(&seed)) * g.h;
  }
  ck_assert_int_eq(ibv_interp_velocity(&g, &k, (const double *const *)f.u, NM, X, U, NULL), IBV_OK);
  for (int m = 0; m < NM; m++)
    for (int c = 0; c < 3; c++) ck_assert_double_eq_tol(U[3 * m + c], (c + 1.0) * (X[3 * m] - g.lo[0]), 1e-12);
  field_free(&f);
}
END_TEST

/* <J u, F> - h^3 <u, S F>, relative to the size of the terms. */
static double adjoint_defect(const ibv_grid *g, const ibv_kernel *k, unsigned seed) {
  field3 u = field_alloc(g), sf = field_alloc(g);
  enum { NM = 300 };
  double *X = malloc(3 * NM * sizeof(double)), *F = malloc(3 * NM * sizeof(double)),
         *U = malloc(3 * NM * sizeof(double));
  for (int c = 0; c < 3; c++)
    for (size_t q = 0; q < ibv_grid_size(g, c); q++) u.u[c][q] = 2.0 * urand(&seed) - 1.0;
  for (int m = 0; m < NM; m++)
    for (int d = 0; d < 3; d++) {
      /* a third of the markers within two cells of the low end (wall or seam) */
      double t = (m % 3 == 0) ? 2.0 * urand(&seed) : g->n[d] * urand(&seed);
      X[3 * m + d] = g->lo[d] + t * g->h;
      F[3 * m + d] = 2.0 * urand(&seed) - 1.0;
    }
  ck_assert_int_eq(ibv_interp_velocity(g, k, (const double *const *)u.u, NM, X, U, NULL), IBV_OK);
  ck_assert_int_eq(ibv_spread_force(g, k, NM, X, F, sf.u, NULL), IBV_OK);
  double lhs = 0, rhs = 0, scale = 0;
  for (int m = 0; m < 3 * NM; m++) {
    lhs += U[m] * F[m];
    scale += fabs(U[m] * F[m]);
  }
  double h3 = g->h * g->h * g->h;
  for (int c = 0; c < 3; c++)
    for (size_t q = 0; q < ibv_grid_size(g, c); q++) rhs += u.u[c][q] * sf.u[c][q] * h3;
  field_free(&u);
  field_free(&sf);
  free(X);
  free(F);
  free(U);
  return fabs(lhs - rhs) / scale;
}

START_TEST(test_adjoint) {
  ibv_kernel k;
  ibv_kernel_from_id(_i, &k, NULL);
  ibv_grid g;
  make_grid(&g, 10, 9, 12, 0, 0, 1); /* the paper's layout: walls in x, y; periodic z */
  ck_assert_double_le(adjoint_defect(&g, &k, 11u), 1e-13);
  make_grid(&g, 7, 8, 3, 0, 1, 1); /* slab: Nz = 3 < support, walls in x only */
  ck_assert_double_le(adjoint_defect(&g, &k, 12u), 1e-13);
  make_grid(&g, 3, 4, 2, 0, 0, 1); /* narrower than the support in every axis */
  ck_assert_double_le(adjoint_defect(&g, &k, 13u), 1e-13);
}
END_TEST

START_TEST(test_conservation) {
  ibv_kernel k;
  ibv_kernel_from_id(_i, &k, NULL);
  ibv_grid g;
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 0)
      make_grid(&g, 8, 9, 10, 1, 1, 1);
    else
      make_grid(&g, 8, 9, 2, 1, 1, 1);
    field3 sf = field_alloc(&g);
    enum { NM = 100 };
    double X[3 * NM], F[3 * NM], tot[3] = {0, 0, 0};
    unsigned seed = 99u;
    for (int m = 0; m < NM; m++)
      for (int d = 0; d < 3; d++) {
        X[3 * m + d] = g.lo[d] + (3.0 * urand(&seed) - 1.0) * g.n[d] * g.h; /* wraps */
        F[3 * m + d] = 2.0 * urand(&seed) - 1.0;
        tot[d] += F[3 * m + d];
      }
    ck_assert_int_eq(ibv_spread_force(&g, &k, NM, X, F, sf.u, NULL), IBV_OK);
    for (int c = 0; c < 3; c++) {
      double s = 0;
      for (size_t q = 0; q < ibv_grid_size(&g, c); q++) s += sf.u[c][q] * g.h * g.h * g.h;
      ck_assert_double_eq_tol(s, tot[c], 1e-12);
    }
    field_free(&sf);
  }
}
END_TEST

START_TEST(test_refuse) {
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  ibv_grid g;
  make_grid(&g, 8, 8, 8, 0, 0, 1);
  field3 f = field_alloc(&g);
  double X[3] = {-0.7, 0.0, 0.5}, F[3] = {1, 1, 1}, U[3];
  ibv_err err;
  ck_assert_int_eq(ibv_spread_force(&g, &k, 1, X, F, f.u, &err), IBV_EINPUT);
  X[0] = NAN;
  ck_assert_int_eq(ibv_interp_velocity(&g, &k, (const double *const *)f.u, 1, X, U, &err), IBV_EINPUT);
  field_free(&f);
}
END_TEST

START_TEST(test_threads) {
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  ibv_grid g;
  make_grid(&g, 12, 11, 10, 0, 0, 1);
  enum { NM = 20000 };
  double *X = malloc(3 * NM * sizeof(double)), *F = malloc(3 * NM * sizeof(double));
  double *U1 = malloc(3 * NM * sizeof(double)), *U3 = malloc(3 * NM * sizeof(double));
  unsigned seed = 4242u;
  for (int m = 0; m < NM; m++)
    for (int d = 0; d < 3; d++) {
      X[3 * m + d] = g.lo[d] + g.n[d] * g.h * urand(&seed);
      F[3 * m + d] = urand(&seed) - 0.5;
    }
  field3 u = field_alloc(&g), f1 = field_alloc(&g), f3 = field_alloc(&g);
  for (int c = 0; c < 3; c++)
    for (size_t q = 0; q < ibv_grid_size(&g, c); q++) u.u[c][q] = urand(&seed);
  int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  ck_assert_int_eq(ibv_spread_force(&g, &k, NM, X, F, f1.u, NULL), IBV_OK);
  ck_assert_int_eq(ibv_interp_velocity(&g, &k, (const double *const *)u.u, NM, X, U1, NULL), IBV_OK);
  omp_set_num_threads(3);
  ck_assert_int_eq(ibv_spread_force(&g, &k, NM, X, F, f3.u, NULL), IBV_OK);
  ck_assert_int_eq(ibv_interp_velocity(&g, &k, (const double *const *)u.u, NM, X, U3, NULL), IBV_OK);
  omp_set_num_threads(saved);
  for (int c = 0; c < 3; c++) ck_assert(memcmp(f1.u[c], f3.u[c], ibv_grid_size(&g, c) * sizeof(double)) == 0);
  ck_assert(memcmp(U1, U3, 3 * NM * sizeof(double)) == 0);
  field_free(&u);
  field_free(&f1);
  field_free(&f3);
  free(X);
  free(F);
  free(U1);
  free(U3);
}
END_TEST

/* Grid 0: walls in x and y, a z slab narrower than the support (every z stencil wraps);
 * grid 1: periodic x, walls in y, periodic z, mostly interior markers, so the
 * consecutive-index fast paths and the wraps at the x and z seams both occur;
 * grid 2: walls in y and z, periodic x. */
static void stencil_same(const ibv_kernel *k, int which, int simd) {
  ibv_grid g;
  if (which == 0)
    make_grid(&g, 12, 11, 3, 0, 0, 1);
  else if (which == 1)
    make_grid(&g, 20, 13, 17, 1, 0, 1);
  else
    make_grid(&g, 14, 12, 15, 1, 0, 0);
  const ibv_kernel kk = *k;
  enum { NM = 6001 };
  double *X = malloc(3 * NM * sizeof(double)), *F = malloc(3 * NM * sizeof(double));
  double *U1 = malloc(3 * NM * sizeof(double)), *U2 = malloc(3 * NM * sizeof(double));
  unsigned seed = 77u;
  for (int m = 0; m < NM; m++)
    for (int d = 0; d < 3; d++) {
      X[3 * m + d] = g.lo[d] + g.n[d] * g.h * urand(&seed);
      F[3 * m + d] = urand(&seed) - 0.5;
    }
  X[0] = g.lo[0]; /* on a wall (grid 0), on the seam (grid 1) */
  X[4] = g.lo[1] + g.n[1] * g.h;
  X[5] = g.periodic[2] ? g.lo[2] - 3.5 * g.h : g.lo[2]; /* periodic z: below the box, modulo the period */
  X[8] = g.periodic[2] ? X[8] : g.lo[2] + g.n[2] * g.h; /* walls in z: on them */
  field3 u = field_alloc(&g), f1 = field_alloc(&g), f2 = field_alloc(&g);
  for (int c = 0; c < 3; c++)
    for (size_t q = 0; q < ibv_grid_size(&g, c); q++) u.u[c][q] = urand(&seed);
  int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  ck_assert_int_eq(ibv_spread_force(&g, &kk, NM, X, F, f1.u, NULL), IBV_OK);
  ck_assert_int_eq(ibv_interp_velocity(&g, &kk, (const double *const *)u.u, NM, X, U1, NULL), IBV_OK);
  ibv_stencil *st;
  ck_assert_int_eq(ibv_stencil_create(&st, &g, &kk, NM, NULL), IBV_OK);
  /* the fused sums need 4 points a row: narrower kernels get the exact AVX2 ones */
  ck_assert_int_eq(ibv_stencil_set_simd(st, simd), simd == IBV_SIMD_FMA && kk.width < 4 ? IBV_SIMD_AVX2 : simd);
  for (int th = 1; th <= 3; th += 2) {
    omp_set_num_threads(th);
    ibv_stencil_set_threads(st, th); /* the workspace keeps its own count (spread.h) */
    for (int c = 0; c < 3; c++) memset(f2.u[c], 0, ibv_grid_size(&g, c) * sizeof(double));
    ck_assert_int_eq(ibv_stencil_set(st, NM, X, NULL), IBV_OK);
    ibv_stencil_spread(st, F, f2.u);
    ibv_stencil_interp(st, (const double *const *)u.u, U2);
    for (int c = 0; c < 3; c++) ck_assert(memcmp(f1.u[c], f2.u[c], ibv_grid_size(&g, c) * sizeof(double)) == 0);
    if (simd == IBV_SIMD_FMA) /* another order and one rounding a product-sum: equal to round-off */
      for (int q = 0; q < 3 * NM; q++)
        ck_assert_msg(fabs(U1[q] - U2[q]) <= 64 * DBL_EPSILON, "fused %d: %.17g against %.17g", q, U2[q], U1[q]);
    else
      ck_assert(memcmp(U1, U2, 3 * NM * sizeof(double)) == 0);
  }
  omp_set_num_threads(saved);
  /* ibv_stencil_set_order: the positions read through an order (here reversed) give the
   * set of the gathered copy, bit for bit */
  size_t *order = malloc(NM * sizeof *order);
  double *Xg = malloc(3 * NM * sizeof(double)), *U3 = malloc(3 * NM * sizeof(double));
  for (size_t m = 0; m < NM; m++) {
    order[m] = NM - 1 - m;
    for (int d = 0; d < 3; d++) Xg[3 * m + d] = X[3 * order[m] + d];
  }
  ck_assert_int_eq(ibv_stencil_set(st, NM, Xg, NULL), IBV_OK);
  ibv_stencil_interp(st, (const double *const *)u.u, U2);
  ck_assert_int_eq(ibv_stencil_set_order(st, NM, X, order, NULL), IBV_OK);
  ibv_stencil_interp(st, (const double *const *)u.u, U3);
  ck_assert(memcmp(U2, U3, 3 * NM * sizeof(double)) == 0);
  ibv_err err;
  ck_assert_int_eq(ibv_stencil_set(st, NM + 1, X, &err), IBV_EINPUT);
  X[2] = NAN;
  ck_assert_int_eq(ibv_stencil_set(st, NM, X, &err), IBV_EINPUT);
  ck_assert_int_eq(ibv_stencil_set_order(st, NM, X, order, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "marker 0: coordinate 2 is not finite") != NULL, "%s", err.msg);
  X[2] = X[5];
  X[3 * 17] = g.lo[0] - 0.5 * g.h; /* outside the x wall (grid 0) or taken modulo the period */
  ck_assert_int_eq(ibv_stencil_set_order(st, NM, X, order, &err), g.periodic[0] ? IBV_OK : IBV_EINPUT);
  if (!g.periodic[0]) ck_assert_msg(strstr(err.msg, "marker 17: coordinate 0") != NULL, "%s", err.msg);
  free(order);
  free(Xg);
  free(U3);
  ibv_stencil_free(st);
  field_free(&u);
  field_free(&f1);
  field_free(&f2);
  free(X);
  free(F);
  free(U1);
  free(U2);
}

START_TEST(test_stencil_same) {
  ibv_kernel k;
  ibv_kernel_from_id(_i, &k, NULL);
  for (int which = 0; which < 3; which++) stencil_same(&k, which, IBV_SIMD_SSE);
  if (!ibv_kernel_has_avx2()) {
    if (_i == 0)
      printf(
          "test_spread: no AVX2 here (this CPU, or a build without the AVX2 paths): the AVX2 sweeps are not checked\n");
    return;
  }
  for (int which = 0; which < 3; which++) stencil_same(&k, which, IBV_SIMD_AVX2);
  if (!ibv_kernel_has_fma()) {
    if (_i == 0) printf("test_spread: no FMA here: the fused interpolation is not checked\n");
    return;
  }
  for (int which = 0; which < 3; which++) stencil_same(&k, which, IBV_SIMD_FMA);
}
END_TEST

/* The default instruction set is AVX2 exactly where the CPU has it, and asking for AVX2
 * without it keeps SSE; the fused interpolation only where FMA is and the kernel is 4 or
 * more points wide. */
START_TEST(test_simd_choice) {
  ibv_grid g;
  make_grid(&g, 8, 8, 8, 0, 0, 1);
  ibv_kernel k;
  ibv_kernel_from_id(IBV_KERNEL_IB5, &k, NULL);
  ibv_stencil *st;
  ck_assert_int_eq(ibv_stencil_create(&st, &g, &k, 4, NULL), IBV_OK);
  int want = ibv_kernel_has_avx2() ? IBV_SIMD_AVX2 : IBV_SIMD_SSE;
  ck_assert_int_eq(ibv_stencil_set_simd(st, IBV_SIMD_AVX2), want);
  ck_assert_int_eq(ibv_stencil_set_simd(st, IBV_SIMD_SSE), IBV_SIMD_SSE);
  ck_assert_int_eq(ibv_stencil_set_simd(st, IBV_SIMD_FMA), ibv_kernel_has_fma() ? IBV_SIMD_FMA : want);
  ibv_stencil_free(st);
  /* the fused sums read 4 points a row: a 3-point kernel gets the exact sums, and says so */
  ibv_kernel_from_id(IBV_KERNEL_IB3, &k, NULL);
  ck_assert_int_eq(ibv_stencil_create(&st, &g, &k, 4, NULL), IBV_OK);
  ck_assert_int_eq(ibv_stencil_set_simd(st, IBV_SIMD_FMA), want);
  ibv_stencil_free(st);
}
END_TEST

static Suite *spread_suite(void) {
  Suite *s = suite_create("spread");
  TCase *tc = tcase_create("spread");
  tcase_set_timeout(tc, 60);
  tcase_add_loop_test(tc, test_linear_exact, 0, IBV_KERNEL_COUNT);
  tcase_add_loop_test(tc, test_adjoint, 0, IBV_KERNEL_COUNT);
  tcase_add_loop_test(tc, test_conservation, 0, IBV_KERNEL_COUNT);
  tcase_add_test(tc, test_refuse);
  tcase_add_test(tc, test_threads);
  tcase_add_loop_test(tc, test_stencil_same, 0, IBV_KERNEL_COUNT);
  tcase_add_test(tc, test_simd_choice);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(spread_suite)
