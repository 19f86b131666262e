/* scenes.c -- verification case "scenes": every teaching scene of scenes/ runs, at CI scale,
 * and shows the physics its page promises (so the examples never rot).
 *
 * Each scene file is read as a user's would be (cardio/ibscene.h) and run with cardio/ibrun.h;
 * SCALE=ci shortens t_end where noted, SCALE=full runs the file as written.
 *   ellipse    the relaxing membrane conserves its area, |A(t)/A(0) - 1| <= 2e-3, and oscillates
 *              with the period of the n = 2 capillary mode of a circle of the same area,
 *              P = 2 pi / omega, omega^2 = 3 T_c / (rho R^3), R = sqrt(ab), T_c the tension of the
 *              zero-rest-length membrane stretched to the circle (T times the circle's perimeter
 *              over the ellipse's); the inviscid estimate is a lower bound (viscosity and the
 *              kernel's width slow the mode), so the measured P / P_est must lie in [1, 1.3];
 *              the oscillation decays: |a - b| at t_end <= 0.5 |a0 - b0|.
 *   cylinder   the relaxing tube of cylinder.cfg moves as the 2-D ellipse: its rings, h/2 apart
 *              through the z-periodic box, spread a z-uniform force (the kernel's partition of
 *              unity), so the 3-D run is the slab's computation repeated along z and its
 *              semi-axes equal the ellipse scene's at every step to round-off: max |ax - ax_2D|,
 *              |ay - ay_2D| <= 1e-12 cm (CI: to t = 0.3 s); its mean ring area is conserved as
 *              the ellipse's, |A/A0 - 1| <= 2e-3;
 *   circle     the 2-D Laplace law: |dp - T/R| <= 1e-3 T/R after 0.2 s (the tension law holds the
 *              polygon in equilibrium; spurious currents are reported);
 *   sphere     3-D: |dp - 2T/R| <= 5% of 2T/R, T = sum tau L / (2 area) of the initial icosphere
 *              (the isotropic tension of zero-rest springs);
 *   stiff      the same membrane at dt = 2e-3: stiffness x1 runs to t_end with the guard silent,
 *              x64 stops with IBV_EBLOWUP (the guard of ibstep.h fires);
 *   flap       the clamped flap bends downstream (tip x - x0 >= 2h) and the flux stays between 0
 *              and the unobstructed Poiseuille flux G W^3 / (12 mu) (CI: t_end 1 s);
 *   duct       three layers leak less than one: Q_leak(3) / Q_leak(1) < 1, and both leaks are
 *              below 1e-2 of the Poiseuille flux of the open duct (the flux Q at t_end, not
 *              Q - A dZ/dt: the membrane's slow creep is not subtracted here, as
 *              grid_artifact_layers.c does);
 *   drive      the body force P/H and the pressure jump P give the same flux at every step to
 *              1e-10 relative (model.md §S5; fluid-bodyforce checks the fields themselves);
 *   valve      scenes/valve.cfg parses as the N = 48, nx = 24 valve of the page; its run at that
 *              size is the case valve-closure (fsi_valve.c), which CI runs for 0.1 s.
 * Output: verify/results/scenes.dat  scene quantity value wall_s */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cardio/ibrun.h"
#include "cardio/ibscene.h"
#include "cardio/scene.h"
#include "harness.h"
#include "ibcase.h"

/* One line of the table scenes.dat (tab may be NULL: no table). */
static void row(FILE *tab, const char *scene, const char *q, double v, double wall) {
  if (tab) fprintf(tab, "%s\t%s\t%.10g\t%.3f\n", scene, q, v, wall);
}

