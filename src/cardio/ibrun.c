/* ibrun.c -- a general IB scene as a run: build, step, trace (ibrun.h). */
#include "cardio/ibrun.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ib/forces.h"
#include "ib/shapes.h"

enum { MAXCOLS = 4 + 4 * IBV_IBSCENE_MAXSHAPES + 8 };

struct ibv_ibrun {
  ibv_ibscene sc;
  ibv_grid g;
  ibv_fluid *fl;
  ibv_ib *ib;
  ibv_structure s;
  size_t first[IBV_IBSCENE_MAXSHAPES], count[IBV_IBSCENE_MAXSHAPES];
  int *faces[IBV_IBSCENE_MAXSHAPES]; /* sphere triangles, relative to the shape's first marker */
  size_t nf[IBV_IBSCENE_MAXSHAPES];
  int rings[IBV_IBSCENE_MAXSHAPES]; /* cylinder rings */
  double depth;                     /* D = h in 2-D, 1 in 3-D: what per-unit-depth quantities divide by */
  long step;
  int ncols;
  char names[MAXCOLS][16];
};

/* Append b to a (b is freed). */
static int append(ibv_structure *a, ibv_structure *b, ibv_err *err) {
  ibv_structure c;
  int rc = ibv_structure_alloc(&c, a->n + b->n, a->ns + b->ns, a->nt + b->nt, err);
  if (rc) {
    ibv_structure_free(b);
    return rc;
  }
  if (a->n) memcpy(c.X, a->X, 3 * a->n * sizeof(double));
  if (b->n) memcpy(c.X + 3 * a->n, b->X, 3 * b->n * sizeof(double));
  for (size_t i = 0; i < a->ns + b->ns; i++) {
    const ibv_structure *src = i < a->ns ? a : b;
    size_t j = i < a->ns ? i : i - a->ns, off = i < a->ns ? 0 : a->n;
    c.ends[2 * i] = src->ends[2 * j] + (int)off;
    c.ends[2 * i + 1] = src->ends[2 * j + 1] + (int)off;
    c.kappa[i] = src->kappa[j];
    c.rest[i] = src->rest[j];
    c.law[i] = src->law[j];
  }
  for (size_t i = 0; i < a->nt + b->nt; i++) {
    const ibv_structure *src = i < a->nt ? a : b;
    size_t j = i < a->nt ? i : i - a->nt, off = i < a->nt ? 0 : a->n;
    c.tindex[i] = src->tindex[j] + (int)off;
    c.tkappa[i] = src->tkappa[j];
    for (int q = 0; q < 3; q++) c.tX[3 * i + q] = src->tX[3 * j + q];
  }
  if (b->n && (b->lambda_circ != 0 || b->lambda_radial != 0)) {
    c.lambda_circ = b->lambda_circ;
    c.lambda_radial = b->lambda_radial;
  } else {
    c.lambda_circ = a->lambda_circ;
    c.lambda_radial = a->lambda_radial;
  }
  ibv_structure_free(a);
  ibv_structure_free(b);
  *a = c;
  return IBV_OK;
}

static int markers_for(double length, const ibv_ibshape *p, double h, int closed) {
  if (p->n > 0) return p->n;
  int n = (int)ceil(length / (p->spacing * h));
  return closed ? (n < 3 ? 3 : n) : (n + 1 < 2 ? 2 : n + 1);
}

