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

static void axis_stencil(const ibv_grid *g, const ibv_kernel *k, int a, int normal, double x, axis_st *st) {
  double s = (x - g->lo[a]) / g->h - (normal ? 0.0 : 0.5);
  if (g->periodic[a]) { /* bring s into [0, n) so the integer indices stay small */
    double n = g->n[a];
    s -= n * floor(s / n);
  }
  int first;
  double w[IBV_KERNEL_MAXW];
  ibv_kernel_weights(k, s, &first, w);
  /* inside the stored points (no wrap, no ghost, no wall face) the map is the
   * identity with sign +1; the general map gives the same */
  int lo = normal && !g->periodic[a] ? 1 : 0, hi = normal && !g->periodic[a] ? g->n[a] - 1 : g->n[a] - 1;
  if (first >= lo && first + k->width - 1 <= hi) {
    for (int m = 0; m < k->width; m++) {
      st->idx[m] = first + m;
      st->w[m] = w[m];
    }
    return;
  }
  for (int m = 0; m < k->width; m++) {
    int sg;
    st->idx[m] = map_index(first + m, g->n[a], g->periodic[a], normal, &sg);
    st->w[m] = sg * w[m];
  }
}

/* The tensor-product sum  sum w_x w_y w_z u  of component c. */
static double gather(const ibv_grid *g, int c, int W, const double *u, const axis_st *sx, const axis_st *sy,
                     const axis_st *sz) {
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
static void scatter(const ibv_grid *g, int c, int W, double *f, double val, const axis_st *sx, const axis_st *sy,
                    const axis_st *sz, int jlo, int jhi) {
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

/* Marker m's position: row m of X, or row order[m] (ibv_stencil_set_order). */
static inline const double *marker_row(const double *X, const size_t *order, size_t m) {
  return X + 3 * (order ? order[m] : m);
}

/* 1 when position x is finite, inside the walls, and not absurdly far along a periodic axis. */
static inline int marker_ok(const ibv_grid *g, const double *x) {
  int ok = 1;
  for (int a = 0; a < 3; a++) {
    const double top = g->lo[a] + g->n[a] * g->h;
    ok &= isfinite(x[a]) && (g->periodic[a] ? !(fabs(x[a] - g->lo[a]) > 1e8 * g->h) : x[a] >= g->lo[a] && x[a] <= top);
  }
  return ok;
}

/* The first bad marker's message (markers are named by their row of X). */
static int check_markers_order(const ibv_grid *g, size_t nm, const double *X, const size_t *order, ibv_err *err) {
  if (nm > 0 && !X) return ibv_fail(err, IBV_EINPUT, "marker positions missing");
  for (size_t m = 0; m < nm; m++) {
    const size_t row = order ? order[m] : m;
    for (int a = 0; a < 3; a++) {
      double x = X[3 * row + a];
      if (!isfinite(x)) return ibv_fail(err, IBV_EINPUT, "marker %zu: coordinate %d is not finite", row, a);
      double top = g->lo[a] + g->n[a] * g->h;
      if (!g->periodic[a] && (x < g->lo[a] || x > top))
        return ibv_fail(err, IBV_EINPUT, "marker %zu: coordinate %d = %g outside the walls [%g, %g]", row, a, x,
                        g->lo[a], top);
      if (g->periodic[a] && fabs(x - g->lo[a]) > 1e8 * g->h)
        return ibv_fail(err, IBV_EINPUT, "marker %zu: coordinate %d = %g absurdly far", row, a, x);
    }
  }
  return IBV_OK;
}

static int check_markers(const ibv_grid *g, size_t nm, const double *X, ibv_err *err) {
  return check_markers_order(g, nm, X, NULL, err);
}

/* Interpolate the components c in [c0, c1) (c1 - c0 = 1 with stride, or all
 * three); v[m * stride + (c - c0)] receives component c. */
static void interp_range(const ibv_grid *g, const ibv_kernel *k, int c0, int c1, const double *const *u, size_t nm,
                         const double *X, double *v, ptrdiff_t stride) {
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
      v[(ptrdiff_t)m * stride + (c - c0)] = gather(g, c, W, u[c - c0], &st[0][c == 0], &st[1][c == 1], &st[2][c == 2]);
  }
}

/* Spread components [c0, c1): each thread owns a contiguous block of y rows
 * of every component and adds only there, so no two threads write the same
 * point and the sums are taken in marker order whatever the thread count. */
static void spread_range(const ibv_grid *g, const ibv_kernel *k, int c0, int c1, size_t nm, const double *X,
                         const double *v, ptrdiff_t stride, double *const *f) {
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
        scatter(g, c, W, f[c - c0], v[(ptrdiff_t)m * stride + (c - c0)] * inv_h3, &sx[c == 0], &sy[ny_nrm], &sz[c == 2],
                jlo, jhi);
      }
    }
  }
}

int ibv_interp_velocity(const ibv_grid *g, const ibv_kernel *k, const double *const u[3], size_t nm, const double *X,
                        double *U, ibv_err *err) {
  int st = check_markers(g, nm, X, err);
  if (st) return st;
  if (nm > 0 && (!u || !u[0] || !u[1] || !u[2] || !U)) return ibv_fail(err, IBV_EINPUT, "interpolation: null field");
  interp_range(g, k, 0, 3, u, nm, X, U, 3);
  return IBV_OK;
}

