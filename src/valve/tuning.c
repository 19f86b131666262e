/* tuning.c -- quasi-Newton tuning of (a_free_edge, b) to a target free edge
 * and height (see tuning.h). */
#include "valve/tuning.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void ibv_tuning_opts_default(ibv_tuning_opts *o, double target_free_edge, double target_height) {
  o->target_free_edge = target_free_edge;
  o->target_height = target_height;
  o->tol = 1e-6;
  o->fd_step = 1e-4;
  o->max_iterations = 30;
  o->broyden = 0;
}

/* One loaded solve at x = (log a_fe, log b), warm-started from X0. */
static int evaluate(const ibv_loaded_params *base, const double x[2], const double *X0, ibv_loaded *d,
                    ibv_tuning_report *rep, ibv_err *err) {
  ibv_loaded_params p = *base;
  p.a_free_edge = exp(x[0]);
  p.b = exp(x[1]);
  ibv_loaded_opts lo = {X0, NULL, NULL};
  int rc = ibv_loaded_solve(d, &p, &lo, err);
  rep->solves++;
  if (!rc) rep->newton_iterations += d->newton.iterations;
  return rc;
}

static void misfit(const ibv_loaded *d, const ibv_tuning_opts *o, double r[2]) {
  r[0] = d->free_edge - o->target_free_edge;
  r[1] = d->height - o->target_height;
}
static double norm_inf(const double r[2]) { return fmax(fabs(r[0]), fabs(r[1])); }
static double norm_2(const double r[2]) { return hypot(r[0], r[1]); }

/* Forward-difference Jacobian of (FE, H) at x, from the solution d. */
static int fd_jacobian(const ibv_loaded_params *base, const double x[2], const ibv_loaded *d, double h, double J[2][2],
                       ibv_tuning_report *rep, ibv_err *err) {
  for (int c = 0; c < 2; c++) {
    double xp[2] = {x[0], x[1]};
    xp[c] += h;
    ibv_loaded dp;
    int rc = evaluate(base, xp, d->leaflet.X, &dp, rep, err);
    if (rc) return rc;
    J[0][c] = (dp.free_edge - d->free_edge) / h;
    J[1][c] = (dp.height - d->height) / h;
    ibv_loaded_free(&dp);
  }
  return IBV_OK;
}

static void record(ibv_tuning_report *rep, const double x[2], const ibv_loaded *d, double m) {
  int i = rep->iterations;
  if (i >= IBV_TUNING_HISTORY) return;
  rep->history[i][0] = exp(x[0]);
  rep->history[i][1] = exp(x[1]);
  rep->history[i][2] = d->free_edge;
  rep->history[i][3] = d->height;
  rep->history[i][4] = m;
}

