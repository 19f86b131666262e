/* fastsolve.h -- direct solves of (alpha I + beta L) x = b on the staggered grid by FFTW
 * real-to-real transforms, for the pressure and for each velocity component.
 *
 * L is the standard 7-point (second-order) Laplacian of one field of grid.h,
 *   (L x)_i = sum_a (x_{i-e_a} - 2 x_i + x_{i+e_a}) / h^2,
 * with the neighbours beyond the box given, axis by axis, by the field's staggering:
 *
 *   axis kind        field on that axis          value beyond the end    transform pair (FFTW)
 *   periodic         any                         wraps around            R2HC / HC2R      (norm n)
 *   wall, NEU        pressure (cell centres)     x_{-1} = x_0            REDFT10/REDFT01  (norm 2n)
 *                                                (zero normal gradient: D G of the MAC grid)
 *   wall, DIR_CELL   velocity tangent to the     x_{-1} = -x_0           RODFT10/RODFT01  (norm 2n)
 *                    wall (cell centres)         (zero at the wall by reflection)
 *   wall, DIR_FACE   velocity normal to the wall x_0 = x_n = 0 stored    RODFT00 on the n-1 interior
 *                    (its own faces)             wall faces              faces            (norm 2n)
 *
 * In every case the transform's basis functions are exact eigenvectors of the 1-D
 * difference operator, with eigenvalues -4 sin^2(theta_k / 2) / h^2:
 *   periodic  theta_k = 2 pi min(k, n-k) / n   (halfcomplex order, k = 0..n-1)
 *   NEU       theta_k = pi k / n               (k = 0..n-1, cos(theta_k (i+1/2)))
 *   DIR_CELL  theta_k = pi (k+1) / n           (k = 0..n-1, sin(theta_k (i+1/2)))
 *   DIR_FACE  theta_k = pi (k+1) / n           (k = 0..n-2, sin(theta_k i), i = 1..n-1)
 * so one forward 3-D transform, a division by alpha + beta * (sum of eigenvalues) and one
 * backward transform solve the system exactly (to round-off). When alpha = 0 and the field has
 * a constant null vector (pressure on any box, or velocity on a fully periodic box) the
 * zero-eigenvalue mode is set to 0: the solution is the one with zero mean, and b's mean is
 * ignored (the compatible right-hand side has zero mean).
 *
 * A solver is planned once (FFTW_MEASURE unless opts say ESTIMATE) for one grid and one
 * field; alpha and beta are given at each solve, so a change of time step costs nothing.
 * The 3-D transform is taken as 2-D transforms of the xy planes and 1-D transforms of the z
 * columns, each by one single-threaded FFTW plan; a solve's threads share the planes and the
 * columns (fastsolve.c), so the result is the same, bit for bit, on any number of threads.
 * FFTW wisdom is read from and written to opts->wisdom_path when one is given (written to a
 * temporary file, then renamed), so a second run does not measure again. FFTW's planner
 * keeps its own process-wide state (wisdom, thread count); create and free solvers from one
 * thread at a time.
 *
 * Indexing and units follow grid.h (x fastest; h in cm, L in 1/cm^2). The wall faces of a
 * DIR_FACE field are neither read by solve nor written with anything but 0. */
#ifndef IBV_FASTSOLVE_H
#define IBV_FASTSOLVE_H
#include "base/grid.h"

/* The fluid's thread cut-off: a field of fewer points than this (a solver's packed array, a
 * Laplacian's component, the fluid's cells) runs its loops and its FFTW transforms on one
 * thread, whatever the threads option asks. Thread start-up costs more than it saves on such
 * grids, and threads spinning on a shared machine cost far more. The value 2^16 came in with
 * the duct verification (verify/fluid_duct.c, "serial loops on small grids"); it keeps grids
 * such as the 24 x 24 x 48 box of the short fsi runs (27648 cells) serial and runs the
 * paper's coarse 48 x 48 x 96 grid (221184 cells) threaded (paper/model.md §I). The threaded loops
 * are element-wise or write disjoint rows; only FFTW's choice of plan can depend on the
 * thread count. */
#define IBV_FLUID_OMP_MIN_POINTS 65536

typedef struct ibv_fastsolve ibv_fastsolve;

typedef struct ibv_fastsolve_opts {
  int threads;             /* threads of a solve (>= 1; its OpenMP threads share the planes and columns) */
  int estimate;            /* 1: FFTW_ESTIMATE (fast planning, for tests); 0: FFTW_MEASURE */
  const char *wisdom_path; /* NULL or a file for FFTW wisdom (read if present, written after planning) */
  int reference;           /* 1: also plan FFTW's own 3-D transforms, threaded by FFTW, for
                            * ibv_fastsolve_transforms_only (benchmarks); 0: not */
} ibv_fastsolve_opts;

/* Defaults: 2 threads, FFTW_MEASURE, no wisdom file, no reference plans. */
void ibv_fastsolve_opts_default(ibv_fastsolve_opts *o);

/* Plan the solver for component c (0, 1, 2: velocity faces; IBV_CELL: pressure). */
int ibv_fastsolve_create(ibv_fastsolve **out, const ibv_grid *g, int c, const ibv_fastsolve_opts *opts, ibv_err *err);

/* x = (alpha I + beta L)^{-1} b. b and x are stored fields of component c (grid.h layout);
 * they may be the same array. Fails (IBV_ESOLVE) if the operator is singular other than by
 * the constant null vector described above. */
int ibv_fastsolve_solve(ibv_fastsolve *fs, double alpha, double beta, const double *b, double *x, ibv_err *err);

/* y = (alpha I + beta L) x with the same boundary rules (walls of y set to 0). x != y.
 * threads: OpenMP threads (grids under IBV_FLUID_OMP_MIN_POINTS points use 1). */
void ibv_fastsolve_apply(const ibv_grid *g, int c, double alpha, double beta, const double *x, double *y, int threads);

/* Threads of the next solves, 1 .. opts.threads (clamped; 1 on grids below the cut-off).
 * The result does not depend on it. */
void ibv_fastsolve_set_threads(ibv_fastsolve *fs, int threads);

/* 1 when (alpha = 0) solves drop a constant null vector for this grid and component. */
int ibv_fastsolve_singular(const ibv_grid *g, int c);

/* The FFT-only cost of one solve, for benchmarks: with opts.reference, FFTW's own 3-D
 * forward and backward plans (FFTW's threads), run once each on the work array -- the fixed
 * reference "FFT set" of make bench; without, the solver's plane and column transforms
 * (no copies, no division). */
void ibv_fastsolve_transforms_only(ibv_fastsolve *fs);

void ibv_fastsolve_free(ibv_fastsolve *fs);

/* FFTW's accumulated wisdom (the plans every solver so far chose) as a malloc'ed string
 * (the caller frees it with free()), NULL if FFTW cannot export it. FFTW_MEASURE picks
 * plans by timing them, so two runs of one problem may pick different plans and differ in
 * the last bits; a restarted run imports the first run's wisdom before its solvers are
 * created and so plans, and computes, exactly as the first run did (cardio/checkpoint.h).
 * The wisdom is FFTW's process-wide state: call these from one thread at a time, like
 * ibv_fastsolve_create. */
char *ibv_fastsolve_wisdom_export(void);

/* Add wisdom (a string from ibv_fastsolve_wisdom_export) to FFTW's; IBV_EINPUT if FFTW
 * cannot parse it. */
int ibv_fastsolve_wisdom_import(const char *wisdom, ibv_err *err);
#endif
