/* tuning.h -- automatic tuning of the decreasing-tension parameters to a
 * target loaded morphology (the step the paper's Limitations call missing:
 * its geometry variants were tuned by hand; model.md §C13, §C14).
 *
 * Given a target loaded free-edge length FE* and leaflet height H* (model.md §C13
 * definitions: leaflet 0, commissure to commissure, and its centre column),
 * find the decreasing-tension parameters that reach them. There are three
 * (a at the annulus, a at the free edge, b) and two targets, so a_annulus is
 * held at its given value (36 = 20 x 1.8, the paper's value for the standard
 * valve and most variants) and the unknowns are x = (log a_free_edge, log b)
 * (logarithms keep them positive). The map x -> m(x) = (FE, H) is one loaded
 * Newton solve (design.h). We solve m(x) = (FE*, H*) by a quasi-Newton
 * iteration:
 *   - J = dm/dx by forward differences (step h in log space) at the start;
 *   - step dx = -J^{-1} (m(x) - m*), halved while |m - m*| does not decrease;
 *   - after each accepted step, a Broyden update of J; a fresh difference
 *     Jacobian if a step fails to reduce the misfit.
 * Every loaded solve starts from the previous solution (warm start), which
 * cuts the Newton iterations from 9 to about 4. Stop when |m - m*|_inf < tol. */
#ifndef IBV_TUNING_H
#define IBV_TUNING_H
#include "valve/design.h"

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
  int iterations;          /* accepted outer steps */
  int solves;              /* loaded Newton solves, difference solves included */
  int newton_iterations;   /* summed over all solves */
  int converged;
  /* per accepted iterate (0 = start): a_free_edge, b, FE, H, misfit */
  double history[IBV_TUNING_HISTORY][5];
  double t_total;          /* seconds */
} ibv_tuning_report;

void ibv_tuning_opts_default(ibv_tuning_opts *o, double target_free_edge, double target_height);

/* p: in, the start (a_free_edge, b, and everything else held); out, the tuned
 * parameters. d (may be NULL) receives the tuned loaded design (caller frees). */
int ibv_tune_design(ibv_design_params *p, const ibv_tuning_opts *o, ibv_design *d, ibv_tuning_report *rep,
                    ibv_err *err);

/* Coarse to fine: tune at N = N_coarse, 2 N_coarse, ..., p->N in turn, each
 * level starting from the parameters of the one before (the morphology
 * changes little with N, so the fine levels need one or two steps). This is
 * also what makes the fine-level iteration robust: near the standard valve
 * (FE, H) is not monotone in b at N = 192 (the map folds: from a start as far
 * as (75, 30) the single-level iteration stalls at a misfit of 4e-3 cm).
 * rep accumulates over the levels; level_rep (may be NULL, room for
 * log2(p->N / N_coarse) + 1 entries) gets each level's report. */
int ibv_tune_design_coarse_to_fine(ibv_design_params *p, int N_coarse, const ibv_tuning_opts *o, ibv_design *d,
                                   ibv_tuning_report *rep, ibv_tuning_report *level_rep, ibv_err *err);

/* The geometry variants of the paper (model.md §C14, with the authors' commits), as decreasing-tension
 * parameters a_annulus -> a_free_edge, b (= 20 x the c_* of the commits):
 *   standard            36 -> 91.6,  b 24
 *   minus2mm_free_edge  44 -> 86.86, b 18.52 (the most likely of the authors' sets)
 *   plus2mm_free_edge   36 -> 99.8,  b 29.0
 *   minus2mm_height     36 -> 100.6, b 19.6
 *   plus2mm_height      no published set: tuned to free edge 3.5, height 1.95
 *                       from the re-computation's trial 36 -> 82.32, b 28.66.
 * tune_free_edge/tune_height receive the targets (0 when no tuning is needed). */
typedef struct ibv_geometry_variant {
  const char *name;
  double a_annulus, a_free_edge, b;
  double tune_free_edge, tune_height; /* 0: use the parameters as they are */
} ibv_geometry_variant;

extern const ibv_geometry_variant ibv_geometry_variants[]; /* terminated by name = NULL */

int ibv_geometry_variant_apply(ibv_design_params *p, const char *name, double *tune_free_edge,
                               double *tune_height, ibv_err *err);
#endif