static int build_shape(ibv_ibrun *r, int k, ibv_structure *out, ibv_err *err) {
  const ibv_ibshape *p = &r->sc.shape[k];
  double h = r->sc.h, D = r->depth;
  memset(out, 0, sizeof *out);
  int rc = IBV_OK;
  switch (p->kind) {
    case IBV_IBSHAPE_ELLIPSE: {
      double a = p->a, b = p->b, hh = (a - b) * (a - b) / ((a + b) * (a + b));
      double per = IBV_PI * (a + b) * (1 + 3 * hh / (10 + sqrt(4 - 3 * hh))); /* Ramanujan */
      ibv_curve_params cp = {{p->centre[0], p->centre[1], p->centre[2]},
                             a,
                             b,
                             markers_for(per, p, h, 1),
                             D,
                             p->tension,
                             p->modulus,
                             p->rest_fraction};
      rc = ibv_shape_curve(out, &cp, err);
      break;
    }
    case IBV_IBSHAPE_LINE: {
      double len = hypot(p->to[0] - p->from[0], p->to[1] - p->from[1]);
      ibv_line_params lp;
      memset(&lp, 0, sizeof lp);
      memcpy(lp.from, p->from, sizeof lp.from);
      memcpy(lp.to, p->to, sizeof lp.to);
      lp.n = markers_for(len, p, h, 0);
      lp.layers = p->layers;
      lp.offset = p->layer_spacing * h;
      lp.modulus = p->stiffness * D / p->layers;
      lp.bend_modulus = p->bend * D / p->layers;
      lp.clamp = p->clamp;
      lp.kt = p->target_stiffness * D / p->layers;
      rc = ibv_shape_line(out, &lp, err);
      break;
    }
    case IBV_IBSHAPE_CYLINDER: {
      double a = p->a, b = p->b, hh = (a - b) * (a - b) / ((a + b) * (a + b));
      double per = IBV_PI * (a + b) * (1 + 3 * hh / (10 + sqrt(4 - 3 * hh)));
      int nz = p->rings > 0 ? p->rings : (int)fmax(1, floor(p->length / (p->spacing * h) + 0.5));
      double dz = p->length / nz;
      ibv_cylinder_params cp = {{{p->centre[0], p->centre[1], p->centre[2] - 0.5 * p->length + 0.5 * dz},
                                 a,
                                 b,
                                 markers_for(per, p, h, 1),
                                 dz,
                                 p->tension,
                                 p->modulus,
                                 p->rest_fraction},
                                nz,
                                dz,
                                p->axial_modulus};
      rc = ibv_shape_cylinder(out, &cp, &r->faces[k], &r->nf[k], err);
      if (!rc) r->rings[k] = nz;
      break;
    }
    case IBV_IBSHAPE_SPHERE:
      rc = ibv_shape_icosphere(out, p->centre, p->radius, p->level, p->stiffness, 0.0, &r->faces[k], &r->nf[k], err);
      break;
    default: rc = ibv_structure_read(p->path, out, err);
  }
  if (rc) {
    ibv_err e2 = *err;
    return ibv_fail(err, rc, "%s:%d: structure: %s", r->sc.source, p->line, e2.msg);
  }
  return IBV_OK;
}

static void add_col(ibv_ibrun *r, const char *fmt, int k) {
  if (r->ncols < MAXCOLS) snprintf(r->names[r->ncols++], sizeof r->names[0], fmt, k);
}

static void make_columns(ibv_ibrun *r) {
  unsigned t = r->sc.trace;
  add_col(r, "t", 0);
  for (int k = 0; k < r->sc.nshapes; k++) {
    int kind = r->sc.shape[k].kind;
    if ((t & IBV_TRACE_AREA) && (kind == IBV_IBSHAPE_ELLIPSE || kind == IBV_IBSHAPE_CYLINDER)) add_col(r, "area_%d", k);
    if ((t & IBV_TRACE_AREA) && kind == IBV_IBSHAPE_SPHERE) add_col(r, "volume_%d", k);
    if ((t & IBV_TRACE_EXTENT) && (kind == IBV_IBSHAPE_ELLIPSE || kind == IBV_IBSHAPE_CYLINDER)) {
      add_col(r, "ax_%d", k);
      add_col(r, "ay_%d", k);
    }
    if ((t & IBV_TRACE_TIP) && kind == IBV_IBSHAPE_LINE) {
      add_col(r, "tipx_%d", k);
      add_col(r, "tipy_%d", k);
    }
    if ((t & IBV_TRACE_DISP) && kind == IBV_IBSHAPE_LINE) add_col(r, "disp_%d", k);
  }
  if (t & IBV_TRACE_ENERGY) {
    add_col(r, "E_el", 0);
    add_col(r, "E_kin", 0);
  }
  if (t & IBV_TRACE_UMAX) {
    add_col(r, "umax", 0);
    add_col(r, "cfl", 0);
  }
  if (t & IBV_TRACE_FLUX) add_col(r, "flux", 0);
  if (t & IBV_TRACE_PJUMP) add_col(r, "dp", 0);
}

