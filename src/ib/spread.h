/* spread.h -- interpolation J and spreading S between the staggered grid and markers.
 *
 * With the regularised delta delta_h(x) = phi(x/h) phi(y/h) phi(z/h) / h^3
 * (kernel.h), applied on the grid of each velocity component c (grid.h):
 *
 *   interpolation  U_c(X_m) = (J u)_c = sum_i u_c(x_i) delta_h(x_i - X_m) h^3,
 *   spreading      f_c(x_i) = (S F)_c = sum_m F_c(X_m) delta_h(x_i - X_m),
 *
 * so U is a velocity (cm/s), F a force per marker (dyn) and f a force density
 * (dyn/cm^3). The two are adjoint:  sum_m F_m . (J u)_m = h^3 sum_i u_i . (S F)_i.
 *
 * The kernel sees an extended grid of every component:
 *   periodic axis  index i is stored at i mod count (so a slab with fewer
 *                  cells than the kernel support wraps onto itself, and
 *                  several kernel points may land on one stored point);
 *   wall axis      the extension is the odd reflection about each wall, the
 *                  ghost value consistent with no slip (u = 0 on the wall):
 *                    tangential (cell-centred) component, cells 0..n-1:
 *                      u(-1-i) = -u(i),  u(n+i) = -u(n-1-i);
 *                    normal component, faces 0..n:
 *                      u(-i) = -u(i),    u(n+i) = -u(n-i),
 *                  and the wall faces 0 and n carry no weight at all (they
 *                  hold 0). Reflections repeat for grids narrower than the
 *                  support. Spreading is the exact transpose: a kernel weight
 *                  landing on a ghost adds with the reflection's sign to its
 *                  image, and nothing is ever added to a wall face.
 * Hence a field linear across a wall and vanishing on it is interpolated
 * exactly, and away from walls every linear field is. Near a wall S does
 * not conserve the total force (the image carries the opposite sign); away
 * from walls sum_i (S F)_i h^3 = sum_m F_m.
 *
 * Markers: X and F are arrays of nm rows (x, y, z), row-major. Markers must
 * lie inside the box along every wall axis; along periodic axes a finite
 * position within 1e8 h of the box is taken modulo the period (farther is
 * IBV_EINPUT: its cell index would lose its digits).
 *
 * Threads (OpenMP): interpolation is parallel over markers; in spreading each
 * thread owns a block of y rows of the grid and adds only there, visiting the
 * markers in order, so the result is bitwise the same for any thread count. */
#ifndef IBV_SPREAD_H
#define IBV_SPREAD_H
#include <stddef.h>

#include "base/grid.h"
#include "base/ibv.h"
#include "ib/kernel.h"

/* U[3m+c] = (J u)_c at marker m, for the three velocity components u[0..2]
 * stored per grid.h. */
int ibv_interp_velocity(const ibv_grid *g, const ibv_kernel *k, const double *const u[3], size_t nm, const double *X,
                        double *U, ibv_err *err);

/* f[c] += (S F)_c: adds the spread marker forces F (nm x 3, dyn) to the
 * force-density fields f[0..2] (dyn/cm^3). Wall faces are left untouched. */
int ibv_spread_force(const ibv_grid *g, const ibv_kernel *k, size_t nm, const double *X, const double *F,
                     double *const f[3], ibv_err *err);

/* The stencil workspace: the kernel weights and stored indices of one set of
 * marker positions, computed once and used by any number of interpolations
 * and spreadings at those positions (the midpoint step spreads and
 * interpolates at X^{n+1/2}). Allocated once for up to `capacity` markers;
 * ibv_stencil_set allocates nothing. Memory: 6 w (8 + 4) + 32 bytes per
 * marker (w the kernel width; 392 B for IB_5), of which a sweep reads 6 w 8
 * + 32 (272 B): a slot whose w indices are consecutive keeps only the first
 * (spread.c).
 *
 * The results are bitwise those of ibv_interp_velocity and ibv_spread_force
 * at the same positions (the same weights, the same order of every sum:
 * interpolation sums x, then y, then z per marker; spreading adds into each
 * grid point in marker order), and the same for any thread count.
 * Threads: ibv_stencil_set and the interpolation are parallel over markers;
 * the spreading splits the y rows between the threads as above. */
typedef struct ibv_stencil ibv_stencil;

int ibv_stencil_create(ibv_stencil **out, const ibv_grid *g, const ibv_kernel *k, size_t capacity, ibv_err *err);
/* Weights at the nm <= capacity positions X (nm x 3); refuses markers
 * outside the walls or not finite, as the operators above. */
int ibv_stencil_set(ibv_stencil *st, size_t nm, const double *X, ibv_err *err);
/* The same for the positions taken in the order `order`: marker m of the set is row
 * order[m] of X (the cell order of ibstep.c without a gathered copy); a refused marker is
 * named by its row of X. On a refusal the workspace holds no set (nm 0). */
int ibv_stencil_set_order(ibv_stencil *st, size_t nm, const double *X, const size_t *order, ibv_err *err);
/* U[3m+c] = (J u)_c and f[c] += (S F)_c at the positions of the last set. */
void ibv_stencil_interp(const ibv_stencil *st, const double *const u[3], double *U);
void ibv_stencil_spread(const ibv_stencil *st, const double *F, double *const f[3]);
/* The threads of the workspace's operators (default: OpenMP's default thread count; below
 * the cut-off one thread works whatever is set). The results do not depend on it. */
void ibv_stencil_set_threads(ibv_stencil *st, int threads);
/* The instruction set of the sweeps (ibv_stencil_set, _interp, _spread): IBV_SIMD_AVX2
 * (IB_5's weights four at a time, the interpolation four grid rows to a register, the
 * spreading four x points an operation) by default where the CPU has AVX2, else
 * IBV_SIMD_SSE (two lanes; x86-64-v2). Both give bitwise the same weights, values and
 * sums. Asking for AVX2 on a CPU without it keeps SSE; returns the one in use.
 * IBV_SIMD_FMA (opt-in, where the CPU has AVX2 and FMA): AVX2's weights and spreading, and
 * an interpolation that sums over y, then z, then x in fused multiply-adds, about a third
 * of the instructions; its values agree with the others to round-off, not bitwise (a few
 * units in the last place of the sum of the terms' magnitudes). Asked for without FMA, or
 * with a kernel narrower than 4 points (IB_3, BSPLINE_3), it gives AVX2 (or SSE). */
enum { IBV_SIMD_SSE = 0, IBV_SIMD_AVX2 = 1, IBV_SIMD_FMA = 2 };
int ibv_stencil_set_simd(ibv_stencil *st, int simd);
/* Markers below which one thread does the work (measured, spread.c). */
size_t ibv_stencil_thread_cutoff(void);
void ibv_stencil_free(ibv_stencil *st);
#endif