int ibv_spread_force(const ibv_grid *g, const ibv_kernel *k, size_t nm, const double *X, const double *F,
                     double *const f[3], ibv_err *err) {
  int st = check_markers(g, nm, X, err);
  if (st) return st;
  if (nm > 0 && (!f || !f[0] || !f[1] || !f[2] || !F)) return ibv_fail(err, IBV_EINPUT, "spreading: null field");
  spread_range(g, k, 0, 3, nm, X, F, 3, f);
  return IBV_OK;
}

/* ---- The stencil workspace (spread.h). -------------------------------
 *
 * Per marker m and per axis a and staggering nrm (slot 2a + nrm) the W signed
 * weights of axis_stencil, in one block of 6 W doubles, and the stored indices
 * in their compact form: away from the walls and the periodic seam (most
 * markers) the W indices of a slot are consecutive, base[slot], base[slot] +
 * 1, ..., and only that first index is kept; a slot whose indices are not
 * consecutive (a wrap, a reflection) is flagged and keeps its W indices in
 * the side table idx. A marker is 6 W doubles and 8 ints (272 B for IB_5;
 * 360 B with all indices stored), written by ibv_stencil_set and read by
 * every interpolation and spreading.
 *
 * The sums are the ones of gather and scatter above, term by term and in the
 * same order, so the stored path and the one-shot path agree bitwise; what
 * changes is that the weights are computed once per position set (an axis's
 * two staggerings together, ibv_kernel_weights2), no thread computes them
 * twice, and the hot loops put two independent sums in the two lanes of an
 * SSE2 register. */
#include <stdlib.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
/* Loops over the kernel width are unrolled where the width is a constant
 * (the dispatch on W below instantiates each kernel width). */
#if defined(__GNUC__) && !defined(__clang__)
#define IBV_UNROLL _Pragma("GCC unroll 6")
#else
#define IBV_UNROLL
#endif
#if defined(__GNUC__)
#define IBV_INLINE static inline __attribute__((always_inline))
#else
#define IBV_INLINE static inline
#endif
/* The AVX2 sweeps (IBV_SIMD_AVX2, IBV_SIMD_FMA): GCC on x86-64 compiles them by a target
 * attribute for AVX2 and FMA, the rest of the library stays x86-64-v2, and they run only where
 * the CPU has both (ibv_kernel_has_avx2). ISO C contracts nothing: outside gather_fma, whose
 * intrinsics fuse on purpose, a product and a sum stay two roundings, as in the SSE code. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__SSE4_1__) && !defined(IBV_NO_AVX2)
#include <immintrin.h>
#define IBV_AVX2        1
#define IBV_AVX2_FN     static __attribute__((target("avx2,fma")))
#define IBV_AVX2_INLINE static inline __attribute__((always_inline, target("avx2,fma")))
#endif

enum { IBV_ST_NB = 8, IBV_ST_MASK = 6 }; /* ints per marker in base; base[6]: the flagged slots */
/* Markers ahead of the one in hand whose positions ibv_stencil_set_order prefetches (read in
 * cell order, the rows of X are scattered: without it a third of the pass waits on them). */
#ifndef IBV_ST_AHEAD
#define IBV_ST_AHEAD 16
#endif
#if defined(__GNUC__)
#define IBV_PREFETCH(p) __builtin_prefetch(p)
#else
#define IBV_PREFETCH(p) ((void)(p))
#endif

struct ibv_stencil {
  ibv_grid g;
  ibv_kernel k;
  size_t cap, nm;
  double *w;   /* cap x 6 x W signed weights */
  int *base;   /* cap x 8: first stored index of each slot; [6] bit s: slot s not consecutive */
  int *idx;    /* cap x 6 x W stored indices, written for the flagged slots only */
  int threads; /* OpenMP threads of the operators (ibv_stencil_set_threads) */
  int simd;    /* IBV_SIMD_SSE or IBV_SIMD_AVX2 (ibv_stencil_set_simd) */
};

/* Below this many markers the operators run on one thread. Measured on the
 * shared 2-core machine (load 9, /tmp-style microbenchmark: set + spread +
 * interp of random markers on 48x48x96, best of 7, 1 against 2 threads):
 * 2 threads lost below 8192 markers with either OMP_WAIT_POLICY and won
 * (1.0-1.5x) from 16384 on; on idle cores the crossover is far lower (a
 * region costs microseconds, a marker about 0.5 us), but the machine is
 * never idle, so the cut-off stays at 16384. */
#ifndef IBV_STENCIL_CUTOFF
#define IBV_STENCIL_CUTOFF 16384
#endif
size_t ibv_stencil_thread_cutoff(void) { return IBV_STENCIL_CUTOFF; }
void ibv_stencil_set_threads(ibv_stencil *st, int threads) { st->threads = threads > 1 ? threads : 1; }

int ibv_stencil_set_simd(ibv_stencil *st, int simd) {
  if (simd == IBV_SIMD_FMA && ibv_kernel_has_fma() && st->k.width >= 4) /* gather_fma: 4 points a row */
    st->simd = IBV_SIMD_FMA;
  else
    st->simd = simd != IBV_SIMD_SSE && ibv_kernel_has_avx2() ? IBV_SIMD_AVX2 : IBV_SIMD_SSE;
  return st->simd;
}

void ibv_stencil_free(ibv_stencil *st) {
  if (!st) return;
  free(st->w);
  free(st->base);
  free(st->idx);
  free(st);
}

