/* design.h -- the design pipeline of the model valve, part 1: the predicted
 * loaded configuration (paper, "Construction of the model aortic valve").
 *
 *   1. mesh, annulus and initial guess          (leaflet.h, model.md §C1, §C5)
 *   2. Newton solve of the discrete equilibrium (newton.h, equilibrium.h, model.md §C2-§C5)
 *      at the design pressure with the decreasing-tension law
 *   3. the numbers the paper reports: free-edge length, leaflet height
 *      (model.md §C13) and link-force ("tension") statistics (model.md §C6)
 *
 * Link statistics are taken over the links that touch at least one unknown
 * point (links between two Dirichlet points carry nothing). Tensions are link
 * forces in dyn (du times the tension per unit parameter length).
 *
 * Part 2 of the construction (constitutive law, open configuration, FSI
 * structure) is valve.h; the automatic tuning of a, b is tuning.h. */
#ifndef IBV_DESIGN_H
#define IBV_DESIGN_H
#include <stdio.h>

#include "valve/leaflet.h"
#include "valve/newton.h"

typedef struct ibv_stats {
  long count;
  double min, max, mean;
} ibv_stats;

typedef struct ibv_design {
  ibv_design_params params;
  ibv_leaflet loaded; /* the predicted loaded configuration */
  ibv_newton_report newton;
  double free_edge, height;               /* cm */
  ibv_stats circ_tension, radial_tension; /* dyn */
  double t_setup, t_total;                /* seconds */
} ibv_design;

/* Run steps 1-3. On failure d holds nothing that needs freeing. */
int ibv_design_loaded(ibv_design *d, const ibv_design_params *p, ibv_err *err);
void ibv_design_free(ibv_design *d);

/* The same, with Newton started from the positions X0 (3 N K, the layout of
 * ibv_leaflet.X, e.g. a neighbouring design's solution) instead of the
 * initial guess; X0 = NULL is ibv_design_loaded. Only the unknown points are
 * taken from X0. */
int ibv_design_loaded_from(ibv_design *d, const ibv_design_params *p, const double *X0, ibv_err *err);

/* The general form: warm start X0 (may be NULL) and a progress report
 * (may be NULL) called after every Newton step. */
int ibv_design_loaded_progress(ibv_design *d, const ibv_design_params *p, const double *X0,
                               void (*progress)(void *ctx, int iteration, double residual, double step), void *ctx,
                               ibv_err *err);

/* min/max/mean of the forces of the used links (law != IBV_LINK_NONE). */
ibv_stats ibv_link_stats(const ibv_leaflet *lf, int radial, const double *g);

/* The human-readable report of a design, as printed by `ibvalve design`. */
void ibv_design_report(const ibv_design *d, FILE *out);
#endif
