/* newton.c -- Newton with backtracking and reused UMFPACK symbolic analysis. */
#include "valve/newton.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <umfpack.h>

#include "valve/equilibrium.h"

void ibv_newton_opts_default(ibv_newton_opts *o) {
  o->tol = 1e-3;
  o->extra_iterations = 2;
  o->max_iterations = 200;
  o->max_halvings = 20;
  o->progress = NULL;
  o->progress_ctx = NULL;
}

/* Work arrays of one solve. */
typedef struct workspace {
  int n;   /* unknowns */
  long nt; /* triplets */
  int *Ti, *Tj, *Map, *Ap, *Ai;
  double *Tx, *Ax;
  double *x, *x_trial, *F, *delta, *rhs, *x_best;
  void *symbolic;
} workspace;

static void workspace_free(workspace *w) {
  free(w->Ti);
  free(w->Tj);
  free(w->Map);
  free(w->Ap);
  free(w->Ai);
  free(w->Tx);
  free(w->Ax);
  free(w->x);
  free(w->x_trial);
  free(w->F);
  free(w->delta);
  free(w->rhs);
  free(w->x_best);
  if (w->symbolic) umfpack_di_free_symbolic(&w->symbolic);
}

static double residual_norm(ibv_leaflet *lf, const double *x, double *F, ibv_newton_report *rep) {
  double t0 = ibv_wall();
  ibv_leaflet_set_unknowns(lf, x);
  ibv_equilibrium_residual(lf, F);
  double r = ibv_norm2(F, 3L * lf->n_unknown_points);
  rep->t_residual += ibv_wall() - t0;
  return r;
}

/* Assemble J at lf->X into the compressed-column arrays (pattern on the first call). */
static int assemble(ibv_leaflet *lf, workspace *w, int first, ibv_newton_report *rep, ibv_err *err) {
  double t0 = ibv_wall();
  long nt = ibv_equilibrium_jacobian(lf, w->Ti, w->Tj, w->Tx);
  if (first) {
    w->nt = nt;
    int st = umfpack_di_triplet_to_col(w->n, w->n, (int)nt, w->Ti, w->Tj, w->Tx, w->Ap, w->Ai, w->Ax, w->Map);
    if (st != UMFPACK_OK) return ibv_fail(err, IBV_ESOLVE, "newton: triplet_to_col failed (UMFPACK status %d)", st);
  } else {
    if (nt != w->nt)
      return ibv_fail(err, IBV_ESOLVE, "newton: Jacobian pattern changed (%ld vs %ld triplets)", nt, w->nt);
    memset(w->Ax, 0, sizeof(double) * (size_t)w->Ap[w->n]);
    for (long t = 0; t < nt; t++) w->Ax[w->Map[t]] += w->Tx[t];
  }
  rep->t_assemble += ibv_wall() - t0;
  return IBV_OK;
}

/* Solve J delta = -F. */
static int linear_solve(workspace *w, ibv_newton_report *rep, ibv_err *err) {
  double t0 = ibv_wall();
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  /* the pattern is structurally symmetric: AMD on A + A^T, diagonal pivots preferred */
  control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  /* no iterative refinement: Newton's own iteration corrects the step, and the
     refinement's extra residuals and solves cost a quarter of the solve time */
  control[UMFPACK_IRSTEP] = 0;
  int st;
  if (!w->symbolic) {
    st = umfpack_di_symbolic(w->n, w->n, w->Ap, w->Ai, w->Ax, &w->symbolic, control, info);
    if (st != UMFPACK_OK) return ibv_fail(err, IBV_ESOLVE, "newton: UMFPACK symbolic analysis failed (status %d)", st);
    rep->t_symbolic += ibv_wall() - t0;
    t0 = ibv_wall();
  }
  void *numeric = NULL;
  st = umfpack_di_numeric(w->Ap, w->Ai, w->Ax, w->symbolic, &numeric, control, info);
  rep->t_numeric += ibv_wall() - t0;
  if (st != UMFPACK_OK) {
    if (numeric) umfpack_di_free_numeric(&numeric);
    return ibv_fail(err, IBV_ESOLVE, "newton: UMFPACK factorisation failed (status %d%s)", st,
                    st == UMFPACK_WARNING_singular_matrix ? ", singular Jacobian" : "");
  }
  t0 = ibv_wall();
  for (int i = 0; i < w->n; i++) w->rhs[i] = -w->F[i];
  st = umfpack_di_solve(UMFPACK_A, w->Ap, w->Ai, w->Ax, w->delta, w->rhs, numeric, control, info);
  umfpack_di_free_numeric(&numeric);
  rep->t_solve += ibv_wall() - t0;
  if (st != UMFPACK_OK) return ibv_fail(err, IBV_ESOLVE, "newton: UMFPACK solve failed (status %d)", st);
  return IBV_OK;
}

