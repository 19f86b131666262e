/* newton.h -- Newton's method with backtracking line search for the leaflet
 * equilibrium equations (paper: "Newton's method with line search"; model.md §C5).
 *
 * Each iteration assembles the analytic sparse Jacobian J (equilibrium.h),
 * solves J d = -F with UMFPACK (J is not symmetric), and tries the step
 * factors s = 1, 1/2, 1/4, ... (at most max_halvings halvings) until
 * |F(x + s d)|_2 < |F(x)|_2: any strict decrease is accepted. The sparsity
 * pattern never changes, so the triplet-to-column map and UMFPACK's symbolic
 * factorisation are computed once and reused in every iteration. UMFPACK's
 * iterative refinement is off: the Newton iteration itself corrects the step.
 * Programs should call ibv_keep_freed_memory() (ibv.h) once: each numeric
 * factorisation allocates its factors afresh.
 *
 * Stopping: once |F|_2 < tol (dyn), up to extra_iterations more steps are
 * taken, and the last iterate that was below tol is returned. A line search
 * that fails before convergence is an error (IBV_ESOLVE); during the extra
 * iterations it just ends the solve. */
#ifndef IBV_NEWTON_H
#define IBV_NEWTON_H
#include "valve/leaflet.h"

/* Progress report after every accepted step: iteration, |F|_2 (dyn), step factor. */
typedef void (*ibv_newton_progress)(void *ctx, int iteration, double residual, double step);

typedef struct ibv_newton_opts {
  double tol;           /* on the 2-norm of F, dyn */
  int extra_iterations; /* after reaching tol */
  int max_iterations;   /* safety limit */
  int max_halvings;     /* line-search halvings (20) */
  /* Optional progress report after every accepted step (NULL: none). */
  ibv_newton_progress progress;
  void *progress_ctx;
} ibv_newton_opts;

/* Length of the iteration history of a report: a solve stops with IBV_ESOLVE
 * before it would run past it. */
#define IBV_NEWTON_HISTORY 256

typedef struct ibv_newton_report {
  int iterations; /* Newton steps computed (including the extra ones) */
  int converged;
  int n_unknowns;
  double residual[IBV_NEWTON_HISTORY]; /* |F|_2 before the first and after every step */
  double step[IBV_NEWTON_HISTORY];     /* accepted step factor of every step (0: an extra
                                          iteration past the tolerance found no decrease) */
  double t_assemble, t_symbolic, t_numeric, t_solve, t_residual, t_total; /* seconds */
} ibv_newton_report;

void ibv_newton_opts_default(ibv_newton_opts *o);

/* Solve F(X) = 0 for the unknown points of lf, starting from lf->X; on
 * success lf->X holds the solution. rep (may be NULL) receives the history. */
int ibv_newton_solve(ibv_leaflet *lf, const ibv_newton_opts *o, ibv_newton_report *rep, ibv_err *err);
#endif
