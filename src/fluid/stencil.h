/* stencil.h -- library-internal: the 7-point Laplacian of one staggered field, row by row.
 *
 * Shared by fastsolve.c (ibv_fastsolve_apply) and fluid.c (the fused right-hand side). A row
 * is a line of constant (j, k) along x, the fastest index of grid.h. The boundary rule of
 * each axis is the one of fastsolve.h:
 *   IBV_AX_PERIODIC  the neighbour wraps around,
 *   IBV_AX_NEU       beyond a wall the neighbour is the point itself   (pressure),
 *   IBV_AX_DIR_CELL  beyond a wall the neighbour is minus the point    (tangential velocity),
 *   IBV_AX_DIR_FACE  the wall faces are stored and hold 0; the output there is 0
 *                    (velocity normal to its own wall axis).
 * Not part of the public API. */
#ifndef IBV_STENCIL_H
#define IBV_STENCIL_H
#include <stddef.h>

#include "base/grid.h"

enum { IBV_AX_PERIODIC, IBV_AX_NEU, IBV_AX_DIR_CELL, IBV_AX_DIR_FACE };

static inline int ibv_axis_kind(const ibv_grid *g, int c, int a) {
  if (g->periodic[a]) return IBV_AX_PERIODIC;
  if (c == IBV_CELL) return IBV_AX_NEU;
  return c == a ? IBV_AX_DIR_FACE : IBV_AX_DIR_CELL;
}

/* The two neighbour rows of row r along an outer axis: x_m = sm * m[i], x_p = sp * p[i]. */
typedef struct {
  const double *m, *p;
  double sm, sp;
} ibv_nbr;

/* Neighbours of row `row` (index r of cnt along an axis of the given kind, rows `stride`
 * apart). Returns 0 when the row itself is a wall row (DIR_FACE ends: output 0). */
static inline int ibv_nbr_rows(int kind, int r, int cnt, const double *row, ptrdiff_t stride, ibv_nbr *nb) {
  nb->sm = nb->sp = 1;
  if (kind == IBV_AX_PERIODIC) {
    nb->m = r > 0 ? row - stride : row + (ptrdiff_t)(cnt - 1) * stride;
    nb->p = r < cnt - 1 ? row + stride : row - (ptrdiff_t)(cnt - 1) * stride;
    return 1;
  }
  if (kind == IBV_AX_DIR_FACE) {
    if (r == 0 || r == cnt - 1) return 0;
    nb->m = row - stride; /* wall rows hold 0 */
    nb->p = row + stride;
    return 1;
  }
  double s = kind == IBV_AX_NEU ? 1.0 : -1.0;
  if (r > 0) {
    nb->m = row - stride;
  } else {
    nb->m = row;
    nb->sm = s;
  }
  if (r < cnt - 1) {
    nb->p = row + stride;
  } else {
    nb->p = row;
    nb->sp = s;
  }
  return 1;
}

/* y[i] = alpha x[i] + beta (L x)_i along one row of n points (x-axis kind kind0), given the
 * neighbour rows along y and z. */
static inline void ibv_lap_row(int kind0, int n, const double *x, const ibv_nbr *ny, const ibv_nbr *nz, double alpha,
                               double bh2, double *y) {
  const double *ym = ny->m, *yp = ny->p, *zm = nz->m, *zp = nz->p;
  const double sym = ny->sm, syp = ny->sp, szm = nz->sm, szp = nz->sp;
#define IBV_LAP_AT(i, xm, xp) \
  (alpha * x[i] + bh2 * ((xm) + (xp) + sym * ym[i] + syp * yp[i] + szm * zm[i] + szp * zp[i] - 6 * x[i]))
  if (n == 1) { /* periodic, one point: x neighbours are the point itself */
    y[0] = IBV_LAP_AT(0, x[0], x[0]);
    return;
  }
#pragma omp simd /* y is not x: lanes do the scalar operations in the scalar order */
  for (int i = 1; i < n - 1; i++) y[i] = IBV_LAP_AT(i, x[i - 1], x[i + 1]);
  switch (kind0) {
    case IBV_AX_PERIODIC:
      y[0] = IBV_LAP_AT(0, x[n - 1], x[1]);
      y[n - 1] = IBV_LAP_AT(n - 1, x[n - 2], x[0]);
      break;
    case IBV_AX_NEU:
      y[0] = IBV_LAP_AT(0, x[0], x[1]);
      y[n - 1] = IBV_LAP_AT(n - 1, x[n - 2], x[n - 1]);
      break;
    case IBV_AX_DIR_CELL:
      y[0] = IBV_LAP_AT(0, -x[0], x[1]);
      y[n - 1] = IBV_LAP_AT(n - 1, x[n - 2], -x[n - 1]);
      break;
    default: y[0] = y[n - 1] = 0; break;
  }
#undef IBV_LAP_AT
}
#endif
