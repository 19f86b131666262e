/* valve.h -- the whole design pipeline of the model valve (paper, "Summary of
 * construction"; model.md Part C, steps 1-7):
 *
 *   1-2. predicted loaded configuration, decreasing-tension law   (loaded.h)
 *   3.   reference lengths and collagen law per link              (constitutive.h)
 *   4.   tangent-modulus estimate (diagnostic)                    (constitutive.h)
 *   5.   zero-pressure open configuration, free edge held         (open_config.h)
 *   6.   free edge released (flags only)                          (open_config.h)
 *   7.   thickened structure, partition, cylinder, targets, meter (valve_structure.h)
 *
 * and the numbers the paper reports about it, in one record. */
#ifndef IBV_VALVE_H
#define IBV_VALVE_H
#include <stdio.h>

#include "valve/constitutive.h"
#include "valve/loaded.h"
#include "valve/open_config.h"
#include "valve/valve_structure.h"

typedef struct ibv_valve {
  ibv_loaded loaded;                    /* steps 1-2 (params, loaded leaflet, Newton, morphology, tensions) */
  ibv_constitutive_params constitutive; /* the constitutive law and its variant */
  ibv_leaflet reference;                /* loaded positions, collagen-law links */
  double residual_new_law;              /* |F|_2 of the collagen law at the loaded configuration, dyn */
  ibv_stats kappa_circ, kappa_radial;
  double ref_free_edge, ref_height; /* sums of rest lengths, cm */
  ibv_moduli moduli;
  double *sigma_c, *sigma_r; /* per-point tangent moduli (N K each), dyn/cm^2 */
  ibv_leaflet open;          /* open configuration, free edge released */
  ibv_newton_report open_newton;
  ibv_stats open_strain_circ, open_strain_radial; /* strains of the used links in the open configuration */
  double open_min_axis_distance;                  /* cm */
  ibv_valve_structure_params structure_params;
  ibv_structure structure; /* step 7: the immersed structure (what the FSI reads) ... */
  ibv_valve_parts parts;   /* ... and which part of the valve each vertex and spring is */
  int with_structure;
  double t_loaded, t_law, t_open, t_structure, t_total; /* seconds */
} ibv_valve;

/* Progress report of the pipeline: after every Newton step of the loaded
 * ("loaded") and open ("open") solves. */
typedef void (*ibv_valve_progress)(void *ctx, const char *stage, int iteration, double residual, double step);

/* Everything the pipeline takes. ibv_valve_params_default: the paper's
 * standard valve at N = 192, with structure, no progress report. */
typedef struct ibv_valve_params {
  ibv_loaded_params loaded;             /* steps 1-2 */
  ibv_constitutive_params constitutive; /* steps 3-4 */
  ibv_valve_structure_params structure; /* step 7 */
  int with_structure;                   /* 0: stop after step 6 (1) */
  ibv_valve_progress progress;          /* may be NULL (NULL) */
  void *progress_ctx;
} ibv_valve_params;

void ibv_valve_params_default(ibv_valve_params *p);

/* Run the pipeline. On failure v holds nothing that needs freeing. */
int ibv_valve_design(ibv_valve *v, const ibv_valve_params *p, ibv_err *err);
void ibv_valve_free(ibv_valve *v);

/* The one-screen report, like the paper's results paragraphs. */
void ibv_valve_report(const ibv_valve *v, FILE *out);
#endif