int ibv_newton_solve(ibv_leaflet *lf, const ibv_newton_opts *o, ibv_newton_report *rep_out, ibv_err *err) {
  ibv_newton_report rep_local, *rep = rep_out ? rep_out : &rep_local;
  memset(rep, 0, sizeof *rep);
  double t_start = ibv_wall();
  workspace w = {0};
  w.n = 3 * lf->n_unknown_points;
  rep->n_unknowns = w.n;
  if (w.n == 0) return ibv_fail(err, IBV_EINPUT, "newton: no unknowns");
  long nnz = ibv_equilibrium_nnz(lf);
  size_t n = (size_t)w.n;
  w.Ti = malloc(sizeof(int) * (size_t)nnz);
  w.Tj = malloc(sizeof(int) * (size_t)nnz);
  w.Map = malloc(sizeof(int) * (size_t)nnz);
  w.Ai = malloc(sizeof(int) * (size_t)nnz);
  w.Ap = malloc(sizeof(int) * (n + 1));
  w.Tx = malloc(sizeof(double) * (size_t)nnz);
  w.Ax = malloc(sizeof(double) * (size_t)nnz);
  w.x = malloc(sizeof(double) * n);
  w.x_trial = malloc(sizeof(double) * n);
  w.F = malloc(sizeof(double) * n);
  w.delta = malloc(sizeof(double) * n);
  w.rhs = malloc(sizeof(double) * n);
  w.x_best = malloc(sizeof(double) * n);
  if (!w.Ti || !w.Tj || !w.Map || !w.Ai || !w.Ap || !w.Tx || !w.Ax || !w.x || !w.x_trial || !w.F || !w.delta ||
      !w.rhs || !w.x_best) {
    workspace_free(&w);
    return ibv_fail(err, IBV_ENOMEM, "newton: out of memory for %d unknowns", w.n);
  }
  int rc = IBV_OK, have_best = 0, extras = 0;
  ibv_leaflet_get_unknowns(lf, w.x);
  double r = residual_norm(lf, w.x, w.F, rep);
  rep->residual[0] = r;
  if (!isfinite(r)) {
    rc = ibv_fail(err, IBV_ESOLVE, "newton: initial residual is not finite");
    goto done;
  }
  if (r < o->tol) {
    memcpy(w.x_best, w.x, sizeof(double) * n);
    have_best = 1;
  }
  while (!(have_best && extras >= o->extra_iterations)) {
    if (rep->iterations >= o->max_iterations || rep->iterations >= IBV_NEWTON_HISTORY - 1) {
      rc = ibv_fail(err, IBV_ESOLVE, "newton: no convergence in %d iterations (|F| = %.3e dyn)", rep->iterations, r);
      goto done;
    }
    ibv_leaflet_set_unknowns(lf, w.x);
    if ((rc = assemble(lf, &w, rep->iterations == 0, rep, err))) goto done;
    if ((rc = linear_solve(&w, rep, err))) goto done;
    rep->iterations++;
    if (have_best) extras++;
    /* backtracking: halve s until the residual strictly decreases */
    double s = 1, r_trial = 0;
    int accepted = 0;
    for (int halving = 0; halving <= o->max_halvings; halving++, s *= 0.5) {
      for (size_t i = 0; i < n; i++) w.x_trial[i] = w.x[i] + s * w.delta[i];
      r_trial = residual_norm(lf, w.x_trial, w.rhs, rep);
      if (isfinite(r_trial) && r_trial < r) {
        accepted = 1;
        break;
      }
    }
    if (!accepted) {
      if (have_best) { /* an extra iteration at round-off that finds no decrease: counted, no step */
        rep->residual[rep->iterations] = r;
        rep->step[rep->iterations - 1] = 0;
        break;
      }
      rc = ibv_fail(err, IBV_ESOLVE, "newton: line search failed at iteration %d (|F| = %.3e dyn after %d halvings)",
                    rep->iterations, r, o->max_halvings);
      goto done;
    }
    memcpy(w.x, w.x_trial, sizeof(double) * n);
    double *F_new = w.rhs; /* the accepted trial's residual becomes F */
    w.rhs = w.F;
    w.F = F_new;
    r = r_trial;
    rep->residual[rep->iterations] = r;
    rep->step[rep->iterations - 1] = s;
    if (o->progress) o->progress(o->progress_ctx, rep->iterations, r, s);
    if (r < o->tol) {
      memcpy(w.x_best, w.x, sizeof(double) * n);
      have_best = 1;
    }
  }
  rep->converged = 1;
done:
  ibv_leaflet_set_unknowns(lf, have_best ? w.x_best : w.x);
  workspace_free(&w);
  rep->t_total = ibv_wall() - t_start;
  return rc;
}
