/* grid.c -- validation of the staggered grid of grid.h. */
#include "base/grid.h"

int ibv_grid_init(ibv_grid *g, const int n[3], double h, const double lo[3], const int periodic[3], ibv_err *err) {
  if (!(h > 0)) return ibv_fail(err, IBV_EINPUT, "grid: cell width h = %g must be > 0", h);
  for (int a = 0; a < 3; a++) {
    if (n[a] < 1) return ibv_fail(err, IBV_EINPUT, "grid: axis %d has %d cells, expected >= 1", a, n[a]);
    if (!periodic[a] && n[a] < 2) return ibv_fail(err, IBV_EINPUT, "grid: wall-bounded axis %d needs >= 2 cells", a);
    g->n[a] = n[a];
    g->lo[a] = lo[a];
    g->periodic[a] = periodic[a] ? 1 : 0;
  }
  g->h = h;
  return IBV_OK;
}
