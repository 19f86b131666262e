/* tuning.h -- automatic tuning of the decreasing-tension parameters to a
 * target loaded morphology (the step the paper's Limitations call missing:
 * its geometry variants were tuned by hand; model.md §C13, §C14).
 *
 * Given a target loaded free-edge length FE* and leaflet height H* (model.md §C13
 * definitions: leaflet 0, commissure to commissure, and its centre column),
 * find the decreasing-tension parameters that reach them. There are three
 * (a at the annulus, a at the free edge, b) and two targets, so a_annulus is
 * held at its given value (36 = 20 x 1.8, the paper's value for the standard
 * valve, which the authors' published variants keep too, model.md §C14) and the unknowns are x = (log a_free_edge, log b)
 * (logarithms keep them positive). The map x -> m(x) = (FE, H) is one loaded
 * Newton solve (loaded.h). We solve m(x) = (FE*, H*) by a quasi-Newton
 * iteration:
 *   - J = dm/dx by forward differences (step h in log space) at the start;
 *   - step dx = -J^{-1} (m(x) - m*), halved while |m - m*| does not decrease;
 *   - after each accepted step, a Broyden update of J; a fresh difference
 *     Jacobian if a step fails to reduce the misfit.
 * Every loaded solve starts from the previous solution (warm start), which
 * cuts the Newton iterations from 9 to about 4. Stop when |m - m*|_inf < tol. */
#ifndef IBV_TUNING_H
#define IBV_TUNING_H
#include "valve/loaded.h"

typedef struct ibv_tuning_opts {
  double target_free_edge; /* FE*, cm */
  double target_height;    /* H*, cm */
  double tol;              /* on max(|FE - FE*|, |H - H*|), cm (1e-6); steps must reduce the 2-norm */
  double fd_step;          /* difference step in log a_free_edge, log b (1e-4) */
  int max_iterations;      /* outer iterations (30) */
  int broyden;             /* 1: Broyden updates of J; 0: fresh differences every step (0) */
} ibv_tuning_opts;

#define IBV_TUNING_HISTORY 64
typedef struct ibv_tuning_report {
  int iterations;        /* accepted outer steps */
  int solves;            /* loaded Newton solves, difference solves included */
  int newton_iterations; /* summed over all solves */
  int converged;
  /* per accepted iterate (0 = start): a_free_edge, b, FE, H, misfit */
  double history[IBV_TUNING_HISTORY][5];
  double t_total; /* seconds */
} ibv_tuning_report;

void ibv_tuning_opts_default(ibv_tuning_opts *o, double target_free_edge, double target_height);

/* Tune p (in: the start, a_free_edge and b, everything else held; out: the
 * tuned parameters) coarse to fine: at N = N_coarse, 2 N_coarse, ..., p->N
 * in turn, each level starting from the parameters of the one before (the
 * morphology changes little with N, so the fine levels need one or two
 * steps); N_coarse = p->N is a single level. This is also what makes the
 * fine-level iteration robust: near the standard valve (FE, H) is not
 * monotone in b at N = 192 (the map folds: from a start as far as (75, 30)
 * the single-level iteration stalls at a misfit of 4e-3 cm).
 * d (may be NULL) receives the tuned loaded configuration at p->N (caller
 * frees). rep accumulates over the levels; level_rep (may be NULL, room for
 * log2(p->N / N_coarse) + 1 entries) gets each level's report. */
int ibv_tune_loaded(ibv_loaded_params *p, int N_coarse, const ibv_tuning_opts *o, ibv_loaded *d, ibv_tuning_report *rep,
                    ibv_tuning_report *level_rep, ibv_err *err);
#endif