/* The pressure-jump drive: P/h on the faces of component a at index 0 along a (ibrun.h). */
static void pjump_force(void *ctx, const ibv_fluid *fl, int c, double dt, const double *un, double *rhs) {
  (void)un;
  const ibv_ibrun *r = ctx;
  int a = r->sc.pjump_axis;
  if (c != a) return;
  const ibv_grid *g = ibv_fluid_grid(fl);
  double add = dt / ibv_fluid_density(fl) * r->sc.pjump / g->h;
  int m[3];
  for (int q = 0; q < 3; q++) m[q] = ibv_grid_count(g, c, q);
  m[a] = 1; /* index 0 along a only */
  for (int k = 0; k < m[2]; k++)
    for (int j = 0; j < m[1]; j++)
      for (int i = 0; i < m[0]; i++) rhs[ibv_grid_index(g, c, i, j, k)] += add;
}

int ibv_ibrun_create(ibv_ibrun **out, const ibv_ibscene *sc, ibv_err *err) {
  *out = NULL;
  int rc = ibv_ibscene_check(sc, err);
  if (rc) return rc;
  ibv_ibrun *r = calloc(1, sizeof *r);
  if (!r) return ibv_fail(err, IBV_ENOMEM, "run: out of memory");
  r->sc = *sc;
  r->depth = sc->dim == 2 ? sc->h : 1.0;
  if ((rc = ibv_grid_init(&r->g, sc->cells, sc->h, sc->lo, sc->periodic, err))) goto fail;
  ibv_fluid_params fp;
  ibv_fluid_params_default(&fp);
  fp.rho = sc->rho;
  fp.mu = sc->mu;
  fp.convection = sc->convection;
  fp.threads = sc->threads;
  fp.fft_estimate = 1;
  if ((rc = ibv_fluid_create(&r->fl, &r->g, &fp, err))) goto fail;
  for (int k = 0; k < sc->nshapes; k++) {
    ibv_structure b;
    if ((rc = build_shape(r, k, &b, err))) goto fail;
    r->first[k] = r->s.n;
    r->count[k] = b.n;
    if ((rc = append(&r->s, &b, err))) goto fail;
  }
  if (r->s.lambda_circ == 0) r->s.lambda_circ = IBV_LAMBDA_CIRC;
  if (r->s.lambda_radial == 0) r->s.lambda_radial = IBV_LAMBDA_RADIAL;
  for (size_t i = 0; i < r->s.ns; i++) r->s.kappa[i] *= sc->stiffness_factor;
  for (size_t i = 0; i < r->s.nt; i++) r->s.tkappa[i] *= sc->stiffness_factor;
  for (size_t m = 0; m < r->s.n; m++)
    for (int a = 0; a < 3; a++) {
      double x = r->s.X[3 * m + a];
      if (!r->g.periodic[a] && !(x > r->g.lo[a] && x < r->g.lo[a] + r->g.n[a] * r->g.h)) {
        rc = ibv_fail(err, IBV_EINPUT, "%s: structure: marker %zu lies outside the box between the walls of axis %d",
                      sc->source, m, a);
        goto fail;
      }
    }
  if (r->s.n) {
    ibv_kernel k;
    if ((rc = ibv_kernel_from_name(sc->kernel, &k, err))) goto fail;
    if ((rc = ibv_ib_create(&r->ib, r->fl, &r->s, &k, err))) goto fail;
  }
  if (sc->pjump != 0 || sc->body[0] != 0 || sc->body[1] != 0 || sc->body[2] != 0) {
    ibv_fluid_forcing f;
    memset(&f, 0, sizeof f);
    double *face = NULL;
    if (sc->pjump != 0) {
      int a = sc->pjump_axis;
      face = calloc(ibv_grid_size(&r->g, a), sizeof(double));
      if (!face) {
        rc = ibv_fail(err, IBV_ENOMEM, "run: out of memory");
        goto fail;
      }
      pjump_force(r, r->fl, a, ibv_fluid_density(r->fl), face, face); /* (dt/rho) = 1: P/h itself */
      f.face[a] = face;
      ibv_fluid_set_state_force(r->fl, pjump_force, r);
    } else
      memcpy(f.body, sc->body, sizeof f.body);
    rc = ibv_fluid_init_pressure(r->fl, &f, err);
    free(face);
    if (rc) goto fail;
  }
  make_columns(r);
  *out = r;
  return IBV_OK;
fail:
  ibv_ibrun_free(r);
  return rc;
}