int ibv_stencil_create(ibv_stencil **out, const ibv_grid *g, const ibv_kernel *k, size_t capacity, ibv_err *err) {
  *out = NULL;
  if (!g || !k) return ibv_fail(err, IBV_EINPUT, "stencil: null argument");
  ibv_stencil *st = calloc(1, sizeof *st);
  if (!st) return ibv_fail(err, IBV_ENOMEM, "stencil: out of memory");
  st->g = *g;
  st->k = *k;
  st->cap = capacity;
  st->simd = ibv_kernel_has_avx2() ? IBV_SIMD_AVX2 : IBV_SIMD_SSE;
#ifdef _OPENMP
  st->threads = omp_get_max_threads();
#else
  st->threads = 1;
#endif
  size_t cap = capacity > 0 ? capacity : 1, per = 6 * (size_t)k->width * cap;
  st->w = malloc(per * sizeof(double));
  st->idx = malloc(per * sizeof(int));
  st->base = malloc(IBV_ST_NB * cap * sizeof(int));
  if (!st->w || !st->idx || !st->base) {
    ibv_stencil_free(st);
    return ibv_fail(err, IBV_ENOMEM, "stencil: out of memory for %zu markers", capacity);
  }
  *out = st;
  return IBV_OK;
}

/* The six slots of one marker: the shifts s[slot] of each axis's cell-centred (nrm 0)
 * and face (nrm 1) stencils, as axis_stencil computes them. */
IBV_INLINE void marker_shifts(const ibv_grid *g, const double *x, double s[6]) {
  for (int a = 0; a < 3; a++) {
    const double q = (x[a] - g->lo[a]) / g->h;
    s[2 * a] = q - 0.5;
    s[2 * a + 1] = q - 0.0;
    if (g->periodic[a]) {
      const double n = g->n[a];
      for (int nrm = 0; nrm < 2; nrm++) s[2 * a + nrm] -= n * floor(s[2 * a + nrm] / n);
    }
  }
}

/* With the raw weights w and first indices of the six slots in place: the stored
 * indices, the reflection signs and the flags, as axis_stencil. */
IBV_INLINE void marker_slots(const ibv_grid *g, int W, const int first[6], double *w, int *base, int *idx) {
  int mask = 0;
  for (int slot = 0; slot < 6; slot++) {
    const int a = slot / 2, nrm = slot % 2, n = g->n[a], per = g->periodic[a], lo = nrm && !per ? 1 : 0;
    base[slot] = first[slot];
    if (first[slot] >= lo && first[slot] + W - 1 <= n - 1) continue; /* stored points, sign +1 */
    double *ws = w + slot * W;
    int *is = idx + slot * W, consecutive = 1;
    for (int o = 0; o < W; o++) {
      int sg;
      is[o] = map_index(first[slot] + o, n, per, nrm, &sg);
      ws[o] = sg * ws[o];
      consecutive &= is[o] == is[0] + o;
    }
    base[slot] = is[0];
    if (!consecutive) mask |= 1 << slot;
  }
  base[IBV_ST_MASK] = mask;
}

/* One marker: the two staggerings of an axis from one ibv_kernel_weights2 call. */
static void set_marker(const ibv_grid *g, const ibv_kernel *k, int W, const double *x, double *w, int *base, int *idx) {
  double s[6];
  int first[6];
  marker_shifts(g, x, s);
  for (int a = 0; a < 3; a++) ibv_kernel_weights2(k, s + 2 * a, first + 2 * a, w + 2 * a * W, w + (2 * a + 1) * W);
  marker_slots(g, W, first, w, base, idx);
}

/* Two markers m and m + 1 (AVX2): their twelve slots in three ibv_kernel_weights4 calls. */
static void set_marker_pair(const ibv_grid *g, const ibv_kernel *k, int W, const double *x0, const double *x1,
                            double *w, int *base, int *idx) {
  double s[12];
  int first[12];
  marker_shifts(g, x0, s);
  marker_shifts(g, x1, s + 6);
  double *wp[12];
  for (int j = 0; j < 12; j++) wp[j] = w + (size_t)j * W; /* slot j % 6 of marker j / 6: 6 W doubles a marker */
  for (int j = 0; j < 12; j += 4) ibv_kernel_weights4(k, 1, s + j, first + j, wp + j);
  marker_slots(g, W, first, w, base, idx);
  marker_slots(g, W, first + 6, w + 6 * W, base + IBV_ST_NB, idx + 6 * W);
}

/* The weights of every marker, each checked as it is read (check_markers' conditions,
 * folded into the one pass over the positions; the message comes from a second pass,
 * only when a marker is bad, and then the workspace holds no position set). */
