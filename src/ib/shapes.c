/* shapes.c -- ring stacks, icospheres and target sheets (shapes.h). */
#include "ib/shapes.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int ibv_shape_rings(ibv_structure *s, double xc, double yc, double R, int ntheta, int nz, double z0, double dz,
                    double kappa, double rest, ibv_err *err) {
  if (ntheta < 3 || nz < 1 || !(R > 0)) return ibv_fail(err, IBV_EINPUT, "rings: need ntheta >= 3, nz >= 1, R > 0");
  size_t n = (size_t)ntheta * (size_t)nz;
  int st = ibv_structure_alloc(s, n, n, 0, err);
  if (st) return st;
  const double twopi = 6.283185307179586;
  for (int l = 0; l < nz; l++)
    for (int i = 0; i < ntheta; i++) {
      size_t v = (size_t)l * ntheta + i;
      double th = twopi * i / ntheta;
      s->X[3 * v] = xc + R * cos(th);
      s->X[3 * v + 1] = yc + R * sin(th);
      s->X[3 * v + 2] = z0 + l * dz;
      s->ends[2 * v] = (int)v;
      s->ends[2 * v + 1] = (int)((size_t)l * ntheta + (i + 1) % ntheta);
      s->kappa[v] = kappa;
      s->rest[v] = rest;
      s->law[v] = IBV_SPRING_LINEAR;
    }
  return IBV_OK;
}

int ibv_shape_curve(ibv_structure *s, const ibv_curve_params *p, ibv_err *err) {
  if (p->n < 3) return ibv_fail(err, IBV_EINPUT, "curve: n = %d, expected n >= 3", p->n);
  if (!(p->a > 0) || !(p->b > 0))
    return ibv_fail(err, IBV_EINPUT, "curve: semi-axes a = %g, b = %g, expected > 0", p->a, p->b);
  if (!(p->depth > 0)) return ibv_fail(err, IBV_EINPUT, "curve: depth = %g, expected > 0", p->depth);
  if (!(p->tension >= 0)) return ibv_fail(err, IBV_EINPUT, "curve: tension = %g, expected >= 0", p->tension);
  if (p->tension == 0 && !(p->modulus >= 0))
    return ibv_fail(err, IBV_EINPUT, "curve: modulus = %g, expected >= 0", p->modulus);
  if (p->tension == 0 && !(p->rest_fraction > 0 && p->rest_fraction <= 1))
    return ibv_fail(err, IBV_EINPUT, "curve: rest_fraction = %g, expected 0 < rest_fraction <= 1", p->rest_fraction);
  const size_t n = (size_t)p->n;
  int st = ibv_structure_alloc(s, n, n, 0, err);
  if (st) return st;
  for (size_t i = 0; i < n; i++) {
    double t = 2 * IBV_PI * (double)i / (double)n;
    s->X[3 * i] = p->centre[0] + p->a * cos(t);
    s->X[3 * i + 1] = p->centre[1] + p->b * sin(t);
    s->X[3 * i + 2] = p->centre[2];
  }
  for (size_t i = 0; i < n; i++) {
    size_t j = (i + 1) % n;
    double L = hypot(s->X[3 * j] - s->X[3 * i], s->X[3 * j + 1] - s->X[3 * i + 1]);
    s->ends[2 * i] = (int)i;
    s->ends[2 * i + 1] = (int)j;
    s->law[i] = IBV_SPRING_LINEAR;
    if (p->tension > 0) {
      s->rest[i] = 0;
      s->kappa[i] = p->tension * p->depth / L;
    } else {
      s->rest[i] = p->rest_fraction * L;
      s->kappa[i] = p->modulus * p->depth / s->rest[i];
    }
  }
  return IBV_OK;
}

