/* static_load.c -- the closed valve under another pressure, static_load.h. */
#include "valve/static_load.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Continuation in log p: the first step's ratio, the largest, and the smallest before giving up. */
#define STATIC_LOAD_RATIO     1.25
#define STATIC_LOAD_RATIO_MIN 1.002

int ibv_static_load(ibv_leaflet *out, const ibv_leaflet *ref, double pressure_mmHg, const ibv_newton_opts *o,
                    int *newton_steps, ibv_err *err) {
  memset(out, 0, sizeof *out);
  if (newton_steps) *newton_steps = 0;
  double design_mmHg = -ref->pressure / IBV_MMHG;
  if (!(pressure_mmHg > 0) || !(pressure_mmHg <= 1000))
    return ibv_fail(err, IBV_EINPUT, "static load: pressure %g mmHg: expected > 0 and <= 1000", pressure_mmHg);
  if (!(design_mmHg > 0))
    return ibv_fail(err, IBV_EINPUT, "static load: the reference leaflet carries no load (pressure %g dyn/cm^2)",
                    ref->pressure);
  int rc = ibv_leaflet_copy(out, ref, err);
  if (rc) return rc;
  size_t nx = 3 * (size_t)out->N * out->K;
  double *last = malloc(nx * sizeof(double)); /* the last converged positions */
  if (!last) {
    ibv_leaflet_free(out);
    memset(out, 0, sizeof *out);
    return ibv_fail(err, IBV_ENOMEM, "static load: out of memory");
  }
  /* Steps in l = log p from l* to l_end: a failed step is retried from the last converged
   * positions with half the step, a converged one lets the next grow by 3/2 (up to the largest). */
  double l = log(design_mmHg), l_end = log(pressure_mmHg), dir = l_end >= l ? 1 : -1;
  double dl = log(STATIC_LOAD_RATIO), dl_min = log(STATIC_LOAD_RATIO_MIN);
  int first = 1;
  while (first || dir * (l_end - l) > 1e-14) {
    double l_try = fabs(l_end - l) <= dl ? l_end : l + dir * dl;
    memcpy(last, out->X, nx * sizeof(double));
    out->pressure = -exp(l_try) * IBV_MMHG;
    ibv_newton_report rep;
    rc = ibv_newton_solve(out, o, &rep, err);
    if (rc == IBV_OK) {
      if (newton_steps) *newton_steps += rep.iterations;
      l = l_try;
      first = 0;
      dl = fmin(1.5 * dl, log(STATIC_LOAD_RATIO));
      continue;
    }
    memcpy(out->X, last, nx * sizeof(double));
    dl /= 2;
    if (rc != IBV_ESOLVE || dl < dl_min) {
      char msg[sizeof err->msg];
      snprintf(msg, sizeof msg, "%s", err->msg);
      free(last);
      ibv_leaflet_free(out);
      memset(out, 0, sizeof *out);
      return ibv_fail(err, rc,
                      "static load: no equilibrium beyond %.4g mmHg on the way to %.4g (steps down to a "
                      "ratio of %g): %s",
                      exp(l), pressure_mmHg, STATIC_LOAD_RATIO_MIN, msg);
    }
  }
  free(last);
  out->pressure = -pressure_mmHg * IBV_MMHG; /* exactly, not through exp(log) */
  return IBV_OK;
}

/* L/R - 1 of a link from point a to point b, if it carries a rest length. */
static int link_strain(const ibv_leaflet *lf, const ibv_link *l, int a, int b, double *E) {
  if (l->law != IBV_LINK_EXP && l->law != IBV_LINK_LINEAR) return 0;
  *E = ibv_dist3(lf->X + 3 * a, lf->X + 3 * b) / l->p2 - 1;
  return 1;
}

void ibv_static_shape_measure(const ibv_leaflet *lf, ibv_static_shape *s) {
  memset(s, 0, sizeof *s);
  int N = lf->N, K = lf->K, Ne = lf->N_each;
  long nc = 0, nr = 0;
  for (int k = 0; k < K; k++)
    for (int j = 0; j < N; j++) {
      int i = ibv_pt(lf, j, k);
      double E;
      if (link_strain(lf, &lf->circ[i], i, ibv_pt(lf, j + 1, k), &E)) s->strain_circ += E, nc++;
      if (k < K - 1 && link_strain(lf, &lf->radial[i], i, ibv_pt(lf, j, k + 1), &E)) s->strain_radial += E, nr++;
    }
  if (nc) s->strain_circ /= (double)nc;
  if (nr) s->strain_radial /= (double)nr;
  for (int m = 0; m < 3; m++) {
    for (int j = m * Ne; j < (m + 1) * Ne; j++)
      s->free_edge += ibv_dist3(lf->X + 3 * ibv_pt(lf, j, K - 1), lf->X + 3 * ibv_pt(lf, j + 1, K - 1)) / 3;
    const double *ring = lf->X + 3 * ibv_pt(lf, m * Ne + Ne / 2, 0);
    const double *edge = lf->X + 3 * ibv_pt(lf, m * Ne + Ne / 2, K - 1);
    double r = hypot(ring[0], ring[1]);
    if (r > 0) s->centre_reach -= (edge[0] * ring[0] + edge[1] * ring[1]) / r / 3;
  }
}
