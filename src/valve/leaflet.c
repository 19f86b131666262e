/* leaflet.c -- mesh, annulus skeleton and initial guess of leaflet.h.
 *
 * Annulus (model.md §C1): X(j,0) = (r cos th_j, r sin th_j, h1 8 |x_j - 1/2|^3)
 * with th_j = 2 pi j/N and x_j = (j mod N_each)/N_each, so each cusp is a
 * cubic scallop with z = 0 at its centre and z = h1 = 0.9 r at the
 * commissures. Commissure m sits at column m N_each, angle 2 pi m/3; its tip
 * is C_m = (r cos th, r sin th, 1.4 r).
 *
 * Initial guess (model.md §C5): the free edge of each leaflet is two straight
 * segments, tip C_m -> axis point c = (0, 0, z_c) -> tip C_{m+1}, with
 * z_c = rho + (1.4 r - rho)/2 and rho = 2 pi r / 6. Every column is then the
 * straight segment from its annulus point to its free-edge point, divided
 * evenly in k. The commissure columns come out as vertical segments from
 * height 0.9 r to 1.4 r: they are Dirichlet and never move. */
#include "valve/leaflet.h"

#include "valve/loaded.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double ibv_annulus_z(const ibv_leaflet *lf, double h1, int j) {
  double x = (double)(((j % lf->N_each) + lf->N_each) % lf->N_each) / lf->N_each;
  double s = fabs(x - 0.5);
  return h1 * 8.0 * s * s * s;
}

void ibv_leaflet_free(ibv_leaflet *lf) {
  free(lf->X);
  free(lf->dirichlet);
  free(lf->unknown);
  free(lf->circ);
  free(lf->radial);
  memset(lf, 0, sizeof *lf);
}

int ibv_leaflet_copy(ibv_leaflet *dst, const ibv_leaflet *src, ibv_err *err) {
  *dst = *src;
  size_t np = (size_t)src->N * src->K;
  dst->X = malloc(3 * np * sizeof(double));
  dst->dirichlet = malloc(np);
  dst->unknown = malloc(np * sizeof(int));
  dst->circ = malloc(np * sizeof(ibv_link));
  dst->radial = malloc(np * sizeof(ibv_link));
  if (!dst->X || !dst->dirichlet || !dst->unknown || !dst->circ || !dst->radial) {
    ibv_leaflet_free(dst);
    return ibv_fail(err, IBV_ENOMEM, "leaflet: out of memory copying N = %d", src->N);
  }
  memcpy(dst->X, src->X, 3 * np * sizeof(double));
  memcpy(dst->dirichlet, src->dirichlet, np);
  memcpy(dst->unknown, src->unknown, np * sizeof(int));
  memcpy(dst->circ, src->circ, np * sizeof(ibv_link));
  memcpy(dst->radial, src->radial, np * sizeof(ibv_link));
  return IBV_OK;
}

void ibv_leaflet_number_unknowns(ibv_leaflet *lf) {
  int n = 0;
  for (int i = 0; i < lf->N * lf->K; i++) lf->unknown[i] = lf->dirichlet[i] ? -1 : n++;
  lf->n_unknown_points = n;
}

void ibv_leaflet_get_unknowns(const ibv_leaflet *lf, double *x) {
  for (int i = 0; i < lf->N * lf->K; i++)
    if (lf->unknown[i] >= 0) memcpy(x + 3 * lf->unknown[i], lf->X + 3 * i, 3 * sizeof(double));
}

void ibv_leaflet_set_unknowns(ibv_leaflet *lf, const double *x) {
  for (int i = 0; i < lf->N * lf->K; i++)
    if (lf->unknown[i] >= 0) memcpy(lf->X + 3 * i, x + 3 * lf->unknown[i], 3 * sizeof(double));
}

static void lerp(double *out, const double *a, const double *b, double t) {
  for (int d = 0; d < 3; d++) out[d] = (1 - t) * a[d] + t * b[d];
}