int ibv_ibrun_step(ibv_ibrun *r, ibv_err *err) {
  int rc;
  if (r->ib)
    rc = ibv_ib_step(r->ib, r->sc.dt, r->sc.body, err);
  else {
    ibv_fluid_forcing f;
    memset(&f, 0, sizeof f);
    memcpy(f.body, r->sc.body, sizeof f.body);
    rc = ibv_fluid_step(r->fl, r->sc.dt, &f, err);
  }
  if (!rc) r->step++;
  return rc;
}

double ibv_ibrun_time(const ibv_ibrun *r) { return ibv_fluid_time(r->fl); }
long ibv_ibrun_nsteps(const ibv_ibrun *r) { return lround(r->sc.t_end / r->sc.dt); }
int ibv_ibrun_trace_count(const ibv_ibrun *r) { return r->ncols; }
const char *ibv_ibrun_trace_name(const ibv_ibrun *r, int col) {
  return col >= 0 && col < r->ncols ? r->names[col] : "";
}

static double umax(const ibv_fluid *fl) {
  double m = 0;
  const ibv_grid *g = ibv_fluid_grid(fl);
  for (int c = 0; c < 3; c++) {
    const double *u = ibv_fluid_velocity((ibv_fluid *)fl, c);
    size_t n = ibv_grid_size(g, c);
    for (size_t q = 0; q < n; q++)
      if (!(fabs(u[q]) <= m)) m = fabs(u[q]); /* NaN propagates */
  }
  return m;
}

/* Mean p inside r < R/2 minus mean outside r > 3R/2 about the centroid of markers X[0..n),
 * r over the first dim axes. */
static double pressure_jump(const ibv_ibrun *r, const double *X, size_t n, int dim) {
  double c[3] = {0, 0, 0}, R = 0;
  for (size_t m = 0; m < n; m++)
    for (int a = 0; a < 3; a++) c[a] += X[3 * m + a] / (double)n;
  for (size_t m = 0; m < n; m++) {
    double d2 = 0;
    for (int a = 0; a < dim; a++) d2 += (X[3 * m + a] - c[a]) * (X[3 * m + a] - c[a]);
    R += sqrt(d2) / (double)n;
  }
  const ibv_grid *g = &r->g;
  const double *p = ibv_fluid_pressure(r->fl);
  double si = 0, so = 0;
  long ni = 0, no = 0;
  for (int k = 0; k < g->n[2]; k++)
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++) {
        int idx[3] = {i, j, k};
        double d2 = 0;
        for (int a = 0; a < dim; a++) {
          double x = ibv_grid_coord(g, IBV_CELL, a, idx[a]) - c[a];
          d2 += x * x;
        }
        double v = p[ibv_grid_index(g, IBV_CELL, i, j, k)];
        if (d2 < 0.25 * R * R) {
          si += v;
          ni++;
        } else if (d2 > 2.25 * R * R) {
          so += v;
          no++;
        }
      }
  return (ni ? si / ni : 0) - (no ? so / no : 0);
}

