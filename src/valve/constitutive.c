/* constitutive.c -- reference configuration, collagen law and tangent
 * moduli of constitutive.h (model.md §C6, §C12, §C14). */
#include "valve/constitutive.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "valve/equilibrium.h"

const char *const ibv_constitutive_variant_names[] = {"standard",   "linear",      "half_rate", "double_rate",
                                                      "low_strain", "high_strain", NULL};

void ibv_constitutive_params_default(ibv_constitutive_params *lp) {
  lp->linear = 0;
  lp->strain_circ = 0.15;
  lp->strain_radial = 0.54;
  lp->lambda_circ = IBV_LAMBDA_CIRC;
  lp->lambda_radial = IBV_LAMBDA_RADIAL;
  lp->thickness = 0.044;
}

int ibv_constitutive_variant(ibv_constitutive_params *lp, const char *name, ibv_err *err) {
  ibv_constitutive_params_default(lp);
  if (!strcmp(name, "standard")) return IBV_OK;
  if (!strcmp(name, "linear")) {
    lp->linear = 1;
    return IBV_OK;
  }
  if (!strcmp(name, "half_rate")) {
    lp->lambda_circ *= 0.5;
    lp->lambda_radial *= 0.5;
    return IBV_OK;
  }
  if (!strcmp(name, "double_rate")) {
    lp->lambda_circ *= 2;
    lp->lambda_radial *= 2;
    return IBV_OK;
  }
  /* both strains times 2/3 or 4/3 (model.md §C14) */
  if (!strcmp(name, "low_strain")) {
    lp->strain_circ *= 2.0 / 3.0;
    lp->strain_radial *= 2.0 / 3.0;
    return IBV_OK;
  }
  if (!strcmp(name, "high_strain")) {
    lp->strain_circ *= 4.0 / 3.0;
    lp->strain_radial *= 4.0 / 3.0;
    return IBV_OK;
  }
  return ibv_fail(err, IBV_EINPUT,
                  "law variant '%s': expected one of standard, linear, half_rate, double_rate, low_strain, "
                  "high_strain",
                  name);
}

int ibv_constitutive_params_check(const ibv_constitutive_params *lp, ibv_err *err) {
  struct {
    const char *name;
    double v;
  } pos[] = {{"strain_circ", lp->strain_circ},
             {"strain_radial", lp->strain_radial},
             {"lambda_circ", lp->lambda_circ},
             {"lambda_radial", lp->lambda_radial},
             {"thickness", lp->thickness}};
  for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
    if (!(pos[i].v > 0) || !isfinite(pos[i].v))
      return ibv_fail(err, IBV_EINPUT, "%s = %g: expected a finite value > 0", pos[i].name, pos[i].v);
  if (lp->linear != 0 && lp->linear != 1)
    return ibv_fail(err, IBV_EINPUT, "linear = %d: expected 0 (exponential) or 1 (linear)", lp->linear);
  return IBV_OK;
}

double ibv_collagen_tension(const ibv_link *link, double E, double *dtau_dE) {
  double t = 0, d = 0;
  if (E >= 0) {
    if (link->law == IBV_LINK_EXP) {
      double e = exp(link->lambda * E);
      t = link->p1 * (e - 1);
      d = link->p1 * link->lambda * e;
    } else if (link->law == IBV_LINK_LINEAR) {
      t = link->p1 * E;
      d = link->p1;
    }
  }
  if (dtau_dE) *dtau_dE = d;
  return t;
}

/* Replace a used link of current length L and force f by the collagen law. */
static ibv_link collagen_link(const ibv_link *old, double L, double f, double E, double lambda, int linear) {
  if (old->law == IBV_LINK_NONE) return *old;
  ibv_link l;
  l.p2 = L / (1 + E);
  if (linear) {
    l.law = IBV_LINK_LINEAR;
    l.p1 = f / E;
    l.lambda = 0;
  } else {
    l.law = IBV_LINK_EXP;
    l.p1 = f / expm1(lambda * E);
    l.lambda = lambda;
  }
  return l;
}

int ibv_reference_from_loaded(ibv_leaflet *ref, const ibv_leaflet *loaded, const ibv_constitutive_params *lp,
                              ibv_err *err) {
  memset(ref, 0, sizeof *ref);
  int rc = ibv_constitutive_params_check(lp, err);
  if (rc) return rc;
  if ((rc = ibv_leaflet_copy(ref, loaded, err))) return rc;
  size_t np = (size_t)loaded->N * loaded->K;
  double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
  if (!gc || !gr) {
    free(gc);
    free(gr);
    ibv_leaflet_free(ref);
    return ibv_fail(err, IBV_ENOMEM, "reference: out of memory");
  }
  ibv_link_forces(loaded, gc, gr);
  const double *X = loaded->X;
  for (int k = 0; k < loaded->K; k++)
    for (int j = 0; j < loaded->N; j++) {
      int i = ibv_pt(loaded, j, k);
      double Lc = ibv_dist3(X + 3 * i, X + 3 * ibv_pt(loaded, j + 1, k));
      ref->circ[i] = collagen_link(&loaded->circ[i], Lc, gc[i], lp->strain_circ, lp->lambda_circ, lp->linear);
      if (k < loaded->K - 1) {
        double Lr = ibv_dist3(X + 3 * i, X + 3 * ibv_pt(loaded, j, k + 1));
        ref->radial[i] = collagen_link(&loaded->radial[i], Lr, gr[i], lp->strain_radial, lp->lambda_radial, lp->linear);
      }
    }
  free(gc);
  free(gr);
  return IBV_OK;
}

