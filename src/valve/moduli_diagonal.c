/* moduli_diagonal.c -- the diagonal tangent-modulus estimator (moduli_diagonal.h). */
#include "valve/moduli_diagonal.h"

#include <string.h>

static double dtau(const ibv_link *link, double L) {
  if (link->law != IBV_LINK_EXP && link->law != IBV_LINK_LINEAR) return 0;
  double d;
  ibv_collagen_tension(link, L / link->p2 - 1, &d);
  return d;
}

int ibv_tangent_moduli_diagonal(const ibv_leaflet *ref, double thickness, ibv_moduli *out, ibv_err *err) {
  memset(out, 0, sizeof *out);
  if (!(thickness > 0)) return ibv_fail(err, IBV_EINPUT, "tangent moduli: thickness = %g must be > 0", thickness);
  const double *X = ref->X;
  double sum_c = 0, sum_r = 0;
  for (int k = 0; k < ref->K; k++)
    for (int j = 0; j < ref->N; j++) {
      int i = ibv_pt(ref, j, k);
      if (ref->dirichlet[i]) continue;
      const double *x = X + 3 * i;
      double sc = 0, sr = 0;
      int nc = 0, nr = 0;
      for (int s = -1; s <= 1; s += 2) { /* circumferential links to (j+s, k) */
        int in = ibv_pt(ref, j + s, k);
        const ibv_link *l = s > 0 ? &ref->circ[i] : &ref->circ[in];
        double len = 0;
        for (int t = -1; t <= 1; t += 2)
          if (k + t >= 0 && k + t < ref->K) len += 0.5 * ibv_dist3(x, X + 3 * ibv_pt(ref, j + s, k + t));
        sc += dtau(l, ibv_dist3(x, X + 3 * in)) / (len * thickness);
        nc++;
      }
      for (int t = -1; t <= 1; t += 2) { /* radial links to (j, k+t) */
        if (k + t < 0 || k + t >= ref->K) continue;
        int in = ibv_pt(ref, j, k + t);
        const ibv_link *l = t > 0 ? &ref->radial[i] : &ref->radial[in];
        double len = 0;
        for (int s = -1; s <= 1; s += 2) len += 0.5 * ibv_dist3(x, X + 3 * ibv_pt(ref, j + s, k + t));
        sr += dtau(l, ibv_dist3(x, X + 3 * in)) / (len * thickness);
        nr++;
      }
      sc /= nc;
      sr /= nr;
      if (sc != 0) {
        sum_c += sc;
        out->circ_count++;
      }
      if (sr != 0) {
        sum_r += sr;
        out->radial_count++;
      }
    }
  if (!out->circ_count || !out->radial_count)
    return ibv_fail(err, IBV_EINPUT,
                    "tangent moduli (diagonal estimator): no unknown point with a collagen-law link (%ld circumferential, "
                    "%ld radial)",
                    (long)out->circ_count, (long)out->radial_count);
  out->circ_mean = sum_c / (double)out->circ_count;
  out->radial_mean = sum_r / (double)out->radial_count;
  out->ratio = out->circ_mean / out->radial_mean;
  return IBV_OK;
}