int ibv_stencil_set_order(ibv_stencil *st, size_t nm, const double *X, const size_t *order, ibv_err *err) {
  if (nm > st->cap || (nm > 0 && !X)) {
    st->nm = 0; /* a refusal leaves no position set (spread.h) */
    if (nm > st->cap) return ibv_fail(err, IBV_EINPUT, "stencil: %zu markers, capacity %zu", nm, st->cap);
    return ibv_fail(err, IBV_EINPUT, "marker positions missing");
  }
  const ibv_grid *g = &st->g;
  const ibv_kernel *k = &st->k;
  const size_t W = (size_t)k->width;
  int ok = 1;
  if (st->simd != IBV_SIMD_SSE && k->id == IBV_KERNEL_IB5) {
    const size_t np = nm / 2;
#pragma omp parallel for schedule(static) num_threads(st->threads) reduction(& : ok) if (nm >= IBV_STENCIL_CUTOFF && \
                                                                                            st->threads > 1)
    for (size_t j = 0; j < np; j++) {
      const size_t m = 2 * j;
      if (order && m + IBV_ST_AHEAD + 1 < nm) { /* rows of X in cell order: fetch ahead, not on use */
        IBV_PREFETCH(X + 3 * order[m + IBV_ST_AHEAD]);
        IBV_PREFETCH(X + 3 * order[m + IBV_ST_AHEAD + 1]);
      }
      const double *x0 = marker_row(X, order, m), *x1 = marker_row(X, order, m + 1);
      if (!(marker_ok(g, x0) & marker_ok(g, x1))) { /* no weights of a bad position (its indices could overflow) */
        ok = 0;
        continue;
      }
      set_marker_pair(g, k, (int)W, x0, x1, st->w + 6 * W * m, st->base + IBV_ST_NB * m, st->idx + 6 * W * m);
    }
    if (nm % 2) {
      const size_t m = nm - 1;
      const double *x = marker_row(X, order, m);
      ok &= marker_ok(g, x);
      if (ok) set_marker(g, k, (int)W, x, st->w + 6 * W * m, st->base + IBV_ST_NB * m, st->idx + 6 * W * m);
    }
  } else {
#pragma omp parallel for schedule(static) num_threads(st->threads) reduction(& : ok) if (nm >= IBV_STENCIL_CUTOFF && \
                                                                                            st->threads > 1)
    for (size_t m = 0; m < nm; m++) {
      if (order && m + IBV_ST_AHEAD < nm) IBV_PREFETCH(X + 3 * order[m + IBV_ST_AHEAD]);
      const double *x = marker_row(X, order, m);
      if (!marker_ok(g, x)) {
        ok = 0;
        continue;
      }
      set_marker(g, k, (int)W, x, st->w + 6 * W * m, st->base + IBV_ST_NB * m, st->idx + 6 * W * m);
    }
  }
  if (!ok) {
    st->nm = 0;
    int rc = check_markers_order(g, nm, X, order, err);
    return rc ? rc : ibv_fail(err, IBV_EINPUT, "stencil: a marker is outside the box");
  }
  st->nm = nm;
  return IBV_OK;
}

int ibv_stencil_set(ibv_stencil *st, size_t nm, const double *X, ibv_err *err) {
  return ibv_stencil_set_order(st, nm, X, NULL, err);
}

/* The W stored indices of one slot: consecutive from base, or the side table's. */
IBV_INLINE void slot_indices(int W, const int *base, const int *idx, int slot, int *out) {
  if (base[IBV_ST_MASK] >> slot & 1) {
    for (int o = 0; o < W; o++) out[o] = idx[slot * W + o];
  } else {
    IBV_UNROLL
    for (int o = 0; o < W; o++) out[o] = base[slot] + o;
  }
}

/* gather() with the stored weights: for each pair of z planes q, q+1 the two
 * planes' sums go through the two lanes of one SSE2 register (a lane sums
 * over x for each row p, then over y, in gather()'s order), and the planes
 * are added over z as gather() does, skipping a plane of weight 0; so the
 * result is bitwise gather()'s. Where the x indices are consecutive (cx) the
 * two rows' values are read two at a time and transposed into the lanes. */
IBV_INLINE double gather_st(size_t n0, size_t n01, int W, const double *u, const double *wx, const int *ix, int cx,
                            const double *wy, const int *iy, const double *wz, const int *iz) {
  double sum = 0.0;
#if defined(__SSE2__)
  __m128d vwx[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int o = 0; o < W; o++) vwx[o] = _mm_set1_pd(wx[o]);
#endif
  IBV_UNROLL
  for (int q = 0; q < W; q++) {
    if (wz[q] == 0.0) continue;
    const double *plane = u + n01 * (size_t)iz[q];
    double s2 = 0.0;
    int p = 0;
#if defined(__SSE2__)
    IBV_UNROLL
    for (; p + 1 < W; p += 2) {
      const double *ra = plane + n0 * (size_t)iy[p], *rb = plane + n0 * (size_t)iy[p + 1];
      __m128d s1 = _mm_setzero_pd();
      if (cx) {
        ra += ix[0];
        rb += ix[0];
        int o = 0;
        IBV_UNROLL
        for (; o + 1 < W; o += 2) { /* [ra[o], ra[o+1]], [rb[o], rb[o+1]] -> [ra[o], rb[o]], [ra[o+1], rb[o+1]] */
          __m128d va = _mm_loadu_pd(ra + o), vb = _mm_loadu_pd(rb + o);
          s1 = _mm_add_pd(s1, _mm_mul_pd(vwx[o], _mm_unpacklo_pd(va, vb)));
          s1 = _mm_add_pd(s1, _mm_mul_pd(vwx[o + 1], _mm_unpackhi_pd(va, vb)));
        }
        if (o < W) s1 = _mm_add_pd(s1, _mm_mul_pd(vwx[o], _mm_loadh_pd(_mm_load_sd(ra + o), rb + o)));
      } else {
        IBV_UNROLL
        for (int o = 0; o < W; o++)
          s1 = _mm_add_pd(s1, _mm_mul_pd(vwx[o], _mm_loadh_pd(_mm_load_sd(ra + ix[o]), rb + ix[o])));
      }
      s2 += wy[p] * _mm_cvtsd_f64(s1);
      s2 += wy[p + 1] * _mm_cvtsd_f64(_mm_unpackhi_pd(s1, s1));
    }
#endif
    IBV_UNROLL
    for (; p < W; p++) {
      const double *row = plane + n0 * (size_t)iy[p];
      double s1 = 0.0;
      if (cx) {
        row += ix[0];
        IBV_UNROLL
        for (int o = 0; o < W; o++) s1 += wx[o] * row[o];
      } else {
        IBV_UNROLL
        for (int o = 0; o < W; o++) s1 += wx[o] * row[ix[o]];
      }
      s2 += wy[p] * s1;
    }
    sum += wz[q] * s2;
  }
  return sum;
}

