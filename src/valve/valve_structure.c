/* valve_structure.c -- thickened leaflets, partition, cylinder, targets,
 * meter and tracers of valve_structure.h (model.md §C8-§C11, §C15). */
#include "valve/valve_structure.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void ibv_valve_structure_params_default(ibv_valve_structure_params *sp) {
  sp->layers = 3;
  sp->thickness = 0.044;
  sp->box_half_width = 2.25;
  sp->cross_layer_factor = 1e4 / (256.0 * 256.0);
  sp->tracers[0] = 8;
  sp->tracers[1] = 8;
  sp->tracers[2] = 16;
  sp->tracer_top = 3.0;
}

void ibv_valve_parts_free(ibv_valve_parts *parts) {
  free(parts->group);
  free(parts->kind);
  free(parts->meter);
  memset(parts, 0, sizeof *parts);
}

size_t ibv_valve_parts_count_group(const ibv_valve_parts *parts, int group) {
  size_t c = 0;
  for (size_t i = 0; i < parts->n; i++) c += parts->group[i] == group;
  return c;
}

static void *grow(void *p, size_t count, size_t size, int *fail) {
  void *q = realloc(p, count * size);
  if (!q) *fail = 1;
  return q ? q : p;
}

/* The builder grows the arrays of s and parts (capacities cap_*) and keeps a
 * failure flag; every add is a no-op after a failure. */
typedef struct builder {
  ibv_structure *s;
  ibv_valve_parts *parts;
  size_t cap_n, cap_s, cap_t;
  int fail;
} builder;

static long add_vertex(builder *b, const double *x, int group) {
  ibv_structure *s = b->s;
  if (b->fail) return -1;
  if (s->n == b->cap_n) {
    size_t cap = b->cap_n ? 2 * b->cap_n : 4096;
    s->X = grow(s->X, 3 * cap, sizeof(double), &b->fail);
    b->parts->group = grow(b->parts->group, cap, sizeof(int), &b->fail);
    if (b->fail) return -1;
    b->cap_n = cap;
  }
  memcpy(s->X + 3 * s->n, x, 3 * sizeof(double));
  b->parts->group[s->n] = group;
  b->parts->n = s->n + 1;
  return (long)s->n++;
}

static void add_spring(builder *b, long i, long j, double kappa, double rest, int law, int kind) {
  ibv_structure *s = b->s;
  if (b->fail) return;
  if (s->ns == b->cap_s) {
    size_t cap = b->cap_s ? 2 * b->cap_s : 8192;
    s->ends = grow(s->ends, 2 * cap, sizeof(int), &b->fail);
    s->kappa = grow(s->kappa, cap, sizeof(double), &b->fail);
    s->rest = grow(s->rest, cap, sizeof(double), &b->fail);
    s->law = grow(s->law, cap, sizeof(int), &b->fail);
    b->parts->kind = grow(b->parts->kind, cap, sizeof(int), &b->fail);
    if (b->fail) return;
    b->cap_s = cap;
  }
  s->ends[2 * s->ns] = (int)(i < j ? i : j);
  s->ends[2 * s->ns + 1] = (int)(i < j ? j : i);
  s->kappa[s->ns] = kappa;
  s->rest[s->ns] = rest;
  s->law[s->ns] = law;
  b->parts->kind[s->ns] = kind;
  b->parts->springs_per_kind[kind]++;
  b->parts->ns = s->ns + 1;
  s->ns++;
}

static void add_target(builder *b, long i, double kappa) {
  ibv_structure *s = b->s;
  if (b->fail) return;
  if (s->nt == b->cap_t) {
    size_t cap = b->cap_t ? 2 * b->cap_t : 4096;
    s->tindex = grow(s->tindex, cap, sizeof(int), &b->fail);
    s->tkappa = grow(s->tkappa, cap, sizeof(double), &b->fail);
    s->tX = grow(s->tX, 3 * cap, sizeof(double), &b->fail);
    if (b->fail) return;
    b->cap_t = cap;
  }
  s->tindex[s->nt] = (int)i;
  s->tkappa[s->nt] = kappa;
  memcpy(s->tX + 3 * s->nt, s->X + 3 * i, 3 * sizeof(double));
  s->nt++;
}

