/* ibstep.h -- the explicit midpoint immersed boundary step (model.md §S3) with a blow-up guard.
 *
 * With J(X) the interpolation and S(X) the spreading of spread.h and F(X)
 * the structure forces of forces.h, one step t^n -> t^{n+1} = t^n + dt is
 *
 *   X^{n+1/2} = X^n + (dt/2) J(X^n) u^n
 *   F^{n+1/2} = F(X^{n+1/2})
 *   fluid step (fluid.h) with face force f^{n+1/2} = S(X^{n+1/2}) F^{n+1/2}
 *                             (plus any uniform body force), giving u^{n+1}
 *   X^{n+1}   = X^n + dt J(X^{n+1/2}) (u^n + u^{n+1})/2.
 *
 * Blow-up guard: the step is refused (IBV_EBLOWUP, X keeps X^n) when a
 * velocity or a position is not finite, when the CFL number max|u^{n+1}| dt / h
 * exceeds 1, or when a marker would leave the box through a wall. The message
 * names the step, the time, the largest velocity and where it is, the marker
 * that moves fastest (or is not finite) and the spring with the largest strain
 * (a blow-up the fluid step itself finds passes on the fluid's shorter
 * message). Most of these are found after the fluid step, and the fluid has
 * then already advanced (a half-step position that leaves the box is found
 * before it, the fluid untouched); a program that must keep the last good
 * state writes it before each step or on every output (the positions here are
 * still X^n).
 *
 * The structure record is borrowed (not copied) and must outlive the
 * integrator; the fluid is borrowed too. Units CGS.
 *
 * Two-dimensional problems run as z-periodic slabs of nz cells, depth
 * D = nz h, with every quantity independent of z. The fluid is then the 2-D
 * fluid per unit depth, and the structure is a curve standing for a membrane
 * of depth D: either one layer of markers in a one-cell slab (nz = 1: the
 * kernel's z weights all wrap onto the one cell and sum to 1, so the spread
 * force is uniform in z), or a stack of layers dz apart (dz <= h/2, as
 * shapes.h's ring stacks), each layer standing for depth dz. Convention: a
 * marker force (and a spring force) is the 2-D force per unit depth times the
 * depth the marker stands for (D for one layer, dz per layer of a stack).
 * Then S F is the 2-D force density, and a membrane of tension T (dyn/cm)
 * gives the 2-D pressure jump T/R across a circle of radius R. shapes.h's
 * closed curve (ibv_shape_curve) takes its law per unit depth and applies
 * this scaling itself; energies (ibv_ib_energy) are then per slab, i.e.
 * D times the 2-D energy per unit depth. */
#ifndef IBV_IBSTEP_H
#define IBV_IBSTEP_H
#include "fluid/fluid.h"
#include "ib/kernel.h"
#include "ib/structure.h"

typedef struct ibv_ib ibv_ib;

/* Couple structure s (positions start at s->X) to fluid fl with kernel k. A marker
 * outside the fluid's walls (or not finite) is refused, IBV_EINPUT, with a message
 * naming the marker (its index in s), its position and the box. */
int ibv_ib_create(ibv_ib **out, ibv_fluid *fl, const ibv_structure *s, const ibv_kernel *k, ibv_err *err);

/* One midpoint step; body (may be NULL) is a uniform body force at t^{n+1/2}, dyn/cm^3.
 * The guard returns IBV_EBLOWUP (positions kept at X^n) when the velocity is not finite,
 * the CFL number passes 1, or a marker leaves the walls; the message names the step, and
 * the marker that left (its position and the box) or the fastest one. A marker written
 * outside the walls between steps is IBV_EINPUT. */
int ibv_ib_step(ibv_ib *ib, double dt, const double body[3], ibv_err *err);

/* Current marker positions X^n (n x 3, cm); writable between steps. The pointer
 * is the same for the life of the integrator (each step copies X^{n+1} into
 * it), so it may be kept across steps; it is not s->X, which keeps X^0. */
double *ibv_ib_positions(ibv_ib *ib);

/* Steps taken, and the CFL number max|u| dt/h of the last step. */
long ibv_ib_steps(const ibv_ib *ib);
double ibv_ib_last_cfl(const ibv_ib *ib);
/* Set both (a restart from a checkpoint): they name the step in blow-up messages and
 * reports, and the step count also sets the markers' re-sort schedule (every 10,000 steps),
 * which orders the spreading sums: a restart sets it to keep the run's bits. */
void ibv_ib_set_counters(ibv_ib *ib, long steps, double cfl);

/* The markers' cell order (ibstep.c: interpolation and spreading run over the markers
 * sorted by grid cell, re-sorted every IBV_IB_RESORT steps): order[m] is the file index of
 * the m-th marker. The order fixes the summation order of spreading, so a bitwise restart
 * must restore it: ibv_ib_set_order takes a permutation of 0..n-1 (IBV_EINPUT otherwise). */
const size_t *ibv_ib_order(const ibv_ib *ib);
int ibv_ib_set_order(ibv_ib *ib, const size_t *order, ibv_err *err);

/* Elastic energy of the structure at the current positions (erg). */
double ibv_ib_energy(const ibv_ib *ib);

/* Wall-clock seconds spent in each phase of ibv_ib_step, summed over the
 * steps since creation (or the last reset): interpolation at X^n and the
 * half-step update, forces at X^{n+1/2}, kernel weights at X^{n+1/2},
 * spreading (with clearing the force field), the fluid step, the guard scan
 * on u^{n+1} (with forming (u^n + u^{n+1})/2), the interpolation at
 * X^{n+1/2} and the final update. For profiles; they cost two clock reads
 * per phase.
 *
 * Threads: the fluid's (ibv_fluid_threads at creation) at most (the one-shot operators of
 * ibv_ib_set_oneshot, a test path, use OpenMP's default count). In every 200 steps, 20
 * trial steps alternate 1 thread and that count, and the other steps run on the faster
 * (ibstep.c): on a shared machine 2 threads are then not slower than 1 by more than the
 * trials. The results do not depend on it, bit for bit. */
typedef struct ibv_ib_times {
  double interp_n, forces, weights, spread, fluid, guard, interp_h;
  long steps;
  long threaded_steps; /* steps the thread policy ran on more than one thread */
} ibv_ib_times;
/* on = 1: interpolate and spread with the one-shot operators of spread.h
 * (kernel weights recomputed for each use), the path before the stencil
 * workspace; kept for comparisons (make bench, test_ibstep). Default 0. */
void ibv_ib_set_oneshot(ibv_ib *ib, int on);
/* The instruction set of the stored operators (spread.h's IBV_SIMD_*; default AVX2 where the
 * CPU has it). IBV_SIMD_FMA: the fused interpolation, equal to round-off, not bitwise.
 * Returns the one in use. */
int ibv_ib_set_simd(ibv_ib *ib, int simd);

void ibv_ib_get_times(const ibv_ib *ib, ibv_ib_times *t);
void ibv_ib_reset_times(ibv_ib *ib);

void ibv_ib_free(ibv_ib *ib);
#endif