void ibv_ibrun_trace(ibv_ibrun *r, double *row) {
  unsigned t = r->sc.trace;
  const double *X = ibv_ibrun_positions(r);
  int q = 0;
  row[q++] = ibv_fluid_time(r->fl);
  for (int k = 0; k < r->sc.nshapes; k++) {
    int kind = r->sc.shape[k].kind;
    const double *Y = X ? X + 3 * r->first[k] : NULL;
    size_t n = r->count[k];
    if ((t & IBV_TRACE_AREA) && kind == IBV_IBSHAPE_ELLIPSE) {
      double A = 0;
      for (size_t m = 0; m < n; m++) {
        const double *a = Y + 3 * m, *b = Y + 3 * ((m + 1) % n);
        A += 0.5 * (a[0] * b[1] - b[0] * a[1]);
      }
      row[q++] = A;
    }
    if ((t & IBV_TRACE_AREA) && kind == IBV_IBSHAPE_CYLINDER) {
      int nz = r->rings[k], nt = (int)(n / (size_t)nz);
      double A = 0;
      for (int l = 0; l < nz; l++) A += ibv_shape_ring_area(Y, nt, l) / nz;
      row[q++] = A;
    }
    if ((t & IBV_TRACE_AREA) && kind == IBV_IBSHAPE_SPHERE) row[q++] = ibv_shape_volume(Y, r->faces[k], r->nf[k]);
    if ((t & IBV_TRACE_EXTENT) && (kind == IBV_IBSHAPE_ELLIPSE || kind == IBV_IBSHAPE_CYLINDER)) {
      for (int a = 0; a < 2; a++) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t m = 0; m < n; m++) {
          lo = fmin(lo, Y[3 * m + a]);
          hi = fmax(hi, Y[3 * m + a]);
        }
        row[q++] = 0.5 * (hi - lo);
      }
    }
    if (kind == IBV_IBSHAPE_LINE) {
      const ibv_ibshape *p = &r->sc.shape[k];
      size_t per = n / (size_t)p->layers;
      if (t & IBV_TRACE_TIP) {
        row[q++] = Y[3 * (per - 1)];
        row[q++] = Y[3 * (per - 1) + 1];
      }
      if (t & IBV_TRACE_DISP) {
        double tx = p->to[0] - p->from[0], ty = p->to[1] - p->from[1], len = hypot(tx, ty), d = 0;
        const double *Y0 = r->s.X + 3 * r->first[k];
        for (size_t m = 0; m < n; m++) d += (-(Y[3 * m] - Y0[3 * m]) * ty + (Y[3 * m + 1] - Y0[3 * m + 1]) * tx) / len;
        row[q++] = d / (double)n;
      }
    }
  }
  if (t & IBV_TRACE_ENERGY) {
    row[q++] = r->ib ? ibv_ib_energy(r->ib) / r->depth : 0;
    row[q++] = ibv_fluid_kinetic_energy(r->fl) / r->depth;
  }
  if (t & IBV_TRACE_UMAX) {
    row[q++] = umax(r->fl);
    row[q++] = r->ib ? ibv_ib_last_cfl(r->ib) : umax(r->fl) * r->sc.dt / r->sc.h;
  }
  if (t & IBV_TRACE_FLUX) {
    int a = r->sc.flux_axis;
    const ibv_grid *g = &r->g;
    const double *u = ibv_fluid_velocity(r->fl, a);
    int m[3];
    for (int c = 0; c < 3; c++) m[c] = ibv_grid_count(g, a, c);
    m[a] = 1;
    double Q = 0;
    for (int k = 0; k < m[2]; k++)
      for (int j = 0; j < m[1]; j++)
        for (int i = 0; i < m[0]; i++) Q += u[ibv_grid_index(g, a, i, j, k)];
    row[q++] = Q * g->h * g->h / r->depth;
  }
  if (t & IBV_TRACE_PJUMP) {
    double dp = 0;
    for (int k = 0; k < r->sc.nshapes; k++) {
      int kind = r->sc.shape[k].kind;
      if (kind == IBV_IBSHAPE_ELLIPSE || kind == IBV_IBSHAPE_SPHERE || kind == IBV_IBSHAPE_CYLINDER) {
        dp = pressure_jump(r, X + 3 * r->first[k], r->count[k], kind == IBV_IBSHAPE_CYLINDER ? 2 : r->sc.dim);
        break;
      }
    }
    row[q++] = dp;
  }
}

int ibv_ibrun_profile(const ibv_ibrun *r, int a, double *x, double *p, double *u) {
  const ibv_grid *g = &r->g;
  int n = g->n[a];
  const double *pr = ibv_fluid_pressure(r->fl);
  for (int i = 0; i < n; i++) {
    x[i] = ibv_grid_coord(g, IBV_CELL, a, i);
    p[i] = u[3 * i] = u[3 * i + 1] = u[3 * i + 2] = 0;
  }
  double per = (double)g->n[0] * g->n[1] * g->n[2] / n;
  for (int k = 0; k < g->n[2]; k++)
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++) {
        int idx[3] = {i, j, k}, l = idx[a];
        p[l] += pr[ibv_grid_index(g, IBV_CELL, i, j, k)] / per;
        for (int c = 0; c < 3; c++) {
          const double *v = ibv_fluid_velocity(r->fl, c);
          int up[3] = {i, j, k};
          up[c] = idx[c] + 1;
          if (g->periodic[c] && up[c] == g->n[c]) up[c] = 0;
          double mid = 0.5 * (v[ibv_grid_index(g, c, i, j, k)] + v[ibv_grid_index(g, c, up[0], up[1], up[2])]);
          u[3 * l + c] += mid / per;
        }
      }
  return n;
}

