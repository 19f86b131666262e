/* kernel.h -- regularised delta functions of the immersed boundary method.
 *
 * A kernel is a 1-D function phi(r) of the distance r measured in grid
 * cells, with compact support |r| < w/2 (w = the support width in cells).
 * The 3-D regularised delta on a grid of width h is the tensor product
 *     delta_h(x) = phi(x/h) phi(y/h) phi(z/h) / h^3,
 * applied on each staggered velocity component's own grid (spread.h).
 *
 * Kernels (names accepted by ibv_kernel_from_name):
 *   "IB_3"  Roma, Peskin & Berger (1999): w = 3, sum phi = 1, first moment 0,
 *           sum phi^2 = 1/2.
 *   "IB_4"  Peskin (2002): w = 4, sum phi = 1, even and odd sums 1/2 each,
 *           first moment 0, sum phi^2 = 3/8.
 *   "IB_5"  Bao, Kaiser, Kaye & Peskin: w = 5, C^3, first moment 0, second
 *           moment K = (38 - sqrt 69)/60, sum phi^2 = 0.392548 (model.md §S4).
 *           The paper's kernel.
 *   "IB_6"  Bao, Kaye & Peskin (2016): w = 6, C^3, even-odd, first and third
 *           moments 0, second moment K6 = 59/60 - sqrt(29)/20, sum phi^2 = C6
 *           with C6 fixed by continuity (kernel.c).
 *   "BSPLINE_3" .. "BSPLINE_6": the centred cardinal B-spline of order n
 *           (degree n-1), w = n, first moment 0, second moment n/12.
 * For every kernel and every shift s the sums over the integers j are
 *   sum_j phi(s - j) = 1  and  sum_j (s - j) phi(s - j) = 0;
 * ibv_kernel_info reports the remaining moment constants.
 *
 * Units: r is dimensionless (cells). */
#ifndef IBV_KERNEL_H
#define IBV_KERNEL_H
#include "base/ibv.h"

enum ibv_kernel_id {
  IBV_KERNEL_IB3,
  IBV_KERNEL_IB4,
  IBV_KERNEL_IB5,
  IBV_KERNEL_IB6,
  IBV_KERNEL_BSPLINE3,
  IBV_KERNEL_BSPLINE4,
  IBV_KERNEL_BSPLINE5,
  IBV_KERNEL_BSPLINE6,
  IBV_KERNEL_COUNT
};

#define IBV_KERNEL_MAXW 6 /* the widest support, in cells */

typedef struct ibv_kernel {
  int id;           /* enum ibv_kernel_id */
  int width;        /* support width w in cells: phi(r) = 0 for |r| >= w/2 */
  const char *name; /* "IB_5", ... (static string) */
} ibv_kernel;

/* What the kernel is known to satisfy, for the tests and the reports.
 * A constant reported as NaN is not constant in the shift. */
typedef struct ibv_kernel_info {
  double m2;    /* sum_j (s-j)^2 phi(s-j) */
  double m3;    /* sum_j (s-j)^3 phi(s-j) */
  double sumsq; /* sum_j phi(s-j)^2 */
  int even_odd; /* 1: sums over even j and over odd j are each 1/2 */
} ibv_kernel_info;

/* Look up a kernel by name (case-sensitive, see the list above). */
int ibv_kernel_from_name(const char *name, ibv_kernel *k, ibv_err *err);

/* The kernel with a given id (0 <= id < IBV_KERNEL_COUNT). */
int ibv_kernel_from_id(int id, ibv_kernel *k, ibv_err *err);

/* Moment constants of a kernel. */
ibv_kernel_info ibv_kernel_get_info(const ibv_kernel *k);

/* All nonzero weights for a point at s (grid-index units): on return
 * w[m] = phi(s - (*first + m)) for m = 0 .. k->width-1, where *first is the
 * lowest grid index inside the support. This is the primitive the spreading
 * and interpolation use (one call per axis and marker). */
void ibv_kernel_weights(const ibv_kernel *k, double s, int *first, double *w);

/* The weights of two points s[0] and s[1] at once: on return w0 and w1 hold
 * what ibv_kernel_weights gives for s[0] and for s[1], bit for bit, and
 * first[0], first[1] their first indices. For IB_5 (built with SSE4.1) the two
 * points go through the two lanes of one SSE register, the same operations
 * in the same order, at about the cost of one point (spread.c evaluates an
 * axis's cell-centred and face stencils together); other kernels call
 * ibv_kernel_weights twice. */
void ibv_kernel_weights2(const ibv_kernel *k, const double s[2], int first[2], double *w0, double *w1);

/* 1 where the CPU running this has AVX2 and FMA (every AVX2 CPU since 2013 has both) and the
 * library was built with the AVX2 paths (x86-64 with GCC), else 0. The library itself is
 * built for x86-64-v2 (SSE4.1); its AVX2 code is compiled by target attributes and runs only
 * where this says 1. ibv_kernel_has_fma says the same, for the fused interpolation of
 * spread.h (IBV_SIMD_FMA). */
int ibv_kernel_has_avx2(void);
int ibv_kernel_has_fma(void);

/* The weights of four points s[0..3]: w[l] and first[l] as ibv_kernel_weights gives
 * for s[l], bit for bit. With avx2 set (only where ibv_kernel_has_avx2() says 1: the
 * caller checks once) IB_5 evaluates the four points in the four lanes of one AVX2
 * register, the same operations in the same order and no fused multiply-add;
 * otherwise, and for the other kernels, it is two ibv_kernel_weights2 calls. */
void ibv_kernel_weights4(const ibv_kernel *k, int avx2, const double s[4], int first[4], double *const w[4]);

/* phi(r) itself (0 outside the support). */
double ibv_kernel_phi(const ibv_kernel *k, double r);
#endif
