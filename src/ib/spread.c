/* spread.c -- tensor-product interpolation and spreading on the staggered grid (spread.h).
 *
 * For one component c and one marker at X, along each axis a the marker sits
 * at s_a = (X_a - lo_a)/h - o_a in the index space of that component
 * (o_a = 0 along its own axis, 1/2 along the others). The kernel gives w
 * weights w_a[m] at extended indices first_a + m; each extended index is
 * mapped to a stored index and a sign (periodic wrap, or odd reflection at a
 * wall, sign 0 on a wall face). The 3-D weight is the product of the three
 * signed 1-D weights, so J and S use the very same (index, weight) lists and
 * are transposes of each other by construction. */
#include "ib/spread.h"

#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* Map extended index i along an axis with `count` stored points to a stored
 * index; *sign is +1, -1 (reflected ghost) or 0 (wall face, holds 0). */
static int map_index(int i, int n, int periodic, int normal, int *sign) {
  int sg = 1;
  if (periodic) {
    i %= n;
    if (i < 0) i += n;
  } else if (normal) { /* faces 0..n, walls at 0 and n */
    for (;;) {
      if (i < 0) {
        i = -i;
        sg = -sg;
      } else if (i > n) {
        i = 2 * n - i;
        sg = -sg;
      } else
        break;
    }
    if (i == 0 || i == n) sg = 0;
  } else { /* cells 0..n-1, walls half a cell outside the first and last */
    for (;;) {
      if (i < 0) {
        i = -1 - i;
        sg = -sg;
      } else if (i >= n) {
        i = 2 * n - 1 - i;
        sg = -sg;
      } else
        break;
    }
  }
  *sign = sg;
  return i;
}

/* Signed weights and stored indices of one marker along one axis, for the
 * points of a component that is normal (faces) or tangential (centres) there. */
typedef struct axis_st {
  int idx[IBV_KERNEL_MAXW];
  double w[IBV_KERNEL_MAXW];
} axis_st;

static void axis_stencil(const ibv_grid *g, const ibv_kernel *k, int a, int normal, double x,
                         axis_st *st) {
  double s = (x - g->lo[a]) / g->h - (normal ? 0.0 : 0.5);
  if (g->periodic[a]) { /* bring s into [0, n) so the integer indices stay small */
    double n = g->n[a];
    s -= n * floor(s / n);
  }
  int first;
  double w[IBV_KERNEL_MAXW];
  ibv_kernel_weights(k, s, &first, w);
  for (int m = 0; m < k->width; m++) {
    int sg;
    st->idx[m] = map_index(first + m, g->n[a], g->periodic[a], normal, &sg);
    st->w[m] = sg * w[m];
  }
}

/* The tensor-product sum  sum w_x w_y w_z u  of component c. */
static double gather(const ibv_grid *g, int c, int W, const double *u, const axis_st *sx,
                     const axis_st *sy, const axis_st *sz) {
  const size_t n0 = (size_t)ibv_grid_count(g, c, 0), n1 = (size_t)ibv_grid_count(g, c, 1);
  double sum = 0.0;
  for (int q = 0; q < W; q++) {
    if (sz->w[q] == 0.0) continue;
    const double *plane = u + n0 * n1 * (size_t)sz->idx[q];
    double s2 = 0.0;
    for (int p = 0; p < W; p++) {
      const double *row = plane + n0 * (size_t)sy->idx[p];
      double s1 = 0.0;
      for (int o = 0; o < W; o++) s1 += sx->w[o] * row[sx->idx[o]];
      s2 += sy->w[p] * s1;
    }
    sum += sz->w[q] * s2;
  }
  return sum;
}

/* f += val * w_x w_y w_z on component c, only on the y rows jlo <= j < jhi
 * (the rows this thread owns). */
static void scatter(const ibv_grid *g, int c, int W, double *f, double val, const axis_st *sx,
                    const axis_st *sy, const axis_st *sz, int jlo, int jhi) {
  const size_t n0 = (size_t)ibv_grid_count(g, c, 0), n1 = (size_t)ibv_grid_count(g, c, 1);
  double wx[IBV_KERNEL_MAXW];
  for (int o = 0; o < W; o++) wx[o] = sx->w[o] * val;
  for (int p = 0; p < W; p++) {
    if (sy->w[p] == 0.0 || sy->idx[p] < jlo || sy->idx[p] >= jhi) continue;
    double *line = f + n0 * (size_t)sy->idx[p];
    for (int q = 0; q < W; q++) {
      double wyz = sy->w[p] * sz->w[q];
      if (wyz == 0.0) continue;
      double *row = line + n0 * n1 * (size_t)sz->idx[q];
      for (int o = 0; o < W; o++) row[sx->idx[o]] += wx[o] * wyz;
    }
  }
}

static int touches(const axis_st *sy, int W, int jlo, int jhi) {
  for (int p = 0; p < W; p++)
    if (sy->w[p] != 0.0 && sy->idx[p] >= jlo && sy->idx[p] < jhi) return 1;
  return 0;
}

