/* equilibrium.c -- residual and analytic Jacobian of equilibrium.h. */
#include "valve/equilibrium.h"

#include <math.h>

void ibv_link_force(const ibv_link *link, double du, double L, double *g, double *dg) {
  switch (link->law) {
    case IBV_LINK_DECREASING: {
      double alpha = link->p1, ad = link->p2 * du, q = L * L + ad * ad;
      *g = du * alpha * L * L / q;
      *dg = du * alpha * 2 * L * ad * ad / (q * q);
      return;
    }
    case IBV_LINK_EXP: {
      double kappa = link->p1, R = link->p2, E = L / R - 1;
      if (E >= 0) {
        double e = exp(link->lambda * E);
        *g = kappa * (e - 1);
        *dg = kappa * link->lambda * e / R;
      } else {
        *g = *dg = 0;
      }
      return;
    }
    case IBV_LINK_LINEAR: {
      double kappa = link->p1, R = link->p2, E = L / R - 1;
      if (E >= 0) {
        *g = kappa * E;
        *dg = kappa / R;
      } else {
        *g = *dg = 0;
      }
      return;
    }
    case IBV_LINK_NONE:
    default: *g = *dg = 0; return;
  }
}

/* The (up to) four neighbours of (j,k) with the links that join them. */
typedef struct neighbours {
  int n;
  int pt[4];
  const ibv_link *link[4];
} neighbours;

static neighbours find_neighbours(const ibv_leaflet *lf, int j, int k) {
  neighbours nb = {0, {0}, {0}};
  nb.pt[nb.n] = ibv_pt(lf, j + 1, k);
  nb.link[nb.n++] = &lf->circ[ibv_pt(lf, j, k)];
  nb.pt[nb.n] = ibv_pt(lf, j - 1, k);
  nb.link[nb.n++] = &lf->circ[ibv_pt(lf, j - 1, k)];
  if (k < lf->K - 1) {
    nb.pt[nb.n] = ibv_pt(lf, j, k + 1);
    nb.link[nb.n++] = &lf->radial[ibv_pt(lf, j, k)];
  }
  if (k > 0) {
    nb.pt[nb.n] = ibv_pt(lf, j, k - 1);
    nb.link[nb.n++] = &lf->radial[ibv_pt(lf, j, k - 1)];
  }
  return nb;
}

static void sub3(double *out, const double *a, const double *b) {
  for (int d = 0; d < 3; d++) out[d] = a[d] - b[d];
}
static double norm3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

/* Pressure stencil of model.md §C3: A, B and the weight m at (j,k); the "k+1" and
 * "k-1" points actually used are returned in up, down. */
static double pressure_stencil(const ibv_leaflet *lf, int j, int k, double *A, double *B, int *up, int *down) {
  const double *X = lf->X;
  sub3(A, X + 3 * ibv_pt(lf, j + 1, k), X + 3 * ibv_pt(lf, j - 1, k));
  double m = 0.25;
  *up = (k < lf->K - 1) ? ibv_pt(lf, j, k + 1) : ibv_pt(lf, j, k);
  *down = (k > 0) ? ibv_pt(lf, j, k - 1) : ibv_pt(lf, j, k);
  if (k == lf->K - 1 || k == 0) m *= 2; /* one-sided B (k = 0 is held in every solve: no effect there) */
  sub3(B, X + 3 * *up, X + 3 * *down);
  return m;
}

void ibv_equilibrium_residual(const ibv_leaflet *lf, double *F) {
  const double *X = lf->X;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < lf->N * lf->K; i++) {
    int r = lf->unknown[i];
    if (r < 0) continue;
    int j = i % lf->N, k = i / lf->N, up, down;
    double A[3], B[3], f[3];
    double pm = lf->pressure * pressure_stencil(lf, j, k, A, B, &up, &down);
    f[0] = pm * (A[1] * B[2] - A[2] * B[1]);
    f[1] = pm * (A[2] * B[0] - A[0] * B[2]);
    f[2] = pm * (A[0] * B[1] - A[1] * B[0]);
    neighbours nb = find_neighbours(lf, j, k);
    for (int q = 0; q < nb.n; q++) {
      double D[3], g, dg;
      sub3(D, X + 3 * nb.pt[q], X + 3 * i);
      double L = norm3(D);
      ibv_link_force(nb.link[q], lf->du, L, &g, &dg);
      for (int d = 0; d < 3; d++) f[d] += g * D[d] / L;
    }
    for (int d = 0; d < 3; d++) F[3 * r + d] = f[d];
  }
}