ibv_stats ibv_kappa_stats(const ibv_leaflet *ref, int radial) {
  ibv_stats s = {0, DBL_MAX, -DBL_MAX, 0};
  const ibv_link *links = radial ? ref->radial : ref->circ;
  for (int i = 0; i < ref->N * ref->K; i++) {
    if (links[i].law == IBV_LINK_NONE) continue;
    double kappa = links[i].p1;
    s.count++;
    s.min = fmin(s.min, kappa);
    s.max = fmax(s.max, kappa);
    s.mean += kappa;
  }
  if (s.count) s.mean /= (double)s.count;
  return s;
}

double ibv_reference_free_edge(const ibv_leaflet *ref, int row_below) {
  int k = ref->K - 1 - (row_below ? 1 : 0);
  double s = 0;
  for (int j = 0; j < ref->N_each; j++) s += ref->circ[ibv_pt(ref, j, k)].p2;
  return s;
}

double ibv_reference_height(const ibv_leaflet *ref) {
  double s = 0;
  for (int k = 0; k < ref->K - 1; k++) s += ref->radial[ibv_pt(ref, ref->N_each / 2, k)].p2;
  return s;
}

/* dtau/dE of a link of current length L (0 for an unused link). */
static double link_dtau_dE(const ibv_link *link, double L) {
  if (link->law != IBV_LINK_EXP && link->law != IBV_LINK_LINEAR) return 0;
  double d;
  ibv_collagen_tension(link, L / link->p2 - 1, &d);
  return d;
}

int ibv_tangent_moduli(const ibv_leaflet *ref, double thickness, double *sigma_c, double *sigma_r, ibv_moduli *out,
                       ibv_err *err) {
  memset(out, 0, sizeof *out);
  if (!(thickness > 0)) return ibv_fail(err, IBV_EINPUT, "tangent moduli: thickness = %g must be > 0", thickness);
  const double *X = ref->X;
  double sum_c = 0, sum_r = 0;
  for (int k = 0; k < ref->K; k++)
    for (int j = 0; j < ref->N; j++) {
      int i = ibv_pt(ref, j, k), ie = ibv_pt(ref, j + 1, k), iw = ibv_pt(ref, j - 1, k);
      const double *x = X + 3 * i;
      /* circumferential: links to j+1 (owned here) and j-1 (owned by j-1) */
      double lc = 0;
      if (k > 0) lc += 0.5 * ibv_dist3(x, X + 3 * ibv_pt(ref, j, k - 1));
      if (k < ref->K - 1) lc += 0.5 * ibv_dist3(x, X + 3 * ibv_pt(ref, j, k + 1));
      double dc = link_dtau_dE(&ref->circ[i], ibv_dist3(x, X + 3 * ie)) +
                  link_dtau_dE(&ref->circ[iw], ibv_dist3(x, X + 3 * iw));
      double sc = dc / 2 / (lc * thickness);
      /* radial: links to k+1 (owned here) and k-1 (owned by (j,k-1)) */
      double lr = 0.5 * ibv_dist3(x, X + 3 * ie) + 0.5 * ibv_dist3(x, X + 3 * iw);
      double dr = 0;
      int nr = 0;
      if (k < ref->K - 1) {
        dr += link_dtau_dE(&ref->radial[i], ibv_dist3(x, X + 3 * ibv_pt(ref, j, k + 1)));
        nr++;
      }
      if (k > 0) {
        int is = ibv_pt(ref, j, k - 1);
        dr += link_dtau_dE(&ref->radial[is], ibv_dist3(x, X + 3 * is));
        nr++;
      }
      double sr = dr / nr / (lr * thickness);
      if (sigma_c) sigma_c[i] = sc;
      if (sigma_r) sigma_r[i] = sr;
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
    return ibv_fail(err, IBV_EINPUT, "tangent moduli: no link carries a collagen law (call ibv_reference_from_loaded)");
  out->circ_mean = sum_c / (double)out->circ_count;
  out->radial_mean = sum_r / (double)out->radial_count;
  out->ratio = out->circ_mean / out->radial_mean;
  return IBV_OK;
}