static int check_markers(const ibv_grid *g, size_t nm, const double *X, ibv_err *err) {
  if (nm > 0 && !X) return ibv_fail(err, IBV_EINPUT, "marker positions missing");
  for (size_t m = 0; m < nm; m++)
    for (int a = 0; a < 3; a++) {
      double x = X[3 * m + a];
      if (!isfinite(x))
        return ibv_fail(err, IBV_EINPUT, "marker %zu: coordinate %d is not finite", m, a);
      double top = g->lo[a] + g->n[a] * g->h;
      if (!g->periodic[a] && (x < g->lo[a] || x > top))
        return ibv_fail(err, IBV_EINPUT,
                        "marker %zu: coordinate %d = %g outside the walls [%g, %g]", m, a, x,
                        g->lo[a], top);
      if (g->periodic[a] && fabs(x - g->lo[a]) > 1e8 * g->h)
        return ibv_fail(err, IBV_EINPUT, "marker %zu: coordinate %d = %g absurdly far", m, a, x);
    }
  return IBV_OK;
}

/* Interpolate the components c in [c0, c1) (c1 - c0 = 1 with stride, or all
 * three); v[m * stride + (c - c0)] receives component c. */
static void interp_range(const ibv_grid *g, const ibv_kernel *k, int c0, int c1,
                         const double *const *u, size_t nm, const double *X, double *v,
                         ptrdiff_t stride) {
  const int W = k->width;
#pragma omp parallel for schedule(static) if (nm >= 16384)
  for (size_t m = 0; m < nm; m++) {
    axis_st st[3][2]; /* [axis][normal] */
    for (int a = 0; a < 3; a++)
      for (int nrm = 0; nrm < 2; nrm++) {
        int need = 0;
        for (int c = c0; c < c1; c++) need |= ((c == a) == nrm);
        if (need) axis_stencil(g, k, a, nrm, X[3 * m + a], &st[a][nrm]);
      }
    for (int c = c0; c < c1; c++)
      v[(ptrdiff_t)m * stride + (c - c0)] =
          gather(g, c, W, u[c - c0], &st[0][c == 0], &st[1][c == 1], &st[2][c == 2]);
  }
}

/* Spread components [c0, c1): each thread owns a contiguous block of y rows
 * of every component and adds only there, so no two threads write the same
 * point and the sums are taken in marker order whatever the thread count. */
static void spread_range(const ibv_grid *g, const ibv_kernel *k, int c0, int c1, size_t nm,
                         const double *X, const double *v, ptrdiff_t stride, double *const *f) {
  const int W = k->width;
  const double inv_h3 = 1.0 / (g->h * g->h * g->h);
#pragma omp parallel if (nm >= 16384)
  {
    int nth = 1, tid = 0;
#ifdef _OPENMP
    nth = omp_get_num_threads();
    tid = omp_get_thread_num();
#endif
    for (size_t m = 0; m < nm; m++) {
      const double *x = X + 3 * m;
      axis_st sy[2], sx[2], sz[2];
      int have_y[2] = {0, 0}, have_xz = 0;
      for (int c = c0; c < c1; c++) {
        int ny = ibv_grid_count(g, c, 1);
        int jlo = (int)((long)ny * tid / nth), jhi = (int)((long)ny * (tid + 1) / nth);
        int ny_nrm = (c == 1);
        if (!have_y[ny_nrm]) {
          axis_stencil(g, k, 1, ny_nrm, x[1], &sy[ny_nrm]);
          have_y[ny_nrm] = 1;
        }
        if (!touches(&sy[ny_nrm], W, jlo, jhi)) continue;
        if (!have_xz) {
          for (int nrm = 0; nrm < 2; nrm++) {
            axis_stencil(g, k, 0, nrm, x[0], &sx[nrm]);
            axis_stencil(g, k, 2, nrm, x[2], &sz[nrm]);
          }
          have_xz = 1;
        }
        scatter(g, c, W, f[c - c0], v[(ptrdiff_t)m * stride + (c - c0)] * inv_h3, &sx[c == 0],
                &sy[ny_nrm], &sz[c == 2], jlo, jhi);
      }
    }
  }
}

int ibv_interp_velocity(const ibv_grid *g, const ibv_kernel *k, const double *const u[3],
                        size_t nm, const double *X, double *U, ibv_err *err) {
  int st = check_markers(g, nm, X, err);
  if (st) return st;
  if (nm > 0 && (!u || !u[0] || !u[1] || !u[2] || !U))
    return ibv_fail(err, IBV_EINPUT, "interpolation: null field");
  interp_range(g, k, 0, 3, u, nm, X, U, 3);
  return IBV_OK;
}

int ibv_spread_force(const ibv_grid *g, const ibv_kernel *k, size_t nm, const double *X,
                     const double *F, double *const f[3], ibv_err *err) {
  int st = check_markers(g, nm, X, err);
  if (st) return st;
  if (nm > 0 && (!f || !f[0] || !f[1] || !f[2] || !F))
    return ibv_fail(err, IBV_EINPUT, "spreading: null field");
  spread_range(g, k, 0, 3, nm, X, F, 3, f);
  return IBV_OK;
}