/* Slots of component c: x, y, z each cell-centred except along c's own axis. */
#define SLOT(c, a) (2 * (a) + ((c) == (a)))

IBV_INLINE void interp_marker(const ibv_stencil *st, int W, const size_t n0[3], const size_t n01[3],
                              const double *const u[3], size_t m, double *U) {
  const double *w = st->w + 6 * (size_t)W * m;
  const int *base = st->base + IBV_ST_NB * m, *idx = st->idx + 6 * (size_t)W * m;
  for (int c = 0; c < 3; c++) {
    int ix[IBV_KERNEL_MAXW], iy[IBV_KERNEL_MAXW], iz[IBV_KERNEL_MAXW];
    const int sx = SLOT(c, 0), sy = SLOT(c, 1), sz = SLOT(c, 2);
    slot_indices(W, base, idx, sx, ix);
    slot_indices(W, base, idx, sy, iy);
    slot_indices(W, base, idx, sz, iz);
    int cx = !(base[IBV_ST_MASK] >> sx & 1);
    U[3 * m + (size_t)c] = gather_st(n0[c], n01[c], W, u[c], w + sx * W, ix, cx, w + sy * W, iy, w + sz * W, iz);
  }
}

/* The AVX2 interpolation (IBV_SIMD_AVX2). gather_st's sums again, four at a time. A row
 * sum (z plane q, y row p, over x from 0, o = 0 .. W-1, a product then a sum: no fused
 * multiply-add) of four rows a, b, c, d goes through the four lanes of one register; two
 * columns of the four rows are two registers [a_o a_o+1 | c_o c_o+1], [b_o b_o+1 |
 * d_o d_o+1] (128-bit loads) and their in-lane unpacks, one shuffle a column.
 * Four planes q0 .. q0+3 at a time, the lanes are the planes: for each y row p the four
 * planes' rows, and the sums over y, s2 += w_y[p] s1 in the order of p, stay in the lanes.
 * The rows of the planes left over (W = 5: the fifth) go four to a register in the
 * order q, p and are added over y one by one. Then the planes are added over z in order,
 * skipping a plane of weight 0 (its rows, stored points all, are read but not used). Every
 * sum is gather_st's, term by term: the result is bitwise gather_st's and gather()'s. */
#ifdef IBV_AVX2
IBV_AVX2_INLINE __m256d rows4(int W, const __m256d *vwx, const double *a, const double *b, const double *c,
                              const double *d) {
  __m256d acc = _mm256_setzero_pd();
  int o = 0;
  IBV_UNROLL
  for (; o + 1 < W; o += 2) {
    __m256d ac = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(a + o)), _mm_loadu_pd(c + o), 1);
    __m256d bd = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(b + o)), _mm_loadu_pd(d + o), 1);
    acc = _mm256_add_pd(acc, _mm256_mul_pd(vwx[o], _mm256_unpacklo_pd(ac, bd)));
    acc = _mm256_add_pd(acc, _mm256_mul_pd(vwx[o + 1], _mm256_unpackhi_pd(ac, bd)));
  }
  if (o < W) { /* the last column (odd W), from the pairs at o - 1 */
    __m256d ac = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(a + o - 1)), _mm_loadu_pd(c + o - 1), 1);
    __m256d bd = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(b + o - 1)), _mm_loadu_pd(d + o - 1), 1);
    acc = _mm256_add_pd(acc, _mm256_mul_pd(vwx[o], _mm256_unpackhi_pd(ac, bd)));
  }
  return acc;
}

IBV_AVX2_INLINE double gather_avx2(size_t n0, size_t n01, int W, const double *u, const double *wx, const int *ix0,
                                   const double *wy, const int *iy, const double *wz, const int *iz) {
  const double *pl[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int q = 0; q < W; q++) pl[q] = u + n01 * (size_t)iz[q] + (size_t)ix0[0];
  size_t ry[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int p = 0; p < W; p++) ry[p] = n0 * (size_t)iy[p];
  __m256d vwx[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int o = 0; o < W; o++) vwx[o] = _mm256_set1_pd(wx[o]);
  double s2[IBV_KERNEL_MAXW + 3];
  int q0 = 0;
  IBV_UNROLL
  for (; q0 + 3 < W; q0 += 4) { /* planes q0 .. q0+3 in the lanes */
    __m256d v2 = _mm256_setzero_pd();
    IBV_UNROLL
    for (int p = 0; p < W; p++) {
      __m256d s1 = rows4(W, vwx, pl[q0] + ry[p], pl[q0 + 1] + ry[p], pl[q0 + 2] + ry[p], pl[q0 + 3] + ry[p]);
      v2 = _mm256_add_pd(v2, _mm256_mul_pd(_mm256_set1_pd(wy[p]), s1));
    }
    _mm256_storeu_pd(s2 + q0, v2);
  }
  if (q0 < W) { /* the planes left over: their rows (q, p) four to a register, then over y */
    const double *rp[4 * IBV_KERNEL_MAXW];
    double s1[4 * IBV_KERNEL_MAXW + 3];
    const int L = (W - q0) * W;
    IBV_UNROLL
    for (int q = q0; q < W; q++) IBV_UNROLL
    for (int p = 0; p < W; p++) rp[(q - q0) * W + p] = pl[q] + ry[p];
    int r = 0;
    IBV_UNROLL
    for (; r + 3 < L; r += 4) _mm256_storeu_pd(s1 + r, rows4(W, vwx, rp[r], rp[r + 1], rp[r + 2], rp[r + 3]));
    IBV_UNROLL
    for (; r < L; r++) {
      double t = 0.0;
      IBV_UNROLL
      for (int o = 0; o < W; o++) t += wx[o] * rp[r][o];
      s1[r] = t;
    }
    IBV_UNROLL
    for (int q = q0; q < W; q++) {
      double t = 0.0;
      IBV_UNROLL
      for (int p = 0; p < W; p++) t += wy[p] * s1[(q - q0) * W + p];
      s2[q] = t;
    }
  }
  double sum = 0.0;
  IBV_UNROLL
  for (int q = 0; q < W; q++)
    if (wz[q] != 0.0) sum += wz[q] * s2[q];
  return sum;
}

