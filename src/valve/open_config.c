/* open_config.c -- re-layout and zero-pressure solve of open_config.h (model.md §C7). */
#include "valve/open_config.h"

#include <math.h>
#include <string.h>

int ibv_open_layout(ibv_leaflet *open, const ibv_leaflet *ref, double stretch, ibv_err *err) {
  memset(open, 0, sizeof *open);
  if (!(stretch > 0)) return ibv_fail(err, IBV_EINPUT, "open configuration: stretch = %g must be > 0", stretch);
  int rc = ibv_leaflet_copy(open, ref, err);
  if (rc) return rc;
  int Ne = open->N_each, K = open->K;
  for (int m = 0; m < 3; m++) {
    int j0 = m * Ne;
    const double *Cp = ref->X + 3 * ibv_pt(ref, j0, K - 1), *Cn = ref->X + 3 * ibv_pt(ref, j0 + Ne, K - 1);
    for (int i = 1; i < Ne; i++) {
      int j = j0 + i;
      const double *ring = ref->X + 3 * ibv_pt(ref, j, 0);
      double t[3], s = (double)i / Ne, len = 0;
      for (int d = 0; d < 3; d++) {
        t[d] = (1 - s) * Cp[d] + s * Cn[d] - ring[d];
        len += t[d] * t[d];
      }
      len = sqrt(len);
      double arc = 0;
      for (int k = 1; k < K; k++) {
        arc += ref->radial[ibv_pt(ref, j, k - 1)].p2;
        double *x = open->X + 3 * ibv_pt(open, j, k);
        for (int d = 0; d < 3; d++) x[d] = ring[d] + stretch * arc * t[d] / len;
      }
    }
  }
  for (int j = 0; j < open->N; j++) open->dirichlet[ibv_pt(open, j, K - 1)] = 1;
  ibv_leaflet_number_unknowns(open);
  open->pressure = 0;
  return IBV_OK;
}

int ibv_open_configuration(ibv_leaflet *open, const ibv_leaflet *ref, double stretch, const ibv_newton_opts *o,
                           ibv_newton_report *rep, ibv_err *err) {
  int rc = ibv_open_layout(open, ref, stretch, err);
  if (rc) return rc;
  if ((rc = ibv_newton_solve(open, o, rep, err))) {
    ibv_leaflet_free(open);
    return rc;
  }
  return IBV_OK;
}

void ibv_open_release_free_edge(ibv_leaflet *open) {
  for (int j = 0; j < open->N; j++) open->dirichlet[ibv_pt(open, j, open->K - 1)] = (j % open->N_each) == 0;
  ibv_leaflet_number_unknowns(open);
}