ibv_fluid *ibv_ibrun_fluid(ibv_ibrun *r) { return r->fl; }
ibv_ib *ibv_ibrun_ib(ibv_ibrun *r) { return r->ib; }
const ibv_structure *ibv_ibrun_structure(const ibv_ibrun *r) { return &r->s; }
const double *ibv_ibrun_positions(ibv_ibrun *r) { return r->ib ? ibv_ib_positions(r->ib) : NULL; }
size_t ibv_ibrun_shape_first(const ibv_ibrun *r, int k) { return k >= 0 && k < r->sc.nshapes ? r->first[k] : 0; }
size_t ibv_ibrun_shape_count(const ibv_ibrun *r, int k) { return k >= 0 && k < r->sc.nshapes ? r->count[k] : 0; }

int ibv_ibrun_frames_open(ibv_ibrun *r, ibv_frames **out, const char *prefix, const ibv_frames_params *p,
                          ibv_err *err) {
  *out = NULL;
  ibv_frames_source src;
  memset(&src, 0, sizeof src);
  src.fluid = r->fl;
  src.dt = r->sc.dt;
  src.program = "ibvalve run";
  const ibv_grid *g = &r->g;
  if (r->sc.dim == 2) {
    src.nslices = 1;
    src.slice_axis[0] = 2;
    src.slice_at[0] = g->lo[2] + 0.5 * g->h;
    snprintf(src.slice_name[0], sizeof src.slice_name[0], "slice_z");
  } else {
    src.nslices = 3;
    for (int a = 0; a < 3; a++) {
      src.slice_axis[a] = a;
      src.slice_at[a] = g->lo[a] + 0.5 * g->n[a] * g->h;
      snprintf(src.slice_name[a], sizeof src.slice_name[a], "slice_%c", "xyz"[a]);
    }
  }
  for (int c = 1; c < r->ncols && src.nattr < IBV_FRAMES_MAXATTR; c++)
    snprintf(src.attr_name[src.nattr++], sizeof src.attr_name[0], "%s", r->names[c]);
  size_t ntri = 0;
  for (int k = 0; k < r->sc.nshapes; k++) ntri += r->nf[k];
  int *tri = ntri ? malloc(3 * ntri * sizeof *tri) : NULL;
  int *shape = r->s.n ? malloc(r->s.n * sizeof *shape) : NULL;
  if ((ntri && !tri) || (r->s.n && !shape)) {
    free(tri);
    free(shape);
    return ibv_fail(err, IBV_ENOMEM, "run: out of memory");
  }
  size_t t = 0;
  for (int k = 0; k < r->sc.nshapes; k++) {
    for (size_t q = 0; q < 3 * r->nf[k]; q++) tri[t++] = r->faces[k][q] + (int)r->first[k];
    for (size_t m = 0; m < r->count[k]; m++) shape[r->first[k] + m] = k;
  }
  src.n = r->s.n;
  src.X0 = r->s.X;
  src.segments = r->s.ends;
  src.nseg = r->s.ns;
  src.triangles = tri;
  src.ntri = ntri;
  src.shape = shape;
  int rc = ibv_frames_open(out, prefix, p, &src, err);
  free(tri);
  free(shape);
  return rc;
}

int ibv_ibrun_frames_write(ibv_ibrun *r, ibv_frames *fr, ibv_err *err) {
  if (!ibv_frames_due(fr, r->step)) return IBV_OK;
  ibv_frames_now now;
  memset(&now, 0, sizeof now);
  now.step = r->step;
  now.t = ibv_fluid_time(r->fl);
  now.fluid = r->fl;
  now.X = ibv_ibrun_positions(r);
  double row[MAXCOLS];
  ibv_ibrun_trace(r, row);
  for (int c = 1; c < r->ncols && c - 1 < IBV_FRAMES_MAXATTR; c++) now.attr[c - 1] = row[c];
  return ibv_frames_put(fr, &now, err);
}

size_t ibv_ibrun_triangle_count(const ibv_ibrun *r) {
  size_t n = 0;
  for (int k = 0; k < r->sc.nshapes; k++) n += r->nf[k];
  return n;
}

void ibv_ibrun_free(ibv_ibrun *r) {
  if (!r) return;
  ibv_ib_free(r->ib);
  ibv_fluid_free(r->fl);
  ibv_structure_free(&r->s);
  for (int k = 0; k < IBV_IBSCENE_MAXSHAPES; k++) free(r->faces[k]);
  free(r);
}