/* The fused interpolation (IBV_SIMD_FMA: asked for here, ibv_fsi's default): the same value in
 * another order. With the x indices consecutive, the four x points 0..3 of a row are one
 * register (the points from 4 on, one at a time): each z plane q sums its rows over y first, S_q(x) = sum_p w_y[p]
 * u(x, p, q), in fused multiply-adds, the planes are added over z, T(x) = sum_q w_z[q]
 * S_q(x), and last the sum over x, sum_o w_x[o] T(o). A third of gather_st's instructions
 * and no shuffles; each product and sum is rounded once rather than twice and the order
 * differs, so the result agrees with the others to round-off, not bitwise
 * (tests/test_spread.c bounds the difference). */
IBV_AVX2_INLINE double gather_fma(size_t n0, size_t n01, int W, const double *u, const double *wx, int ix0,
                                 const double *wy, const int *iy, const double *wz, const int *iz) {
  size_t ry[IBV_KERNEL_MAXW];
  __m256d vwy[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int p = 0; p < W; p++) {
    ry[p] = n0 * (size_t)iy[p] + (size_t)ix0;
    vwy[p] = _mm256_set1_pd(wy[p]);
  }
  __m256d t4 = _mm256_setzero_pd();
  double t1[2] = {0.0, 0.0}; /* x points 4 and 5 */
  IBV_UNROLL
  for (int q = 0; q < W; q++) {
    if (wz[q] == 0.0) continue;
    const double *plane = u + n01 * (size_t)iz[q];
    __m256d s4 = _mm256_setzero_pd();
    double s1[2] = {0.0, 0.0};
    IBV_UNROLL
    for (int p = 0; p < W; p++) {
      const double *row = plane + ry[p];
      s4 = _mm256_fmadd_pd(vwy[p], _mm256_loadu_pd(row), s4);
      IBV_UNROLL
      for (int o = 4; o < W; o++) s1[o - 4] = fma(wy[p], row[o], s1[o - 4]);
    }
    t4 = _mm256_fmadd_pd(_mm256_set1_pd(wz[q]), s4, t4);
    IBV_UNROLL
    for (int o = 4; o < W; o++) t1[o - 4] = fma(wz[q], s1[o - 4], t1[o - 4]);
  }
  double t[4];
  _mm256_storeu_pd(t, _mm256_mul_pd(t4, _mm256_loadu_pd(wx)));
  double sum = (t[0] + t[1]) + (t[2] + t[3]);
  IBV_UNROLL
  for (int o = 4; o < W; o++) sum = fma(wx[o], t1[o - 4], sum);
  return sum;
}

/* One marker's three components; fused: gather_fma (W >= 4), else gather_avx2. */
IBV_AVX2_INLINE void interp_marker_avx2(const ibv_stencil *st, int W, int fused, const size_t n0[3],
                                        const size_t n01[3], const double *const u[3], size_t m, double *U) {
  const double *w = st->w + 6 * (size_t)W * m;
  const int *base = st->base + IBV_ST_NB * m, *idx = st->idx + 6 * (size_t)W * m;
  for (int c = 0; c < 3; c++) {
    int ix[IBV_KERNEL_MAXW], iy[IBV_KERNEL_MAXW], iz[IBV_KERNEL_MAXW];
    const int sx = SLOT(c, 0), sy = SLOT(c, 1), sz = SLOT(c, 2);
    slot_indices(W, base, idx, sx, ix);
    slot_indices(W, base, idx, sy, iy);
    slot_indices(W, base, idx, sz, iz);
    if (base[IBV_ST_MASK] >> sx & 1)
      U[3 * m + (size_t)c] = gather_st(n0[c], n01[c], W, u[c], w + sx * W, ix, 0, w + sy * W, iy, w + sz * W, iz);
    else if (fused)
      U[3 * m + (size_t)c] = gather_fma(n0[c], n01[c], W, u[c], w + sx * W, ix[0], w + sy * W, iy, w + sz * W, iz);
    else
      U[3 * m + (size_t)c] = gather_avx2(n0[c], n01[c], W, u[c], w + sx * W, ix, w + sy * W, iy, w + sz * W, iz);
  }
}

