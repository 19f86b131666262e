/* loaded.h -- the predicted loaded configuration of the model valve, the
 * first stage of its design (paper, "Construction of the model aortic valve").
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
 * The rest of the design (constitutive law, open configuration, FSI
 * structure) is valve.h; the automatic tuning of a, b is tuning.h; the
 * paper's geometry variants are variants.h. */
#ifndef IBV_LOADED_H
#define IBV_LOADED_H
#include <stdio.h>

#include "valve/leaflet.h"
#include "valve/newton.h"

/* Geometry and decreasing-tension parameters of the loaded configuration.
 * Defaults (ibv_loaded_params_default) are the paper's standard valve. */
struct ibv_loaded_params {
  int N;                /* columns, 3 * 2^k */
  double radius;        /* annulus radius r, cm (1.25) */
  double h1_factor;     /* commissure annulus height / r (0.9) */
  double tip_factor;    /* commissure tip height / r (1.4) */
  double pressure_mmHg; /* loading pressure of the design (60) */
  double tension_ratio; /* tension_base = pressure / tension_ratio (0.00477) */
  double alpha_factor;  /* alpha = alpha_factor * tension_base (1.6) */
  double beta_factor;   /* beta  = beta_factor  * tension_base (0.055) */
  double a_annulus;     /* decreasing-tension a at the annulus (36.0) */
  double a_free_edge;   /* a at the free edge (91.6), linear in k between */
  double b;             /* decreasing-tension b, uniform (24.0) */
  double tol;           /* Newton tolerance on the 2-norm of F, dyn (1e-3) */
  int extra_iterations; /* Newton iterations after reaching tol (2) */
};

void ibv_loaded_params_default(ibv_loaded_params *p);

/* Limits. N: N = 384 designs in seconds; N = 768 did not finish within 5
 * minutes of wall time (31 s of CPU) on the two cores shared ~5-fold when it
 * was measured, so `ibvalve design` refuses larger N rather than
 * run for hours (the library itself builds any N = 3*2^k up to 49152, where its int
 * indices end: test_loaded's
 * annulus at N = 3072). Pressure (ibv_loaded_params_check): the solve's absolute
 * tolerance (tol, dyn) meets the round-off of forces that scale with the
 * pressure (a Newton line search fails at 1e9 mmHg); 1000 mmHg is five times
 * the hypertensive peak. */
#define IBV_LOADED_N_MAX        768
#define IBV_LOADED_PRESSURE_MAX 1000.0

/* Check the parameters: N = 3*2^k (k >= 2), positive
 * lengths and tensions, 0 < pressure <= IBV_LOADED_PRESSURE_MAX mmHg. On
 * failure err names the offending key. */

int ibv_loaded_params_check(const ibv_loaded_params *p, ibv_err *err);

/* tension_base = p / ratio, dyn. */
double ibv_tension_base(const ibv_loaded_params *p);

typedef struct ibv_stats {
  long count;
  double min, max, mean;
} ibv_stats;

typedef struct ibv_loaded {
  ibv_loaded_params params;
  ibv_leaflet leaflet; /* the predicted loaded configuration */
  ibv_newton_report newton;
  double free_edge, height;               /* cm */
  ibv_stats circ_tension, radial_tension; /* dyn */
  double t_setup, t_total;                /* seconds */
} ibv_loaded;

/* Options of the loaded solve; a NULL ibv_loaded_opts pointer is all of them NULL. */
typedef struct ibv_loaded_opts {
  const double *X0;             /* warm start: positions (3 N K, the layout of
                                   ibv_leaflet.X, e.g. a neighbouring solution);
                                   only the unknown points are taken; NULL: the
                                   initial guess of leaflet.h */
  ibv_newton_progress progress; /* may be NULL */
  void *progress_ctx;
} ibv_loaded_opts;

/* Run steps 1-3. On failure d holds nothing that needs freeing. */
int ibv_loaded_solve(ibv_loaded *d, const ibv_loaded_params *p, const ibv_loaded_opts *o, ibv_err *err);
void ibv_loaded_free(ibv_loaded *d);

/* min/max/mean of the forces of the used links (law != IBV_LINK_NONE). */
ibv_stats ibv_link_stats(const ibv_leaflet *lf, int radial, const double *g);

/* The human-readable report of a loaded solve, as printed by
 * `ibvalve design --loaded-only`. */
void ibv_loaded_report(const ibv_loaded *d, FILE *out);
#endif