/* Tune at the one level p->N. */
static int tune_level(ibv_loaded_params *p, const ibv_tuning_opts *o, ibv_loaded *d_out, ibv_tuning_report *rep,
                      ibv_err *err) {
  memset(rep, 0, sizeof *rep);
  double t0 = ibv_wall();
  if (!(o->target_free_edge > 0) || !(o->target_height > 0) || !(o->tol > 0) || !(o->fd_step > 0))
    return ibv_fail(err, IBV_EINPUT, "tuning: targets, tol and fd_step must be > 0");
  int rc = ibv_loaded_params_check(p, err);
  if (rc) return rc;
  double x[2] = {log(p->a_free_edge), log(p->b)}, r[2], J[2][2];
  ibv_loaded d;
  if ((rc = evaluate(p, x, NULL, &d, rep, err))) return rc;
  misfit(&d, o, r);
  double m = norm_inf(r);
  record(rep, x, &d, m);
  int fresh = 1;
  if ((rc = fd_jacobian(p, x, &d, o->fd_step, J, rep, err))) goto fail;
  while (m >= o->tol) {
    if (rep->iterations >= o->max_iterations) {
      rc = ibv_fail(err, IBV_ESOLVE, "tuning: no convergence in %d iterations (misfit %.3e cm)", rep->iterations, m);
      goto fail;
    }
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(fabs(det) > 0) || !isfinite(det)) {
      rc = ibv_fail(err, IBV_ESOLVE, "tuning: singular sensitivity matrix (det %g)", det);
      goto fail;
    }
    double dx[2] = {-(J[1][1] * r[0] - J[0][1] * r[1]) / det, -(-J[1][0] * r[0] + J[0][0] * r[1]) / det};
    /* cap the step at a factor e in either parameter */
    double big = fmax(fabs(dx[0]), fabs(dx[1]));
    if (big > 1) {
      dx[0] /= big;
      dx[1] /= big;
    }
    int accepted = 0;
    ibv_loaded dn;
    double xn[2], rn[2], mn = 0;
    for (int halving = 0; halving < 8; halving++) {
      double s = ldexp(1.0, -halving);
      xn[0] = x[0] + s * dx[0];
      xn[1] = x[1] + s * dx[1];
      ibv_err e2;
      if (evaluate(p, xn, d.leaflet.X, &dn, rep, &e2) == IBV_OK) {
        misfit(&dn, o, rn);
        mn = norm_inf(rn);
        /* the quasi-Newton step descends |r|_2 (not necessarily |r|_inf) */
        if (norm_2(rn) < norm_2(r)) {
          accepted = 1;
          break;
        }
        ibv_loaded_free(&dn);
      }
    }
    if (!accepted) {
      if (fresh) {
        rc = ibv_fail(err, IBV_ESOLVE, "tuning: no step reduces the misfit %.3e cm", m);
        goto fail;
      }
      if ((rc = fd_jacobian(p, x, &d, o->fd_step, J, rep, err))) goto fail;
      fresh = 1;
      continue;
    }
    /* Broyden: J += (dr - J ds) ds^T / (ds^T ds) */
    double ds[2] = {xn[0] - x[0], xn[1] - x[1]}, dr[2] = {rn[0] - r[0], rn[1] - r[1]};
    double Jds[2] = {J[0][0] * ds[0] + J[0][1] * ds[1], J[1][0] * ds[0] + J[1][1] * ds[1]};
    double dd = ds[0] * ds[0] + ds[1] * ds[1];
    for (int a = 0; a < 2; a++)
      for (int b = 0; b < 2; b++) J[a][b] += (dr[a] - Jds[a]) * ds[b] / dd;
    fresh = 0;
    ibv_loaded_free(&d);
    if (o->broyden == 0) {
      d = dn;
      x[0] = xn[0];
      x[1] = xn[1];
      r[0] = rn[0];
      r[1] = rn[1];
      m = mn;
      rep->iterations++;
      record(rep, x, &d, m);
      if (m >= o->tol && (rc = fd_jacobian(p, x, &d, o->fd_step, J, rep, err))) goto fail;
      fresh = 1;
      continue;
    }
    d = dn;
    x[0] = xn[0];
    x[1] = xn[1];
    r[0] = rn[0];
    r[1] = rn[1];
    m = mn;
    rep->iterations++;
    record(rep, x, &d, m);
  }
  rep->converged = 1;
  p->a_free_edge = exp(x[0]);
  p->b = exp(x[1]);
  rep->t_total = ibv_wall() - t0;
  if (d_out)
    *d_out = d;
  else
    ibv_loaded_free(&d);
  return IBV_OK;
fail:
  ibv_loaded_free(&d);
  rep->t_total = ibv_wall() - t0;
  return rc;
}

int ibv_tune_loaded(ibv_loaded_params *p, int N_coarse, const ibv_tuning_opts *o, ibv_loaded *d, ibv_tuning_report *rep,
                    ibv_tuning_report *level_rep, ibv_err *err) {
  memset(rep, 0, sizeof *rep);
  if (N_coarse <= 0 || N_coarse > p->N || p->N % N_coarse != 0 || ((p->N / N_coarse) & (p->N / N_coarse - 1)))
    return ibv_fail(err, IBV_EINPUT, "tuning: N_coarse = %d must be N = %d divided by a power of two", N_coarse, p->N);
  double t0 = ibv_wall();
  ibv_loaded_params q = *p;
  int level = 0;
  for (int N = N_coarse; N <= p->N; N *= 2, level++) {
    q.N = N;
    ibv_tuning_report r;
    int rc = tune_level(&q, o, N == p->N ? d : NULL, &r, err);
    if (level_rep) level_rep[level] = r;
    rep->solves += r.solves;
    rep->newton_iterations += r.newton_iterations;
    if (N == p->N) {
      int solves = rep->solves, its = rep->newton_iterations;
      *rep = r;
      rep->solves = solves;
      rep->newton_iterations = its;
    }
    if (rc) {
      rep->t_total = ibv_wall() - t0;
      return rc;
    }
  }
  p->a_free_edge = q.a_free_edge;
  p->b = q.b;
  rep->t_total = ibv_wall() - t0;
  return IBV_OK;
}