IBV_AVX2_FN void interp_avx2(const ibv_stencil *st, int fused, const size_t n0[3], const size_t n01[3],
                             const double *const u[3], double *U) {
  const int W = st->k.width;
  const size_t nm = st->nm;
#pragma omp parallel for schedule(static) num_threads(st->threads) if (nm >= IBV_STENCIL_CUTOFF && st->threads > 1)
  for (size_t m = 0; m < nm; m++) {
    switch (W) {
      case 5: interp_marker_avx2(st, 5, fused, n0, n01, u, m, U); break;
      case 4: interp_marker_avx2(st, 4, fused, n0, n01, u, m, U); break;
      case 6: interp_marker_avx2(st, 6, fused, n0, n01, u, m, U); break;
      default: interp_marker_avx2(st, 3, 0, n0, n01, u, m, U); break; /* gather_fma reads 4 points a row */
    }
  }
}
#endif

void ibv_stencil_interp(const ibv_stencil *st, const double *const u[3], double *U) {
  const ibv_grid *g = &st->g;
  const int W = st->k.width;
  const size_t nm = st->nm;
  size_t n0[3], n01[3];
  for (int c = 0; c < 3; c++) {
    n0[c] = (size_t)ibv_grid_count(g, c, 0);
    n01[c] = n0[c] * (size_t)ibv_grid_count(g, c, 1);
  }
#ifdef IBV_AVX2
  if (st->simd != IBV_SIMD_SSE) {
    interp_avx2(st, st->simd == IBV_SIMD_FMA, n0, n01, u, U);
    return;
  }
#endif
#pragma omp parallel for schedule(static) num_threads(st->threads) if (nm >= IBV_STENCIL_CUTOFF && st->threads > 1)
  for (size_t m = 0; m < nm; m++) {
    switch (W) { /* a constant width for each instance of interp_marker */
      case 5: interp_marker(st, 5, n0, n01, u, m, U); break;
      case 4: interp_marker(st, 4, n0, n01, u, m, U); break;
      case 6: interp_marker(st, 6, n0, n01, u, m, U); break;
      default: interp_marker(st, 3, n0, n01, u, m, U); break; /* widths are 3 .. 6 (kernel.h) */
    }
  }
}

/* scatter() with stored weights, in scatter()'s loop order (y rows, z planes,
 * x); where the x indices are consecutive two neighbouring points are updated
 * by one SSE2 operation. Every point receives the same additions in the same
 * order as in scatter(), so the sums are bitwise scatter()'s. */
IBV_INLINE void scatter_st(size_t n0, size_t n01, int W, double *f, double val, const double *swx, const int *ix,
                           int cx, const double *wy, const int *iy, const double *wz, const int *iz, int jlo, int jhi) {
  double wx[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int o = 0; o < W; o++) wx[o] = swx[o] * val;
  IBV_UNROLL
  for (int p = 0; p < W; p++) {
    if (wy[p] == 0.0 || iy[p] < jlo || iy[p] >= jhi) continue;
    double *line = f + n0 * (size_t)iy[p];
    IBV_UNROLL
    for (int q = 0; q < W; q++) {
      double wyz = wy[p] * wz[q];
      if (wyz == 0.0) continue;
      double *row = line + n01 * (size_t)iz[q];
      if (cx) {
        double *r = row + ix[0];
        int o = 0;
#if defined(__SSE2__)
        __m128d vw = _mm_set1_pd(wyz);
        IBV_UNROLL
        for (; o + 1 < W; o += 2) {
          __m128d t = _mm_mul_pd(_mm_loadu_pd(wx + o), vw);
          _mm_storeu_pd(r + o, _mm_add_pd(_mm_loadu_pd(r + o), t));
        }
#endif
        IBV_UNROLL
        for (; o < W; o++) r[o] += wx[o] * wyz;
      } else {
        IBV_UNROLL
        for (int o = 0; o < W; o++) row[ix[o]] += wx[o] * wyz;
      }
    }
  }
}

/* No y row of the stencil among this thread's rows [jlo, jhi). */
IBV_INLINE int rows_miss(int W, const int *iy, int jlo, int jhi) {
  for (int p = 0; p < W; p++)
    if (iy[p] >= jlo && iy[p] < jhi) return 0;
  return 1;
}

IBV_INLINE void spread_marker(const ibv_stencil *st, int W, const size_t n0[3], const size_t n01[3], const double *F,
                              double inv_h3, const int jlo[3], const int jhi[3], size_t m, double *const f[3]) {
  const double *w = st->w + 6 * (size_t)W * m;
  const int *base = st->base + IBV_ST_NB * m, *idx = st->idx + 6 * (size_t)W * m;
  for (int c = 0; c < 3; c++) {
    int ix[IBV_KERNEL_MAXW], iy[IBV_KERNEL_MAXW], iz[IBV_KERNEL_MAXW];
    const int sx = SLOT(c, 0), sy = SLOT(c, 1), sz = SLOT(c, 2);
    slot_indices(W, base, idx, sy, iy);
    if (rows_miss(W, iy, jlo[c], jhi[c])) continue;
    slot_indices(W, base, idx, sx, ix);
    slot_indices(W, base, idx, sz, iz);
    int cx = !(base[IBV_ST_MASK] >> sx & 1);
    scatter_st(n0[c], n01[c], W, f[c], F[3 * m + (size_t)c] * inv_h3, w + sx * W, ix, cx, w + sy * W, iy, w + sz * W,
               iz, jlo[c], jhi[c]);
  }
}