static int load(const char *name, ibv_ibscene *sc) {
  char path[256];
  snprintf(path, sizeof path, "scenes/%s.cfg", name);
  ibv_err err;
  if (ibv_ibscene_read_file(sc, path, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  return 0;
}

/* Run sc to t_end, calling each(ctx, r, row) after every step; the status of the run. */
typedef void each_fn(void *ctx, ibv_ibrun *r, const double *row);
static int run(const ibv_ibscene *sc, each_fn *each, void *ctx, char *msg) {
  ibv_ibrun *r;
  ibv_err err;
  int rc = ibv_ibrun_create(&r, sc, &err);
  if (rc) {
    snprintf(msg, 1024, "%s", err.msg);
    return rc;
  }
  double rowv[128];
  ibv_ibrun_trace(r, rowv);
  if (each) each(ctx, r, rowv);
  long n = ibv_ibrun_nsteps(r);
  for (long s = 0; s < n && !rc; s++) {
    rc = ibv_ibrun_step(r, &err);
    if (rc) {
      snprintf(msg, 1024, "%s", err.msg);
      break;
    }
    ibv_ibrun_trace(r, rowv);
    if (each) each(ctx, r, rowv);
  }
  ibv_ibrun_free(r);
  return rc;
}

typedef struct ell {
  double A0, amax_drift, d0, dlast, last_t, prev_d, cross[64];
  int ncross, first;
} ell;

static void ell_each(void *ctx, ibv_ibrun *r, const double *v) { /* t area ax ay ... */
  (void)r;
  ell *e = ctx;
  double d = v[2] - v[3];
  if (e->first) {
    e->A0 = v[1];
    e->d0 = d;
    e->first = 0;
  } else if ((d > 0) != (e->prev_d > 0) && e->ncross < 64) /* linear zero crossing of a - b */
    e->cross[e->ncross++] = e->last_t + (v[0] - e->last_t) * e->prev_d / (e->prev_d - d);
  e->amax_drift = vh_max(e->amax_drift, fabs(v[1] / e->A0 - 1));
  e->prev_d = d;
  e->last_t = v[0];
  e->dlast = d;
}

static int ellipse(FILE *tab, int full) {
  double t0 = vh_now();
  ibv_ibscene sc;
  if (load("ellipse", &sc)) return 0;
  if (!full) sc.t_end = 1.2;
  ell e;
  memset(&e, 0, sizeof e);
  e.first = 1;
  char msg[1024];
  if (run(&sc, ell_each, &e, msg)) {
    fprintf(stderr, "ellipse: %s\n", msg);
    return 0;
  }
  double a = sc.shape[0].a, b = sc.shape[0].b, T = sc.shape[0].tension, R = sqrt(a * b);
  double hh = (a - b) * (a - b) / ((a + b) * (a + b)), P0 = IBV_PI * (a + b) * (1 + 3 * hh / (10 + sqrt(4 - 3 * hh)));
  double Tc = T * 2 * IBV_PI * R / P0, Pest = 2 * IBV_PI / sqrt(3 * Tc / (sc.rho * R * R * R));
  double Pm = e.ncross >= 3 ? (e.cross[e.ncross - 1] - e.cross[0]) / (0.5 * (e.ncross - 1)) : NAN;
  double wall = vh_now() - t0;
  int ok = vh_check("scenes", "ellipse |A/A0 - 1| max", e.amax_drift, "<= 2e-3", e.amax_drift <= 2e-3, wall);
  ok &= vh_check("scenes", "ellipse period / capillary estimate", Pm / Pest, "in [1, 1.3]",
                 Pm / Pest >= 1 && Pm / Pest <= 1.3, wall);
  ok &= vh_check("scenes", "ellipse |a-b|(t_end) / |a-b|(0)", fabs(e.dlast / e.d0), "<= 0.5",
                 fabs(e.dlast / e.d0) <= 0.5, wall);
  row(tab, "ellipse", "period_measured", Pm, wall);
  row(tab, "ellipse", "period_estimate", Pest, wall);
  row(tab, "ellipse", "area_drift_max", e.amax_drift, wall);
  return ok;
}

typedef struct axes {
  double ax[4096], ay[4096], A0, drift;
  int n, cax, cay, ca;
} axes;
static void axes_each(void *ctx, ibv_ibrun *r, const double *v) {
  (void)r;
  axes *x = ctx;
  if (x->n == 0) x->A0 = v[x->ca];
  x->drift = vh_max(x->drift, fabs(v[x->ca] / x->A0 - 1));
  if (x->n < 4096) {
    x->ax[x->n] = v[x->cax];
    x->ay[x->n++] = v[x->cay];
  }
}

static int col(const ibv_ibscene *sc, const char *name);

static int cylinder(FILE *tab, int full) {
  double t0 = vh_now();
  axes *x = calloc(2, sizeof *x); /* the two runs' traces (large: on the heap) */
  if (!x) {
    fprintf(stderr, "cylinder: out of memory\n");
    return 0;
  }
  const char *name[2] = {"ellipse", "cylinder"};
  for (int i = 0; i < 2; i++) {
    ibv_ibscene sc;
    char msg[1024];
    if (load(name[i], &sc)) {
      free(x);
      return 0;
    }
    if (!full) sc.t_end = 0.3;
    x[i].ca = col(&sc, "area_0"), x[i].cax = col(&sc, "ax_0"), x[i].cay = col(&sc, "ay_0");
    if (x[i].ca < 0 || x[i].cax < 0 || x[i].cay < 0 || run(&sc, axes_each, &x[i], msg)) {
      fprintf(stderr, "cylinder: %s: %s\n", name[i], x[i].ca < 0 ? "no area_0, ax_0, ay_0 in the trace" : msg);
      free(x);
      return 0;
    }
  }
  double d = x[0].n == x[1].n && x[0].n > 1 ? 0 : NAN;
  for (int s = 0; s < x[0].n && s < x[1].n; s++)
    d = vh_max(d, vh_max(fabs(x[0].ax[s] - x[1].ax[s]), fabs(x[0].ay[s] - x[1].ay[s])));
  double wall = vh_now() - t0;
  int ok = vh_check("scenes", "cylinder max |semi-axes - ellipse's| (cm)", d, "<= 1e-12", d <= 1e-12, wall);
  ok &= vh_check("scenes", "cylinder |A/A0 - 1| max", x[1].drift, "<= 2e-3", x[1].drift <= 2e-3, wall);
  row(tab, "cylinder", "axes_vs_ellipse_max", d, wall);
  row(tab, "cylinder", "area_drift_max", x[1].drift, wall);
  free(x);
  return ok;
}

typedef struct last {
  double v[128];
  int n;
} last;
static void last_each(void *ctx, ibv_ibrun *r, const double *v) {
  last *l = ctx;
  l->n = ibv_ibrun_trace_count(r);
  memcpy(l->v, v, (size_t)l->n * sizeof(double));
}
static int col(const ibv_ibscene *sc, const char *name) { /* column of a trace name */
  ibv_ibrun *r;
  ibv_err err;
  ibv_ibscene s2 = *sc;
  s2.t_end = 0;
  if (ibv_ibrun_create(&r, &s2, &err)) return -1;
  int c = -1;
  for (int q = 0; q < ibv_ibrun_trace_count(r); q++)
    if (!strcmp(ibv_ibrun_trace_name(r, q), name)) c = q;
  ibv_ibrun_free(r);
  return c;
}

static int pressure(FILE *tab, int full) {
  double t0 = vh_now();
  ibv_ibscene sc;
  char msg[1024];
  last l;
  if (load("circle", &sc)) return 0;
  if (!full) sc.t_end = 0.2;
  int cdp = col(&sc, "dp"), cu = col(&sc, "umax");
  if (run(&sc, last_each, &l, msg)) {
    fprintf(stderr, "circle: %s\n", msg);
    return 0;
  }
  double ref = sc.shape[0].tension / sc.shape[0].radius, err = fabs(l.v[cdp] - ref) / ref;
  int ok = vh_check("scenes", "circle |dp - T/R| / (T/R)", err, "<= 1e-3", err <= 1e-3, vh_now() - t0);
  row(tab, "circle", "dp", l.v[cdp], vh_now() - t0);
  row(tab, "circle", "umax", l.v[cu], vh_now() - t0);
  t0 = vh_now();
  if (load("sphere", &sc)) return 0;
  if (!full) sc.t_end = 0.05;
  cdp = col(&sc, "dp");
  ibv_ibrun *r;
  ibv_err e2;
  if (ibv_ibrun_create(&r, &sc, &e2)) return 0;
  const ibv_structure *s = ibv_ibrun_structure(r);
  double sum = 0, R = sc.shape[0].radius;
  for (size_t q = 0; q < s->ns; q++) {
    double L = ibv_dist3(s->X + 3 * s->ends[2 * q], s->X + 3 * s->ends[2 * q + 1]);
    sum += s->kappa[q] * L * L;
  }
  ibv_ibrun_free(r);
  double T = sum / (2 * 4 * IBV_PI * R * R);
  if (run(&sc, last_each, &l, msg)) {
    fprintf(stderr, "sphere: %s\n", msg);
    return 0;
  }
  ref = 2 * T / R;
  err = fabs(l.v[cdp] - ref) / ref;
  ok &= vh_check("scenes", "sphere |dp - 2T/R| / (2T/R)", err, "<= 0.05", err <= 0.05, vh_now() - t0);
  row(tab, "sphere", "dp", l.v[cdp], vh_now() - t0);
  row(tab, "sphere", "2T/R", ref, vh_now() - t0);
  return ok;
}

static int stiff(void) {
  double t0 = vh_now();
  ibv_ibscene sc;
  char msg[1024] = "";
  if (load("stiff", &sc)) return 0;
  int rc1 = run(&sc, NULL, NULL, msg);
  sc.stiffness_factor = 64;
  int rc64 = run(&sc, NULL, NULL, msg);
  printf("  stiff x64: %s\n", msg);
  int ok = vh_check("scenes", "stiff x1 status (0 = ran to t_end)", rc1, "== 0", rc1 == 0, vh_now() - t0);
  ok &= vh_check("scenes", "stiff x64 status (6 = guard fired)", rc64, "== 6", rc64 == IBV_EBLOWUP, vh_now() - t0);
  return ok;
}

static int flap(FILE *tab, int full) {
  double t0 = vh_now();
  ibv_ibscene sc;
  char msg[1024];
  last l;
  if (load("flap", &sc)) return 0;
  if (!full) sc.t_end = 1.0;
  int cx = col(&sc, "tipx_0"), cq = col(&sc, "flux");
  if (run(&sc, last_each, &l, msg)) {
    fprintf(stderr, "flap: %s\n", msg);
    return 0;
  }
  double W = sc.size[1], QP = sc.body[0] * W * W * W / (12 * sc.mu), dx = (l.v[cx] - sc.shape[0].to[0]) / sc.h;
  double wall = vh_now() - t0;
  int ok = vh_check("scenes", "flap tip displacement downstream / h", dx, ">= 2", dx >= 2, wall);
  ok &= vh_check("scenes", "flap flux / Poiseuille flux", l.v[cq] / QP, "in (0, 1)", l.v[cq] > 0 && l.v[cq] < QP, wall);
  row(tab, "flap", "tip_dx_over_h", dx, wall);
  row(tab, "flap", "flux_over_poiseuille", l.v[cq] / QP, wall);
  return ok;
}

static int duct(FILE *tab) {
  double t0 = vh_now(), leak[2] = {0, 0}, QP = 0;
  for (int i = 0; i < 2; i++) {
    ibv_ibscene sc;
    char msg[1024];
    last l;
    if (load(i ? "duct3" : "duct1", &sc)) return 0;
    int cq = col(&sc, "flux");
    if (run(&sc, last_each, &l, msg)) {
      fprintf(stderr, "duct: %s\n", msg);
      return 0;
    }
    leak[i] = l.v[cq];
    QP = sc.body[1] * pow(sc.size[0], 3) / (12 * sc.mu);
  }
  double wall = vh_now() - t0;
  int ok = vh_check("scenes", "duct leak 3 layers / 1 layer", leak[1] / leak[0], "< 1, both > 0",
                    leak[1] > 0 && leak[1] < leak[0], wall);
  ok &= vh_check("scenes", "duct leak 1 layer / Poiseuille flux", leak[0] / QP, "< 1e-2", leak[0] / QP < 1e-2, wall);
  row(tab, "duct", "leak1", leak[0], wall);
  row(tab, "duct", "leak3", leak[1], wall);
  return ok;
}

typedef struct fluxes {
  double q[4096];
  int n, c;
} fluxes;
static void flux_each(void *ctx, ibv_ibrun *r, const double *v) {
  (void)r;
  fluxes *f = ctx;
  if (f->n < 4096) f->q[f->n++] = v[f->c];
}

static int drive(FILE *tab) {
  double t0 = vh_now();
  fluxes *f = calloc(2, sizeof *f); /* the two runs' flux series (large: on the heap) */
  if (!f) {
    fprintf(stderr, "drive: out of memory\n");
    return 0;
  }
  for (int i = 0; i < 2; i++) {
    ibv_ibscene sc;
    char msg[1024];
    if (load(i ? "pjump" : "bodyforce", &sc)) {
      free(f);
      return 0;
    }
    f[i].c = col(&sc, "flux");
    if (run(&sc, flux_each, &f[i], msg)) {
      fprintf(stderr, "drive: %s\n", msg);
      free(f);
      return 0;
    }
  }
  double d = 0, m = 0;
  for (int s = 0; s < f[0].n && s < f[1].n; s++) {
    d = vh_max(d, fabs(f[0].q[s] - f[1].q[s]));
    m = vh_max(m, fabs(f[0].q[s]));
  }
  if (f[0].n != f[1].n || m == 0) d = NAN;
  double wall = vh_now() - t0;
  row(tab, "drive", "flux_final", f[0].n > 0 ? f[0].q[f[0].n - 1] : NAN, wall);
  int ok = vh_check("scenes", "drive max |Q_body - Q_jump| / max |Q|", d / m, "<= 1e-10", d / m <= 1e-10, wall);
  free(f);
  return ok;
}

static int valve(void) {
  ibv_scene sc;
  ibv_err err;
  if (ibv_scene_read_file(&sc, "scenes/valve.cfg", &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 0;
  }
  int good = sc.has_design && sc.design.N == 48 && sc.has_fsi && sc.fsi.nx == 24;
  return vh_check("scenes", "valve.cfg is N = 48 on nx = 24 (1 = yes)", good, "== 1", good, 0);
}

int main(void) {
  ibc_threads();
  int full = vh_full_scale();
  FILE *tab = vh_table_open("scenes", "scene quantity value wall_s");
  int ok = ellipse(tab, full);
  ok &= cylinder(tab, full);
  ok &= pressure(tab, full);
  ok &= stiff();
  ok &= flap(tab, full);
  ok &= duct(tab);
  ok &= drive(tab);
  ok &= valve();
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