long ibv_equilibrium_nnz(const ibv_leaflet *lf) {
  long blocks = 0;
  for (int i = 0; i < lf->N * lf->K; i++) {
    if (lf->unknown[i] < 0) continue;
    /* per link: the diagonal block and (if unknown) the neighbour block;
       pressure: up to four neighbour blocks (the free-edge "up" is the diagonal) */
    blocks += 2 * 4 + 4;
  }
  return 9 * blocks;
}

typedef struct triplets {
  int *Ti, *Tj;
  double *Tx;
  long n;
} triplets;

/* Append the 3x3 block M (row-major) at block (row r, col c), scaled by s. */
static void put_block(triplets *t, int r, int c, const double M[9], double s) {
  if (r < 0 || c < 0) return;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      t->Ti[t->n] = 3 * r + a;
      t->Tj[t->n] = 3 * c + b;
      t->Tx[t->n] = s * M[3 * a + b];
      t->n++;
    }
}

static void cross_matrix(double M[9], const double v[3]) {
  M[0] = 0;
  M[1] = -v[2];
  M[2] = v[1];
  M[3] = v[2];
  M[4] = 0;
  M[5] = -v[0];
  M[6] = -v[1];
  M[7] = v[0];
  M[8] = 0;
}

long ibv_equilibrium_jacobian(const ibv_leaflet *lf, int *Ti, int *Tj, double *Tx) {
  triplets t = {Ti, Tj, Tx, 0};
  const double *X = lf->X;
  for (int i = 0; i < lf->N * lf->K; i++) {
    int r = lf->unknown[i];
    if (r < 0) continue;
    int j = i % lf->N, k = i / lf->N, up, down;
    neighbours nb = find_neighbours(lf, j, k);
    for (int q = 0; q < nb.n; q++) {
      double D[3], g, dg, Kb[9];
      sub3(D, X + 3 * nb.pt[q], X + 3 * i);
      double L = norm3(D);
      ibv_link_force(nb.link[q], lf->du, L, &g, &dg);
      /* df/dY = dg P + (g/L)(I - P) */
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
          double P = D[a] * D[b] / (L * L);
          Kb[3 * a + b] = dg * P + (g / L) * ((a == b) - P);
        }
      put_block(&t, r, r, Kb, -1.0);
      put_block(&t, r, lf->unknown[nb.pt[q]], Kb, 1.0);
    }
    double A[3], B[3], CA[9], CB[9];
    double pm = lf->pressure * pressure_stencil(lf, j, k, A, B, &up, &down);
    cross_matrix(CA, A);
    cross_matrix(CB, B);
    put_block(&t, r, lf->unknown[ibv_pt(lf, j + 1, k)], CB, -pm);
    put_block(&t, r, lf->unknown[ibv_pt(lf, j - 1, k)], CB, pm);
    put_block(&t, r, lf->unknown[up], CA, pm);
    put_block(&t, r, lf->unknown[down], CA, -pm);
  }
  return t.n;
}

void ibv_link_forces(const ibv_leaflet *lf, double *g_circ, double *g_radial) {
  for (int i = 0; i < lf->N * lf->K; i++) {
    int j = i % lf->N, k = i / lf->N;
    double D[3], dg;
    sub3(D, lf->X + 3 * ibv_pt(lf, j + 1, k), lf->X + 3 * i);
    ibv_link_force(&lf->circ[i], lf->du, norm3(D), &g_circ[i], &dg);
    g_radial[i] = 0;
    if (k < lf->K - 1) {
      sub3(D, lf->X + 3 * ibv_pt(lf, j, k + 1), lf->X + 3 * i);
      ibv_link_force(&lf->radial[i], lf->du, norm3(D), &g_radial[i], &dg);
    }
  }
}