/* The AVX2 spreading (IBV_SIMD_AVX2): scatter_st with four neighbouring x points in one
 * operation (a product, then a sum), the rest one at a time; every point receives the
 * same additions in the same order, so the sums are bitwise scatter_st's. */
#ifdef IBV_AVX2
IBV_AVX2_INLINE void scatter_avx2(size_t n0, size_t n01, int W, double *f, double val, const double *swx, int ix0,
                                  const double *wy, const int *iy, const double *wz, const int *iz, int jlo, int jhi) {
  double wx[IBV_KERNEL_MAXW];
  IBV_UNROLL
  for (int o = 0; o < W; o++) wx[o] = swx[o] * val;
  const __m256d vx = W >= 4 ? _mm256_loadu_pd(wx) : _mm256_setzero_pd(); /* x points 0..3 */
  IBV_UNROLL
  for (int p = 0; p < W; p++) {
    if (wy[p] == 0.0 || iy[p] < jlo || iy[p] >= jhi) continue;
    double *line = f + n0 * (size_t)iy[p] + (size_t)ix0;
    IBV_UNROLL
    for (int q = 0; q < W; q++) {
      double wyz = wy[p] * wz[q];
      if (wyz == 0.0) continue;
      double *r = line + n01 * (size_t)iz[q];
      int o = 0;
      if (W >= 4) {
        _mm256_storeu_pd(r, _mm256_add_pd(_mm256_loadu_pd(r), _mm256_mul_pd(vx, _mm256_set1_pd(wyz))));
        o = 4;
      }
      IBV_UNROLL
      for (; o < W; o++) r[o] += wx[o] * wyz;
    }
  }
}

IBV_AVX2_INLINE void spread_marker_avx2(const ibv_stencil *st, int W, const size_t n0[3], const size_t n01[3],
                                        const double *F, double inv_h3, const int jlo[3], const int jhi[3], size_t m,
                                        double *const f[3]) {
  const double *w = st->w + 6 * (size_t)W * m;
  const int *base = st->base + IBV_ST_NB * m, *idx = st->idx + 6 * (size_t)W * m;
  for (int c = 0; c < 3; c++) {
    int ix[IBV_KERNEL_MAXW], iy[IBV_KERNEL_MAXW], iz[IBV_KERNEL_MAXW];
    const int sx = SLOT(c, 0), sy = SLOT(c, 1), sz = SLOT(c, 2);
    slot_indices(W, base, idx, sy, iy);
    if (rows_miss(W, iy, jlo[c], jhi[c])) continue;
    slot_indices(W, base, idx, sx, ix);
    slot_indices(W, base, idx, sz, iz);
    const double val = F[3 * m + (size_t)c] * inv_h3;
    if (W >= 4 && !(base[IBV_ST_MASK] >> sx & 1))
      scatter_avx2(n0[c], n01[c], W, f[c], val, w + sx * W, ix[0], w + sy * W, iy, w + sz * W, iz, jlo[c], jhi[c]);
    else
      scatter_st(n0[c], n01[c], W, f[c], val, w + sx * W, ix, !(base[IBV_ST_MASK] >> sx & 1), w + sy * W, iy,
                 w + sz * W, iz, jlo[c], jhi[c]);
  }
}

IBV_AVX2_FN void spread_avx2(const ibv_stencil *st, const size_t n0[3], const size_t n01[3], const double *F,
                             double inv_h3, const int jlo[3], const int jhi[3], double *const f[3]) {
  const int W = st->k.width;
  for (size_t m = 0; m < st->nm; m++) {
    switch (W) {
      case 5: spread_marker_avx2(st, 5, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
      case 4: spread_marker_avx2(st, 4, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
      case 6: spread_marker_avx2(st, 6, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
      default: spread_marker_avx2(st, 3, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
    }
  }
}
#endif

void ibv_stencil_spread(const ibv_stencil *st, const double *F, double *const f[3]) {
  const ibv_grid *g = &st->g;
  const int W = st->k.width;
  const size_t nm = st->nm;
  const double inv_h3 = 1.0 / (g->h * g->h * g->h);
  size_t n0[3], n01[3];
  int ny[3];
  for (int c = 0; c < 3; c++) {
    n0[c] = (size_t)ibv_grid_count(g, c, 0);
    ny[c] = ibv_grid_count(g, c, 1);
    n01[c] = n0[c] * (size_t)ny[c];
  }
#pragma omp parallel num_threads(st->threads) if (nm >= IBV_STENCIL_CUTOFF && st->threads > 1)
  {
    int nth = 1, tid = 0;
#ifdef _OPENMP
    nth = omp_get_num_threads();
    tid = omp_get_thread_num();
#endif
    int jlo[3], jhi[3];
    for (int c = 0; c < 3; c++) {
      jlo[c] = (int)((long)ny[c] * tid / nth);
      jhi[c] = (int)((long)ny[c] * (tid + 1) / nth);
    }
#ifdef IBV_AVX2
    if (st->simd != IBV_SIMD_SSE)
      spread_avx2(st, n0, n01, F, inv_h3, jlo, jhi, f);
    else
#endif
      for (size_t m = 0; m < nm; m++) {
        switch (W) {
          case 5: spread_marker(st, 5, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
          case 4: spread_marker(st, 4, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
          case 6: spread_marker(st, 6, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
          default: spread_marker(st, 3, n0, n01, F, inv_h3, jlo, jhi, m, f); break;
        }
      }
  }
}
