/* fluid.h -- incompressible Navier-Stokes on the staggered grid of grid.h.
 *
 *   rho (du/dt + (u . grad) u) = -grad p + mu Lap u + f,    div u = 0,
 *
 * no-slip walls on the non-periodic axes, u = 0 at t = 0 unless the caller sets it.
 * One step t^n -> t^{n+1} = t^n + dt (second order in dt and h):
 *
 *   1. N^n = (u^n . grad) u^n at each face (upwind-biased third order, or centred).
 *   2. For each component, Crank-Nicolson viscosity, Adams-Bashforth-2 convection:
 *        (I - nu dt/2 L) u* = u^n + dt [ nu/2 L u^n - ((1 + r/2) N^n - (r/2) N^{n-1})
 *                                        + (f^{n+1/2} - G p^{n-1/2}) / rho ],
 *      solved directly (fastsolve.h), nu = mu / rho, r = dt / (previous dt) (r = 1: the
 *      familiar 3/2, -1/2), u* = 0 on the walls.
 *   3. Projection: (dt/rho) L phi = D u*,  u^{n+1} = u* - (dt/rho) G phi, so D u^{n+1} = 0 to
 *      round-off (D G = L exactly on the MAC grid, with zero normal gradient at walls).
 *   4. Incremental pressure with the rotational correction of Brown, Cortez & Minion (2001):
 *        p^{n+1/2} = p^{n-1/2} + phi - (mu/2) D u*.
 * The first step has no N^{n-1}: it is taken twice, first with N^0 (a predictor giving
 * u~^1, p~^{1/2}), then again from u^0 with N((u^0 + u~^1)/2) and the pressure p~^{1/2}, the
 * explicit midpoint rule, so the start is second order too.
 *
 * Forcing f (dyn/cm^3) is the sum of what the caller supplies:
 *   - forcing->body[3]: a uniform body force for the step, as the caller evaluates it
 *     (the pressure-difference drive of model.md §S5 is body[2] = (P_lv - P_ao) / H, with
 *     P_lv at t^n and the previous step's P_ao, cardio/fsi.c);
 *   - forcing->face[c]: any field on the faces of component c (the IB force), at t^{n+1/2};
 *   - a state force set with ibv_fluid_set_state_force: a face force computed from u^n by a
 *     callback (a relaxation or damping term; the FSI box's start-up clamp and flow
 *     straightener are one, cardio/boxforce.h).
 *
 * Time levels: after a step, velocity() holds u^{n+1} and pressure() holds p^{n+1/2}.
 * Units CGS: rho g/cm^3, mu g/(cm s) (poise), u cm/s, p dyn/cm^2, t s. */
#ifndef IBV_FLUID_H
#define IBV_FLUID_H
#include "base/grid.h"

typedef struct ibv_fluid ibv_fluid;

enum ibv_convection {
  IBV_CONV_UPWIND3 = 0, /* upwind-biased third-order differences, advective form (default) */
  IBV_CONV_CENTRED = 1, /* second-order centred differences, advective form */
  IBV_CONV_NONE = 2     /* Stokes flow: no convection term */
};

typedef struct ibv_fluid_params {
  double rho;              /* density, g/cm^3 */
  double mu;               /* dynamic viscosity, poise */
  int convection;          /* enum ibv_convection */
  int threads;             /* OpenMP threads, the most (2; grids under IBV_FLUID_OMP_MIN_POINTS
                             * cells use 1, fastsolve.h) */
  int fft_estimate;        /* 1: FFTW_ESTIMATE planning (tests); 0: FFTW_MEASURE */
  const char *wisdom_path; /* NULL or FFTW wisdom cache file */
} ibv_fluid_params;

typedef struct ibv_fluid_forcing {
  double body[3];        /* uniform body force for the step (as the caller evaluates it), dyn/cm^3 */
  const double *face[3]; /* NULL or a face field of component c at t^{n+1/2}, dyn/cm^3 */
} ibv_fluid_forcing;

/* rho = 1, mu = 0.04, upwind convection, 2 threads, FFTW_MEASURE, no wisdom file. */
void ibv_fluid_params_default(ibv_fluid_params *p);

/* A fluid at rest (u = 0, p = 0, t = 0) on grid g. */
int ibv_fluid_create(ibv_fluid **out, const ibv_grid *g, const ibv_fluid_params *p, ibv_err *err);

/* Advance by dt (s) with the given forcing (NULL: none) and the state force, if one is set. */
int ibv_fluid_step(ibv_fluid *fl, double dt, const ibv_fluid_forcing *forcing, ibv_err *err);

/* A state force: a face force f(u^n) that the caller computes from the velocity at the start
 * of the step. Called for c = 0, 1, 2 in each pass of step 2 (the first step makes two
 * passes, the predictor and the corrector, both from u^n), after the body and face forces
 * have been added, with un = u^n_c and ibv_fluid_time(fl) = t^n; it must add
 *   (dt / rho) f_c
 * to rhs_c (component c's stored faces, grid.h layout), computing dt / rho itself. Wall faces
 * of a wall axis are not unknowns: what it adds there is ignored. Other components' velocity
 * arrays may already hold the new step: use only un. ibv_fluid_init_pressure leaves the state
 * force out. */