int ibv_shape_cylinder(ibv_structure *s, const ibv_cylinder_params *p, int **faces, size_t *nf, ibv_err *err) {
  if (faces) *faces = NULL;
  if (nf) *nf = 0;
  if (faces && !nf) return ibv_fail(err, IBV_EINPUT, "cylinder: faces asked for without a count (nf)");
  if (p->nz < 1 || !(p->dz > 0) || !isfinite(p->dz))
    return ibv_fail(err, IBV_EINPUT, "cylinder: nz = %d rings, dz = %g cm, expected nz >= 1 and dz > 0", p->nz, p->dz);
  if (!(p->axial_modulus >= 0) || !isfinite(p->axial_modulus))
    return ibv_fail(err, IBV_EINPUT, "cylinder: axial_modulus = %g, expected >= 0 (dyn/cm)", p->axial_modulus);
  ibv_curve_params cp = p->ring;
  cp.depth = p->dz;
  ibv_structure ring;
  int st = ibv_shape_curve(&ring, &cp, err); /* ring 0: its checks are the cylinder's */
  if (st) return st;
  const size_t n = (size_t)cp.n, nz = (size_t)p->nz, nax = p->axial_modulus > 0 ? n * (nz - 1) : 0;
  st = ibv_structure_alloc(s, n * nz, n * nz + nax, 0, err);
  if (st) {
    ibv_structure_free(&ring);
    return st;
  }
  for (size_t l = 0; l < nz; l++)
    for (size_t i = 0; i < n; i++) {
      size_t v = l * n + i;
      s->X[3 * v] = ring.X[3 * i];
      s->X[3 * v + 1] = ring.X[3 * i + 1];
      s->X[3 * v + 2] = cp.centre[2] + (double)l * p->dz;
      s->ends[2 * v] = (int)(l * n + (size_t)ring.ends[2 * i]);
      s->ends[2 * v + 1] = (int)(l * n + (size_t)ring.ends[2 * i + 1]);
      s->kappa[v] = ring.kappa[i];
      s->rest[v] = ring.rest[i];
      s->law[v] = ring.law[i];
    }
  for (size_t q = 0; q < nax; q++) {
    size_t i = q % n, e = n * nz + q;
    double Lm =
        hypot(ring.X[3 * i] - ring.X[3 * ((i + n - 1) % n)], ring.X[3 * i + 1] - ring.X[3 * ((i + n - 1) % n) + 1]);
    double Lp = hypot(ring.X[3 * ((i + 1) % n)] - ring.X[3 * i], ring.X[3 * ((i + 1) % n) + 1] - ring.X[3 * i + 1]);
    s->ends[2 * e] = (int)q;
    s->ends[2 * e + 1] = (int)(q + n);
    s->rest[e] = p->dz;
    s->kappa[e] = p->axial_modulus * 0.5 * (Lm + Lp) / p->dz;
    s->law[e] = IBV_SPRING_LINEAR;
  }
  ibv_structure_free(&ring);
  if (faces && nz >= 2) {
    size_t m = 2 * n * (nz - 1);
    int *f = malloc(3 * m * sizeof *f);
    if (!f) {
      ibv_structure_free(s);
      return ibv_fail(err, IBV_ENOMEM, "cylinder: out of memory");
    }
    for (size_t l = 0; l + 1 < nz; l++)
      for (size_t i = 0; i < n; i++) {
        int a = (int)(l * n + i), b = (int)(l * n + (i + 1) % n), c = b + (int)n, d = a + (int)n;
        int *t = f + 6 * (l * n + i);
        t[0] = a, t[1] = b, t[2] = c;
        t[3] = a, t[4] = c, t[5] = d;
      }
    *faces = f;
    *nf = m;
  }
  return IBV_OK;
}

double ibv_shape_perimeter(const double *X, int n) {
  double P = 0.0;
  for (int i = 0; i < n; i++) {
    const double *p = X + 3 * i, *q = X + 3 * ((i + 1) % n);
    P += sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]));
  }
  return P;
}

