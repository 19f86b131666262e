/* grid.h -- the uniform staggered (MAC) grid on a box.
 *
 * A box [lo, lo + n*h] in each axis a = 0,1,2 (x,y,z), cubic cells of width h.
 * Each axis is either periodic or bounded by two no-slip walls.
 *
 * Staggering:
 *   pressure p(i,j,k)  at the cell centre   lo + (i+1/2, j+1/2, k+1/2) h
 *   velocity u_c       (component c) on the faces normal to axis c: along
 *                      axis c at lo_c + i_c h, along the others at cell centres.
 *
 * Storage (x fastest):  index = i + m0*(j + m1*k), with (m0,m1,m2) the counts
 * returned by ibv_grid_count(). Along its own axis component c has
 *   n_c     faces i_c = 0 .. n_c-1           when that axis is periodic
 *           (face n_c is face 0 again), and
 *   n_c + 1 faces i_c = 0 .. n_c             when that axis has walls; the two
 *           wall faces i_c = 0 and i_c = n_c are stored and always hold 0
 *           (no normal flow through a wall).
 * Along the other axes it has n cells. Cell-centred fields (component
 * IBV_CELL) have n cells along every axis.
 *
 * Units: cm. */
#ifndef IBV_GRID_H
#define IBV_GRID_H
#include <stddef.h>

#include "base/ibv.h"

enum { IBV_CELL = 3 }; /* "component" index of cell-centred fields */

typedef struct ibv_grid {
  int n[3];        /* cells per axis */
  double h;        /* cell width, cm */
  double lo[3];    /* lower corner of the box, cm */
  int periodic[3]; /* 1: periodic axis, 0: no-slip walls at both ends */
} ibv_grid;

/* Fill g; fails on non-positive counts or width, and on a wall-bounded axis of one cell. */
int ibv_grid_init(ibv_grid *g, const int n[3], double h, const double lo[3], const int periodic[3], ibv_err *err);

/* Number of stored points of component c (0,1,2 faces; IBV_CELL centres) along axis a. */
static inline int ibv_grid_count(const ibv_grid *g, int c, int a) {
  return (c == a && !g->periodic[a]) ? g->n[a] + 1 : g->n[a];
}

/* Total stored points of component c. */
static inline size_t ibv_grid_size(const ibv_grid *g, int c) {
  return (size_t)ibv_grid_count(g, c, 0) * (size_t)ibv_grid_count(g, c, 1) * (size_t)ibv_grid_count(g, c, 2);
}

/* Linear index of point (i,j,k) of component c. */
static inline size_t ibv_grid_index(const ibv_grid *g, int c, int i, int j, int k) {
  return (size_t)i + (size_t)ibv_grid_count(g, c, 0) * ((size_t)j + (size_t)ibv_grid_count(g, c, 1) * (size_t)k);
}

/* Coordinate along axis a of point index i of component c. */
static inline double ibv_grid_coord(const ibv_grid *g, int c, int a, int i) {
  return g->lo[a] + ((c == a) ? (double)i : (double)i + 0.5) * g->h;
}
#endif
