/* variants.c -- the table of the paper's geometry variants (variants.h). */
#include "valve/variants.h"

#include <string.h>

const ibv_geometry_variant ibv_geometry_variants[] = {
    {"standard", 36.0, 91.6, 24.0, 0, 0},
    {"minus2mm_free_edge", 44.0, 86.86, 18.52, 0, 0},
    {"plus2mm_free_edge", 36.0, 99.8, 29.0, 0, 0},
    {"minus2mm_height", 36.0, 100.6, 19.6, 0, 0},
    {"plus2mm_height", 36.0, 82.32, 28.66, 3.5, 1.95},
    {NULL, 0, 0, 0, 0, 0},
};

int ibv_geometry_variant_apply(ibv_loaded_params *p, const char *name, double *tune_free_edge, double *tune_height,
                               ibv_err *err) {
  for (const ibv_geometry_variant *g = ibv_geometry_variants; g->name; g++)
    if (!strcmp(g->name, name)) {
      p->a_annulus = g->a_annulus;
      p->a_free_edge = g->a_free_edge;
      p->b = g->b;
      *tune_free_edge = g->tune_free_edge;
      *tune_height = g->tune_height;
      return IBV_OK;
    }
  return ibv_fail(err, IBV_EINPUT,
                  "geometry variant '%s': expected one of standard, minus2mm_free_edge, plus2mm_free_edge, "
                  "minus2mm_height, plus2mm_height",
                  name);
}