double ibv_shape_ring_area(const double *X, int ntheta, int l) {
  double a = 0.0;
  for (int i = 0; i < ntheta; i++) {
    const double *p = X + 3 * ((size_t)l * ntheta + i);
    const double *q = X + 3 * ((size_t)l * ntheta + (i + 1) % ntheta);
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

double ibv_shape_volume(const double *X, const int *faces, size_t nf) {
  double v = 0.0;
  for (size_t f = 0; f < nf; f++) {
    const double *a = X + 3 * faces[3 * f], *b = X + 3 * faces[3 * f + 1], *c = X + 3 * faces[3 * f + 2];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

/* Edge -> midpoint vertex map by open addressing on the key (min, max). */
typedef struct edge_map {
  uint64_t *key;
  int *val;
  size_t cap;
} edge_map;

static int midpoint(edge_map *m, double *X, int *nv, int a, int b) {
  int lo = a < b ? a : b, hi = a < b ? b : a;
  uint64_t key = ((uint64_t)lo << 32) | (uint64_t)hi;
  size_t h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) % m->cap;
  while (m->key[h] != UINT64_MAX) {
    if (m->key[h] == key) return m->val[h];
    h = (h + 1) % m->cap;
  }
  int v = (*nv)++;
  for (int d = 0; d < 3; d++) X[3 * v + d] = 0.5 * (X[3 * a + d] + X[3 * b + d]);
  m->key[h] = key;
  m->val[h] = v;
  return v;
}

static int cmp_edge(const void *p, const void *q) {
  const int *a = p, *b = q;
  return a[0] != b[0] ? (a[0] > b[0]) - (a[0] < b[0]) : (a[1] > b[1]) - (a[1] < b[1]);
}

int ibv_shape_icosphere(ibv_structure *s, const double centre[3], double R, int level, double kappa, double rest,
                        int **faces_out, size_t *nf_out, ibv_err *err) {
  if (level < 0 || level > 8 || !(R > 0))
    return ibv_fail(err, IBV_EINPUT, "icosphere: level %d (0..8), R %g", level, R);
  if (faces_out && !nf_out) return ibv_fail(err, IBV_EINPUT, "icosphere: faces asked for without a count (nf)");
  size_t nvmax = 10 * ((size_t)1 << (2 * level)) + 2, nfmax = 20 * ((size_t)1 << (2 * level));
  double *X = malloc(3 * nvmax * sizeof(double));
  int *F = malloc(3 * nfmax * sizeof(int)), *G = malloc(3 * nfmax * sizeof(int));
  edge_map m = {malloc(4 * nfmax * sizeof(uint64_t)), malloc(4 * nfmax * sizeof(int)), 4 * nfmax};
  int *E = malloc(3 * nfmax * 2 * sizeof(int));
  int st = IBV_OK;
  if (!X || !F || !G || !m.key || !m.val || !E) {
    st = ibv_fail(err, IBV_ENOMEM, "icosphere: out of memory");
    goto done;
  }
  /* icosahedron: (0, +-1, +-phi) and its cyclic permutations; faces are the
   * triples of vertices mutually at distance 2, oriented outward */
  const double ph = 0.5 * (1.0 + sqrt(5.0));
  int nv = 0;
  for (int p = 0; p < 3; p++)
    for (int s1 = -1; s1 <= 1; s1 += 2)
      for (int s2 = -1; s2 <= 1; s2 += 2) {
        double v[3];
        v[p] = 0.0;
        v[(p + 1) % 3] = s1;
        v[(p + 2) % 3] = s2 * ph;
        memcpy(X + 3 * nv++, v, sizeof v);
      }
  size_t nf = 0;
  for (int a = 0; a < 12; a++)
    for (int b = a + 1; b < 12; b++)
      for (int c = b + 1; c < 12; c++) {
        double dab = 0, dbc = 0, dca = 0;
        for (int d = 0; d < 3; d++) {
          dab += pow(X[3 * a + d] - X[3 * b + d], 2);
          dbc += pow(X[3 * b + d] - X[3 * c + d], 2);
          dca += pow(X[3 * c + d] - X[3 * a + d], 2);
        }
        if (fabs(dab - 4) < 1e-9 && fabs(dbc - 4) < 1e-9 && fabs(dca - 4) < 1e-9) {
          F[3 * nf] = a;
          F[3 * nf + 1] = b;
          F[3 * nf + 2] = c;
          nf++;
        }
      }
  for (int lv = 0; lv < level; lv++) {
    for (size_t q = 0; q < m.cap; q++) m.key[q] = UINT64_MAX;
    size_t ng = 0;
    for (size_t f = 0; f < nf; f++) {
      int a = F[3 * f], b = F[3 * f + 1], c = F[3 * f + 2];
      int ab = midpoint(&m, X, &nv, a, b), bc = midpoint(&m, X, &nv, b, c), ca = midpoint(&m, X, &nv, c, a);
      int t[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}};
      memcpy(G + 3 * ng, t, sizeof t);
      ng += 4;
    }
    int *tmp = F;
    F = G;
    G = tmp;
    nf = ng;
  }
  /* project, scale, orient outward */
  for (int v = 0; v < nv; v++) {
    double r = sqrt(X[3 * v] * X[3 * v] + X[3 * v + 1] * X[3 * v + 1] + X[3 * v + 2] * X[3 * v + 2]);
    for (int d = 0; d < 3; d++) X[3 * v + d] *= R / r;
  }
  for (size_t f = 0; f < nf; f++) {
    int *t = F + 3 * f;
    double *a = X + 3 * t[0], *b = X + 3 * t[1], *c = X + 3 * t[2];
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double nrm[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if (nrm[0] * a[0] + nrm[1] * a[1] + nrm[2] * a[2] < 0) {
      int x = t[1];
      t[1] = t[2];
      t[2] = x;
    }
  }
  /* unique edges */
  size_t ne = 0;
  for (size_t f = 0; f < nf; f++)
    for (int e = 0; e < 3; e++) {
      int a = F[3 * f + e], b = F[3 * f + (e + 1) % 3];
      E[2 * ne] = a < b ? a : b;
      E[2 * ne + 1] = a < b ? b : a;
      ne++;
    }
  qsort(E, ne, 2 * sizeof(int), cmp_edge);
  size_t nu = 0;
  for (size_t e = 0; e < ne; e++)
    if (nu == 0 || E[2 * e] != E[2 * (nu - 1)] || E[2 * e + 1] != E[2 * (nu - 1) + 1]) {
      E[2 * nu] = E[2 * e];
      E[2 * nu + 1] = E[2 * e + 1];
      nu++;
    }
  st = ibv_structure_alloc(s, (size_t)nv, nu, 0, err);
  if (st) goto done;
  for (int v = 0; v < nv; v++)
    for (int d = 0; d < 3; d++) s->X[3 * v + d] = centre[d] + X[3 * v + d];
  for (size_t e = 0; e < nu; e++) {
    s->ends[2 * e] = E[2 * e];
    s->ends[2 * e + 1] = E[2 * e + 1];
    s->kappa[e] = kappa;
    s->rest[e] = rest;
    s->law[e] = IBV_SPRING_LINEAR;
  }
  if (faces_out) {
    *faces_out = F;
    *nf_out = nf;
    F = NULL;
  }
done:
  free(X);
  free(F);
  free(G);
  free(m.key);
  free(m.val);
  free(E);
  return st;
}

int ibv_shape_sheet(ibv_structure *s, double x0, double y0, int nx, int ny, double ds, double z0, int layers, double dz,
                    double kt, ibv_err *err) {
  if (nx < 1 || ny < 1 || layers < 1 || !(ds > 0))
    return ibv_fail(err, IBV_EINPUT, "sheet: need nx, ny, layers >= 1 and ds > 0");
  size_t n = (size_t)nx * ny * layers;
  int st = ibv_structure_alloc(s, n, 0, n, err);
  if (st) return st;
  size_t v = 0;
  for (int l = 0; l < layers; l++)
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < nx; i++, v++) {
        double p[3] = {x0 + i * ds, y0 + j * ds, z0 + l * dz};
        memcpy(s->X + 3 * v, p, sizeof p);
        memcpy(s->tX + 3 * v, p, sizeof p);
        s->tindex[v] = (int)v;
        s->tkappa[v] = kt;
      }
  return IBV_OK;
}

/* Spring q of a line: law 0 from a to b at its initial length R, kappa = modulus / R. */
static void line_spring(ibv_structure *s, size_t q, size_t a, size_t b, double modulus) {
  double R = hypot(s->X[3 * b] - s->X[3 * a], s->X[3 * b + 1] - s->X[3 * a + 1]);
  s->ends[2 * q] = (int)a;
  s->ends[2 * q + 1] = (int)b;
  s->law[q] = IBV_SPRING_LINEAR;
  s->rest[q] = R;
  s->kappa[q] = modulus / R;
}

int ibv_shape_line(ibv_structure *s, const ibv_line_params *p, ibv_err *err) {
  if (p->n < 2 || p->layers < 1)
    return ibv_fail(err, IBV_EINPUT, "line: n = %d, layers = %d, expected n >= 2, layers >= 1", p->n, p->layers);
  double tx = p->to[0] - p->from[0], ty = p->to[1] - p->from[1], len = hypot(tx, ty);
  if (!(len > 0)) return ibv_fail(err, IBV_EINPUT, "line: 'from' and 'to' coincide");
  if (!(p->modulus >= 0) || !(p->bend_modulus >= 0) || !(p->kt >= 0))
    return ibv_fail(err, IBV_EINPUT, "line: moduli and kt must be >= 0");
  if (p->layers > 1 && p->bend_modulus > 0 && !(p->offset > 0) && !(p->offset < 0))
    return ibv_fail(err, IBV_EINPUT, "line: %d layers with a bending modulus need an offset != 0 (cm)", p->layers);
  tx /= len;
  ty /= len;
  const size_t n = (size_t)p->n, L = (size_t)p->layers;
  int truss = p->bend_modulus > 0 && L > 1, chain = p->bend_modulus > 0 && L == 1;
  size_t per = (n - 1) + (chain ? n - 2 : 0), cross = truss ? (L - 1) * (3 * n - 2) : 0;
  size_t nc = p->clamp < 0 || (size_t)p->clamp > n ? n : (size_t)p->clamp;
  int st = ibv_structure_alloc(s, n * L, per * L + cross, nc * L, err);
  if (st) return st;
  size_t q = 0, t = 0;
  for (size_t l = 0; l < L; l++) {
    for (size_t i = 0; i < n; i++) {
      double f = (double)i / (double)(n - 1), *x = s->X + 3 * (l * n + i);
      x[0] = p->from[0] + f * len * tx - (double)l * p->offset * ty;
      x[1] = p->from[1] + f * len * ty + (double)l * p->offset * tx;
      x[2] = p->from[2];
    }
    for (int hop = 1; hop <= 2; hop++) {
      double mod = hop == 1 ? p->modulus : p->bend_modulus;
      if (hop == 2 && !chain) break;
      for (size_t i = 0; i + (size_t)hop < n; i++) line_spring(s, q++, l * n + i, l * n + i + (size_t)hop, mod);
    }
    for (size_t i = 0; i < nc; i++, t++) {
      size_t a = l * n + i;
      s->tindex[t] = (int)a;
      s->tkappa[t] = p->kt;
      for (int c = 0; c < 3; c++) s->tX[3 * t + c] = s->X[3 * a + c];
    }
  }
  if (truss) /* rungs and both diagonals of every cell between layers l and l + 1 */
    for (size_t l = 0; l + 1 < L; l++)
      for (size_t i = 0; i < n; i++) {
        size_t a = l * n + i, b = a + n;
        line_spring(s, q++, a, b, p->bend_modulus);
        if (i + 1 < n) {
          line_spring(s, q++, a, b + 1, p->bend_modulus);
          line_spring(s, q++, a + 1, b, p->bend_modulus);
        }
      }
  return IBV_OK;
}