static double dist3(const double *a, const double *b) {
  double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

/* Linear spring between two existing vertices at their initial distance. */
static void add_linear_net_spring(builder *b, long i, long j, double k_rel, int layers, int kind) {
  if (b->fail) return;
  double R = dist3(b->s->X + 3 * i, b->s->X + 3 * j);
  add_spring(b, i, j, k_rel / R / layers, R, IBV_SPRING_LINEAR, kind);
}

int ibv_split_link(const double *a, const double *b, double R, double ds, double *mid, double *R_sub) {
  double L = dist3(a, b);
  int n = (int)floor(L / ds);
  if (n < 2) n = 1;
  for (int m = 1; m < n; m++)
    for (int d = 0; d < 3; d++) mid[3 * (m - 1) + d] = a[d] + (b[d] - a[d]) * m / n;
  *R_sub = R / n; /* (L/n) / (1 + E) with 1 + E = L/R */
  return n;
}

/* One leaflet link of layer c between grid vertices ia, ib (global indices),
 * split if long. */
static void add_leaflet_link(builder *b, const ibv_link *link, long ia, long ib, double ds, int layers, int radial,
                             int layer) {
  if (b->fail) return;
  if (link->law != IBV_LINK_EXP && link->law != IBV_LINK_LINEAR) {
    b->fail = 2;
    return;
  }
  double a[3], bb[3];
  memcpy(a, b->s->X + 3 * ia, sizeof a);
  memcpy(bb, b->s->X + 3 * ib, sizeof bb);
  double L = dist3(a, bb), R = link->p2, R_sub;
  int nmax = (int)floor(L / ds) + 1;
  double *mid = malloc(sizeof(double) * 3 * (size_t)nmax);
  if (!mid) {
    b->fail = 1;
    return;
  }
  int n = ibv_split_link(a, bb, R, ds, mid, &R_sub);
  int kind = radial ? IBV_KIND_LEAFLET_RADIAL : IBV_KIND_LEAFLET_CIRC;
  int law = link->law == IBV_LINK_LINEAR ? IBV_SPRING_LINEAR : radial ? IBV_SPRING_EXP_RADIAL : IBV_SPRING_EXP_CIRC;
  /* collagen: kappa is a force and does not scale with length; linear:
     tension kappa E = kappa_w (L - R) needs kappa_w = kappa / R */
  double kappa = link->law == IBV_LINK_LINEAR ? link->p1 / R_sub / layers : link->p1 / layers;
  long prev = ia;
  for (int m = 1; m < n; m++) {
    long v = add_vertex(b, mid + 3 * (m - 1), IBV_GROUP_SPLIT + layer);
    add_spring(b, prev, v, kappa, R_sub, law, kind);
    prev = v;
  }
  add_spring(b, prev, ib, kappa, R_sub, law, kind);
  if (n > 1) b->parts->split_per_layer[layer] += n - 1;
  b->parts->leaflet_springs[layer][radial]++;
  free(mid);
}

/* pnpoly: is (x, y) inside the polygon px, py of n vertices? */
static int inside_polygon(int n, const double *px, const double *py, double x, double y) {
  int c = 0;
  for (int i = 0, j = n - 1; i < n; j = i++)
    if (((py[i] > y) != (py[j] > y)) && (x < (px[j] - px[i]) * (y - py[i]) / (py[j] - py[i]) + px[i])) c = !c;
  return c;
}

static int build_layers(builder *b, const ibv_leaflet *lf, const double *normals, double tension_base,
                        const ibv_valve_structure_params *sp, long *grid_base) {
  ibv_structure *s = b->s;
  ibv_valve_parts *parts = b->parts;
  int N = lf->N, K = lf->K, Ne = lf->N_each, layers = sp->layers;
  double r = lf->radius, ds = 2 * IBV_PI * r / N, Lb = sp->box_half_width;
  double k_rel = tension_base * lf->du;
  double k_target = tension_base * (8.0 / N) * (192.0 / N) / layers;
  unsigned char *held = malloc((size_t)N * K);
  double *px = malloc(sizeof(double) * N), *py = malloc(sizeof(double) * N);
  if (!held || !px || !py) {
    free(held);
    free(px);
    free(py);
    return b->fail = 1;
  }
  for (int j = 0; j < N; j++) {
    double th = 2 * IBV_PI * j / N;
    px[j] = (r + 4 * ds) * cos(th);
    py[j] = (r + 4 * ds) * sin(th);
  }
  for (int c = 0; c < layers && !b->fail; c++) {
    /* 1. grid points of layer c */
    grid_base[c] = (long)s->n;
    for (int i = 0; i < N * K; i++) {
      double x[3];
      for (int d = 0; d < 3; d++) x[d] = lf->X[3 * i + d] - c * parts->layer_spacing * normals[3 * i + d];
      add_vertex(b, x, IBV_GROUP_LEAFLET + c);
    }
    memcpy(held, lf->dirichlet, (size_t)N * K);
    if (c > 0)
      for (int m = 0; m < 3; m++)
        for (int k = 1; k < K; k++) {
          held[ibv_pt(lf, m * Ne + 1, k)] = 1;
          held[ibv_pt(lf, m * Ne - 1, k)] = 1;
        }
    /* 2. leaflet springs (and split vertices), k outer, j inner */
    for (int k = 0; k < K; k++)
      for (int j = 0; j < N; j++) {
        int i = ibv_pt(lf, j, k), ie = ibv_pt(lf, j + 1, k);
        if (!(held[i] && held[ie]))
          add_leaflet_link(b, &lf->circ[i], grid_base[c] + i, grid_base[c] + ie, ds, layers, 0, c);
        if (k < K - 1) {
          int in = ibv_pt(lf, j, k + 1);
          if (!(held[i] && held[in]))
            add_leaflet_link(b, &lf->radial[i], grid_base[c] + i, grid_base[c] + in, ds, layers, 1, c);
        }
      }
    for (int i = 0; i < N * K; i++)
      if (held[i]) {
        add_target(b, grid_base[c] + i, k_target);
        parts->targets_per_layer[c]++;
      }
    /* 3. polar partition */
    double z = -c * ds;
    int rings = (int)floor((Lb - r) / ds);
    long pbase = (long)s->n;
    for (int q = 0; q < rings; q++)
      for (int j = 0; j < N; j++) {
        double th = 2 * IBV_PI * j / N, rad = r + q * ds, x[3] = {rad * cos(th), rad * sin(th), z};
        long v = add_vertex(b, x, IBV_GROUP_POLAR + c);
        if (v >= 0) add_target(b, v, k_target);
      }
    for (int q = 0; q < rings; q++)
      for (int j = 0; j < N; j++) {
        long v = pbase + (long)q * N + j;
        add_linear_net_spring(b, v, pbase + (long)q * N + (j + 1) % N, k_rel, layers, IBV_KIND_PARTITION);
        if (q + 1 < rings) add_linear_net_spring(b, v, v + N, k_rel, layers, IBV_KIND_PARTITION);
      }
    if (c == 0 && rings > 0 && !b->fail) {
      parts->meter = malloc(sizeof(int) * (size_t)N);
      if (!parts->meter) {
        b->fail = 1;
        break;
      }
      parts->nmeter = (size_t)N;
      for (int j = 0; j < N; j++) parts->meter[j] = (int)(pbase + j);
    }
    /* 4. Cartesian partition */
    int nx = (int)ceil(2 * Lb / ds);
    long *idx = malloc(sizeof(long) * (size_t)nx * nx);
    if (!idx) {
      b->fail = 1;
      break;
    }
    for (int iy = 0; iy < nx; iy++)
      for (int ix = 0; ix < nx; ix++) {
        double x[3] = {-Lb + ds / 2 + ix * ds, -Lb + ds / 2 + iy * ds, z};
        idx[(size_t)iy * nx + ix] = -1;
        if (fabs(x[0]) <= Lb && fabs(x[1]) <= Lb && !inside_polygon(N, px, py, x[0], x[1])) {
          long v = add_vertex(b, x, IBV_GROUP_CARTESIAN + c);
          idx[(size_t)iy * nx + ix] = v;
          if (v >= 0) add_target(b, v, k_target);
        }
      }
    for (int iy = 0; iy < nx; iy++)
      for (int ix = 0; ix < nx; ix++) {
        long v = idx[(size_t)iy * nx + ix];
        if (v < 0) continue;
        if (ix + 1 < nx && idx[(size_t)iy * nx + ix + 1] >= 0)
          add_linear_net_spring(b, v, idx[(size_t)iy * nx + ix + 1], k_rel, layers, IBV_KIND_PARTITION);
        if (iy + 1 < nx && idx[(size_t)(iy + 1) * nx + ix] >= 0)
          add_linear_net_spring(b, v, idx[(size_t)(iy + 1) * nx + ix], k_rel, layers, IBV_KIND_PARTITION);
      }
    free(idx);
  }
  free(held);
  free(px);
  free(py);
  return b->fail;
}

int ibv_valve_structure_build(ibv_structure *s, ibv_valve_parts *parts, const ibv_leaflet *open, double tension_base,
                              const ibv_valve_structure_params *sp, ibv_err *err) {
  memset(s, 0, sizeof *s);
  memset(parts, 0, sizeof *parts);
  if (sp->layers < 2 || sp->layers > 3)
    return ibv_fail(err, IBV_EINPUT, "structure: layers = %d: expected 2 or 3", sp->layers);
  if (!(sp->thickness > 0) || !(sp->box_half_width > open->radius) || !(sp->cross_layer_factor > 0) ||
      !(tension_base > 0))
    return ibv_fail(err, IBV_EINPUT,
                    "structure: need thickness > 0, box_half_width > radius, "
                    "cross_layer_factor > 0 and tension_base > 0");
  for (int d = 0; d < 3; d++)
    if (sp->tracers[d] < 0) return ibv_fail(err, IBV_EINPUT, "structure: tracer counts must be >= 0");
  int N = open->N, K = open->K, layers = sp->layers;
  parts->layer_spacing = sp->thickness / (layers - 1);
  for (int i = 0; i < N * K; i++) {
    const ibv_link *l = &open->circ[i];
    if (l->law == IBV_LINK_EXP) s->lambda_circ = l->lambda;
    l = &open->radial[i];
    if (l->law == IBV_LINK_EXP) s->lambda_radial = l->lambda;
  }
  double *normals = malloc(sizeof(double) * 3 * (size_t)N * K);
  if (!normals) return ibv_fail(err, IBV_ENOMEM, "structure: out of memory");
  ibv_leaflet_normals(open, normals);
  builder b = {s, parts, 0, 0, 0, 0};
  long grid_base[3] = {0, 0, 0};
  build_layers(&b, open, normals, tension_base, sp, grid_base);
  free(normals);
  /* cross-layer springs: every grid point, layer c to c + 1 */
  double k_cross = sp->cross_layer_factor * tension_base / layers;
  for (int c = 0; c + 1 < layers; c++)
    for (int i = 0; i < N * K; i++)
      add_spring(&b, grid_base[c] + i, grid_base[c + 1] + i, k_cross, parts->layer_spacing, IBV_SPRING_LINEAR,
                 IBV_KIND_CROSS_LAYER);
  /* cylinder scaffold */
  /* z_max = (pi/3) r evaluated in this order: (z_max/ds) is then 63.99999999999999
     at N = 384 (31.999... at 192), so N_z = 63 (31), as in the reference (model.md §C10) */
  double r = open->radius, ds = 2 * IBV_PI * r / N, z_max = (IBV_PI / 3) * r;
  double k_rel = tension_base * open->du, k_target = tension_base * (8.0 / N) * (192.0 / N) / layers;
  int nth = (int)floor(2 * IBV_PI * r / ds), nl = 3, nz = (int)floor(z_max / ds);
  long cbase = (long)s->n;
  for (int m = 0; m < nz; m++)
    for (int l = 0; l < nl; l++)
      for (int i = 0; i < nth; i++) {
        double th = 2 * IBV_PI * i / nth, rad = r + l * ds;
        double x[3] = {rad * cos(th), rad * sin(th), z_max * m / nz};
        long v = add_vertex(&b, x, IBV_GROUP_CYLINDER);
        if (v >= 0) add_target(&b, v, k_target);
      }
  for (int m = 0; m < nz; m++)
    for (int l = 0; l < nl; l++)
      for (int i = 0; i < nth; i++) {
        long v = cbase + ((long)m * nl + l) * nth + i;
        add_linear_net_spring(&b, v, cbase + ((long)m * nl + l) * nth + (i + 1) % nth, k_rel, layers,
                              IBV_KIND_CYLINDER);
        if (l + 1 < nl) add_linear_net_spring(&b, v, v + nth, k_rel, layers, IBV_KIND_CYLINDER);
        if (m + 1 < nz) add_linear_net_spring(&b, v, v + (long)nl * nth, k_rel, layers, IBV_KIND_CYLINDER);
      }
  /* tracers */
  double Lb = sp->box_half_width, z0 = sp->tracer_top - 4 * Lb;
  for (int m = 0; m < sp->tracers[2]; m++)
    for (int iy = 0; iy < sp->tracers[1]; iy++)
      for (int ix = 0; ix < sp->tracers[0]; ix++) {
        double x[3] = {-Lb + (ix + 0.5) * 2 * Lb / sp->tracers[0], -Lb + (iy + 0.5) * 2 * Lb / sp->tracers[1],
                       z0 + (m + 0.5) * 4 * Lb / sp->tracers[2]};
        add_vertex(&b, x, IBV_GROUP_TRACER);
      }
  if (b.fail) {
    int law_missing = b.fail == 2;
    ibv_structure_free(s);
    ibv_valve_parts_free(parts);
    return law_missing ? ibv_fail(err, IBV_EINPUT,
                                  "structure: a leaflet link has no collagen law "
                                  "(build from the open configuration of the reference)")
                       : ibv_fail(err, IBV_ENOMEM, "structure: out of memory");
  }
  return IBV_OK;
}