int ibv_leaflet_create(ibv_leaflet *lf, const ibv_loaded_params *p, ibv_err *err) {
  memset(lf, 0, sizeof *lf);
  int rc = ibv_loaded_params_check(p, err);
  if (rc) return rc;
  int N = p->N, Ne = N / 3, K = Ne / 2 + 1, np = N * K;
  lf->N = N;
  lf->N_each = Ne;
  lf->K = K;
  lf->du = 1.0 / N;
  lf->radius = p->radius;
  double p_phys = p->pressure_mmHg * IBV_MMHG;
  lf->pressure = -p_phys; /* outward normal convention of the residual (model.md §C3) */
  lf->X = calloc(3 * (size_t)np, sizeof(double));
  lf->dirichlet = calloc((size_t)np, 1);
  lf->unknown = calloc((size_t)np, sizeof(int));
  lf->circ = calloc((size_t)np, sizeof(ibv_link));
  lf->radial = calloc((size_t)np, sizeof(ibv_link));
  if (!lf->X || !lf->dirichlet || !lf->unknown || !lf->circ || !lf->radial) {
    ibv_leaflet_free(lf);
    return ibv_fail(err, IBV_ENOMEM, "leaflet: out of memory for N = %d", N);
  }
  double r = p->radius, h1 = p->h1_factor * r, tip = p->tip_factor * r;

  /* annulus row */
  for (int j = 0; j < N; j++) {
    double th = 2 * IBV_PI * j / N, *x = lf->X + 3 * ibv_pt(lf, j, 0);
    x[0] = r * cos(th);
    x[1] = r * sin(th);
    x[2] = ibv_annulus_z(lf, h1, j);
  }
  /* free edge: tip -> axis point -> next tip */
  double rho = 2 * IBV_PI * r / 6, centre[3] = {0, 0, rho + 0.5 * (tip - rho)};
  for (int m = 0; m < 3; m++) {
    int j0 = m * Ne;
    double th0 = 2 * IBV_PI * m / 3, th1 = 2 * IBV_PI * (m + 1) / 3;
    double c0[3] = {r * cos(th0), r * sin(th0), tip}, c1[3] = {r * cos(th1), r * sin(th1), tip};
    int half = Ne / 2;
    lerp(lf->X + 3 * ibv_pt(lf, j0, K - 1), c0, c0, 0);
    for (int i = 1; i <= half; i++) lerp(lf->X + 3 * ibv_pt(lf, j0 + i, K - 1), c0, centre, (double)i / half);
    for (int i = 1; i < half; i++) lerp(lf->X + 3 * ibv_pt(lf, j0 + half + i, K - 1), centre, c1, (double)i / half);
  }
  /* interior rows: straight segments in k */
  for (int k = 1; k < K - 1; k++)
    for (int j = 0; j < N; j++)
      lerp(lf->X + 3 * ibv_pt(lf, j, k), lf->X + 3 * ibv_pt(lf, j, 0), lf->X + 3 * ibv_pt(lf, j, K - 1),
           (double)k / (K - 1));

  /* boundary sets */
  for (int j = 0; j < N; j++) lf->dirichlet[ibv_pt(lf, j, 0)] = 1;
  for (int m = 0; m < 3; m++)
    for (int k = 0; k < K; k++) lf->dirichlet[ibv_pt(lf, m * Ne, k)] = 1;
  ibv_leaflet_number_unknowns(lf);

  /* decreasing-tension law on every link that touches an unknown (model.md §C2) */
  double tension_base = p_phys / p->tension_ratio;
  double alpha = p->alpha_factor * tension_base, beta = p->beta_factor * tension_base;
  for (int k = 0; k < K; k++) {
    double t = (double)k / (K - 1), a = (1 - t) * p->a_annulus + t * p->a_free_edge;
    for (int j = 0; j < N; j++) {
      int i = ibv_pt(lf, j, k), ic = ibv_pt(lf, j + 1, k);
      if (!(lf->dirichlet[i] && lf->dirichlet[ic])) lf->circ[i] = (ibv_link){IBV_LINK_DECREASING, alpha, a, 0};
      if (k < K - 1 && !(lf->dirichlet[i] && lf->dirichlet[ibv_pt(lf, j, k + 1)]))
        lf->radial[i] = (ibv_link){IBV_LINK_DECREASING, beta, p->b, 0};
    }
  }
  return IBV_OK;
}

double ibv_leaflet_height(const ibv_leaflet *lf) {
  int j = lf->N_each / 2;
  double s = 0;
  for (int k = 0; k < lf->K - 1; k++) {
    const double *a = lf->X + 3 * ibv_pt(lf, j, k), *b = lf->X + 3 * ibv_pt(lf, j, k + 1);
    s += sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return s;
}

double ibv_leaflet_free_edge(const ibv_leaflet *lf) {
  double s = 0;
  for (int j = 1; j <= lf->N_each; j++) {
    const double *a = lf->X + 3 * ibv_pt(lf, j, lf->K - 1), *b = lf->X + 3 * ibv_pt(lf, j - 1, lf->K - 1);
    s += sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return s;
}

void ibv_leaflet_normals(const ibv_leaflet *lf, double *normals) {
  const double *X = lf->X;
  for (int k = 0; k < lf->K; k++)
    for (int j = 0; j < lf->N; j++) {
      const double *e = X + 3 * ibv_pt(lf, j + 1, k), *w = X + 3 * ibv_pt(lf, j - 1, k);
      const double *up = X + 3 * ibv_pt(lf, j, k < lf->K - 1 ? k + 1 : k);
      const double *dn = X + 3 * ibv_pt(lf, j, k > 0 ? k - 1 : k);
      double A[3], B[3], n[3];
      for (int d = 0; d < 3; d++) {
        A[d] = e[d] - w[d];
        B[d] = up[d] - dn[d];
      }
      n[0] = A[1] * B[2] - A[2] * B[1];
      n[1] = A[2] * B[0] - A[0] * B[2];
      n[2] = A[0] * B[1] - A[1] * B[0];
      double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int d = 0; d < 3; d++) normals[3 * ibv_pt(lf, j, k) + d] = n[d] / len;
    }
}