typedef void ibv_fluid_state_force(void *ctx, const ibv_fluid *fl, int c, double dt, const double *un, double *rhs);

/* Set (fn != NULL) or clear (fn == NULL) the state force; ctx is borrowed and passed to fn. */
void ibv_fluid_set_state_force(ibv_fluid *fl, ibv_fluid_state_force *fn, void *ctx);

/* Project the stored velocity onto discretely divergence-free fields (for initial data). */
int ibv_fluid_project(ibv_fluid *fl, ibv_err *err);

/* A consistent initial pressure: solve L p = D (f - rho N(u) + mu L u) for the stored u and the
 * given forcing, so that the first step starts from the pressure that balances the forces
 * (optional; the predictor of the first step corrects a zero start too). */
int ibv_fluid_init_pressure(ibv_fluid *fl, const ibv_fluid_forcing *forcing, ibv_err *err);

/* Fields, grid.h layout; the caller may write them between steps (initial data). Writing
 * velocity after the first step restarts the AB2 history (call ibv_fluid_restart). */
double *ibv_fluid_velocity(ibv_fluid *fl, int c);
double *ibv_fluid_pressure(ibv_fluid *fl);
const ibv_grid *ibv_fluid_grid(const ibv_fluid *fl);
double ibv_fluid_time(const ibv_fluid *fl);
double ibv_fluid_density(const ibv_fluid *fl); /* rho, g/cm^3 */
/* OpenMP threads of the fluid's loops: params.threads, or 1 on small grids. */
int ibv_fluid_threads(const ibv_fluid *fl);
void ibv_fluid_set_time(ibv_fluid *fl, double t);
/* Between steps: the threads of the next steps, 1 .. params.threads (clamped; small grids
 * stay at 1). The fields do not depend on it, bit for bit (tests/test_fluid.c). */
void ibv_fluid_set_threads(ibv_fluid *fl, int threads);
/* Forget N^{n-1}: the next step starts like the first one. */
void ibv_fluid_restart(ibv_fluid *fl);

/* The state a step reads beyond u and p (for checkpoints): the Adams-Bashforth history.
 * After a step, history(c) holds N^n_c of the step just taken (which the next step reads
 * as N^{n-1}), *have_old says whether it is there (0 before the first step and after
 * ibv_fluid_restart) and *dt_old is the step that produced it. With the stored u, p, the
 * time and these, a fluid created with the same grid and parameters steps exactly (bit for
 * bit) as the one they were taken from. history(c) is NULL for Stokes flow (no convection).
 * set_history copies nothing: write the arrays through ibv_fluid_history, then call it. */
double *ibv_fluid_history(ibv_fluid *fl, int c);
void ibv_fluid_history_get(const ibv_fluid *fl, int *have_old, double *dt_old);
void ibv_fluid_history_set(ibv_fluid *fl, int have_old, double dt_old);

/* Flux of the stored w through the disk of radius R centred at (x_c, y_c) in the plane
 * z = z_m, centre = (x_c, y_c, z_m), computed now (cm^3/s, +z positive): the integral of w
 * over the disk, w linearly interpolated between the two w-face layers around z_m, each
 * cell weighted by the exact area of its part inside the disk. */
double ibv_fluid_disk_flux(const ibv_fluid *fl, const double centre[3], double radius);

/* max |D u| over cells (1/s) and the kinetic energy rho/2 sum |u|^2 h^3 (erg). */
double ibv_fluid_max_divergence(const ibv_fluid *fl);
double ibv_fluid_kinetic_energy(const ibv_fluid *fl);

/* Wall-clock seconds of the parts of ibv_fluid_step, summed over the steps since creation
 * (or the last reset): the convection term N^n (padded copies and differences; the first
 * step's two evaluations are in none of them), the viscous part (right-hand sides, the state force and the
 * three Helmholtz solves) and the projection (divergence, Poisson solve, gradient, pressure
 * update). For profiles; two clock reads a part. */
typedef struct ibv_fluid_times {
  double convection, viscous, projection;
  long steps;
} ibv_fluid_times;
void ibv_fluid_get_times(const ibv_fluid *fl, ibv_fluid_times *t);
void ibv_fluid_reset_times(ibv_fluid *fl);

/* The convection rows' instruction set: AVX2 (four lanes) where the CPU has it, the default,
 * else SSE2 (two). Both do the same IEEE operations in the same order in every lane, so the
 * fields are the same bit for bit either way. set_simd(fl, 0) asks for SSE2, (fl, 1) for
 * AVX2; it returns what is used (0 where the CPU or the compiler has no AVX2). */
int ibv_fluid_has_avx2(void);
int ibv_fluid_set_simd(ibv_fluid *fl, int avx2);
int ibv_fluid_simd(const ibv_fluid *fl);

/* Bytes held by the fluid's arrays, approximately: fields, work arrays and one field-sized
 * FFTW work array per solver (the padded arrays, the eigenvalues and the first step's copies
 * differ by a few per cent). */
size_t ibv_fluid_bytes(const ibv_fluid *fl);

void ibv_fluid_free(ibv_fluid *fl);
#endif
