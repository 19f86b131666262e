/* variants.h -- the valve variants of the paper as parameter sets: the
 * geometry variants (different decreasing-tension a, b; some tuned to a
 * target morphology with tuning.h). The constitutive-law variants are
 * ibv_constitutive_variant (constitutive.h). */
#ifndef IBV_VARIANTS_H
#define IBV_VARIANTS_H
#include "valve/loaded.h"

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

int ibv_geometry_variant_apply(ibv_loaded_params *p, const char *name, double *tune_free_edge, double *tune_height,
                               ibv_err *err);
#endif
