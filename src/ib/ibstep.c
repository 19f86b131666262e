/* ibstep.c -- explicit midpoint IB step and blow-up guard (ibstep.h). */
#include "ib/ibstep.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ib/forces.h"
#include "ib/spread.h"

struct ibv_ib {
  ibv_fluid *fl;          /* borrowed */
  const ibv_structure *s; /* borrowed */
  ibv_kernel k;
  size_t n;            /* markers */
  double *X, *Xh, *Xn; /* X^n (the array ibv_ib_positions returns), X^{n+1/2}, X^{n+1} (n x 3) */
  double *U, *F;       /* marker velocity and force (n x 3) */
  double *un[3];       /* copy of u^n */
  double *f[3];        /* spread force density */
  double *uavg[3];     /* (u^n + u^{n+1})/2 */
  long step;
  double cfl;
  ibv_ib_times times; /* phase clocks (ibv_ib_get_times) */
  int oneshot;        /* 1: the one-shot operators (ibv_ib_set_oneshot) */
  ibv_stencil *st;    /* kernel weights of X^n, then of X^{n+1/2} */
  size_t *perm;       /* cell order: perm[m] is the file index of the m-th marker by grid cell */
  double *Xs, *Ws;    /* positions and marker values (U or F) in cell order (n x 3) */
  int tmax;           /* the fluid's threads at creation: the most the policy uses */
  int tuse;           /* threads of the steps after the last trial (thread policy) */
  double trial[2];    /* wall seconds of this period's trial steps on 1 and on tmax threads */
};

/* Thread policy. On a machine shared with other work a second thread can cost more wall time
 * than it saves (each wait at a barrier waits for a thread the machine may not run for
 * milliseconds), and which count wins changes with the load. In every period of
 * IBV_IB_PERIOD steps, steps IBV_IB_T0 .. IBV_IB_T0 + 2 IBV_IB_TRIAL - 1 are trials that
 * alternate 1 thread and tmax (alternating, so a change of load hits both alike; after the
 * start, so the first touch of the arrays is not in them); the other steps run on the
 * choice of the last trial, tmax only when its trials took less than 0.95 of the 1-thread
 * ones, 1 before the first trial. Nothing computed depends on the thread count (fluid.h,
 * spread.h: bitwise), so the choice changes the run time only; the trials are 10% of the
 * steps, half of them at the slower count. */
enum { IBV_IB_PERIOD = 200, IBV_IB_T0 = 20, IBV_IB_TRIAL = 10 };

static int policy_threads(const ibv_ib *ib) {
  if (ib->tmax <= 1) return 1;
  long k = ib->step % IBV_IB_PERIOD - IBV_IB_T0;
  if (k >= 0 && k < 2 * IBV_IB_TRIAL) return (k & 1) ? ib->tmax : 1;
  return ib->tuse;
}

static void policy_record(ibv_ib *ib, double wall) {
  if (ib->tmax <= 1) return;
  long k = ib->step % IBV_IB_PERIOD - IBV_IB_T0;
  if (k < 0 || k >= 2 * IBV_IB_TRIAL) return;
  ib->trial[k & 1] += wall;
  if (k == 2 * IBV_IB_TRIAL - 1) {
    ib->tuse = ib->trial[1] < 0.95 * ib->trial[0] ? ib->tmax : 1;
    ib->trial[0] = ib->trial[1] = 0;
  }
}

/* Marker order. The interpolation and spreading run over the markers sorted by the grid
 * cell that holds them (z, then y, then x), so consecutive markers touch the same cache
 * lines of the grid; the structure, the forces, the positions the caller sees and every
 * output keep the file order (perm maps between the two). Measured on the loaded machine
 * (CPU time, 1 thread, kernel weights + interpolation + spreading of the designed valves,
 * best of 8): 38.9 -> 35.4 ms for N = 192 on 48x48x96, 164.5 -> 147.5 ms for N = 384 on
 * 96x96x192. Interpolation and weights are per marker, so unchanged to the bit; spreading adds
 * into each grid point in the new order, which changes the last bits of f (README). Most
 * markers are target points that barely move: the order is made again every
 * IBV_IB_RESORT steps. */
/* First marker outside the walls or not finite; n if none. */
static size_t bad_marker(const ibv_grid *g, const double *X, size_t n) {
  for (size_t m = 0; m < n; m++)
    for (int a = 0; a < 3; a++) {
      double x = X[3 * m + a];
      if (!isfinite(x)) return m;
      if (!g->periodic[a] && (x < g->lo[a] || x > g->lo[a] + g->n[a] * g->h)) return m;
    }
  return n;
}

/* The box as "[x0, x1] x [y0, y1] x z periodic", for messages. */
static void box_text(const ibv_grid *g, char *buf, size_t len) {
  size_t k = 0;
  const char *ax = "xyz";
  for (int a = 0; a < 3 && k < len; a++) {
    int w = g->periodic[a]
                ? snprintf(buf + k, len - k, "%s%c periodic", a ? " x " : "", ax[a])
                : snprintf(buf + k, len - k, "%s[%g, %g]", a ? " x " : "", g->lo[a], g->lo[a] + g->n[a] * g->h);
    if (w < 0) break;
    k += (size_t)w;
  }
}

enum { IBV_IB_RESORT = 10000 };
typedef struct {
  long key;
  size_t idx;
} cell_key;
static int cell_key_cmp(const void *a, const void *b) {
  const cell_key *x = a, *y = b;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return x->idx < y->idx ? -1 : x->idx > y->idx;
}
static int sort_markers(ibv_ib *ib, ibv_err *err) {
  const ibv_grid *g = ibv_fluid_grid(ib->fl);
  cell_key *k = malloc((ib->n + 1) * sizeof *k);
  if (!k) return ibv_fail(err, IBV_ENOMEM, "ib: out of memory sorting %zu markers", ib->n);
  for (size_t m = 0; m < ib->n; m++) {
    long c[3];
    for (int a = 0; a < 3; a++) {
      double x = floor((ib->X[3 * m + a] - g->lo[a]) / g->h);
      long v = isfinite(x) ? (long)fmax(fmin(x, 1e9), -1e9) : 0;
      if (g->periodic[a]) v = ((v % g->n[a]) + g->n[a]) % g->n[a];
      c[a] = v < 0 ? 0 : v >= g->n[a] ? g->n[a] - 1 : v;
    }
    k[m].key = (c[2] * g->n[1] + c[1]) * g->n[0] + c[0];
    k[m].idx = m;
  }
  qsort(k, ib->n, sizeof *k, cell_key_cmp);
  for (size_t m = 0; m < ib->n; m++) ib->perm[m] = k[m].idx;
  free(k);
  return IBV_OK;
}
static void gather(const size_t *perm, size_t n, const double *src, double *dst) {
  for (size_t m = 0; m < n; m++) {
    const double *a = src + 3 * perm[m];
    dst[3 * m] = a[0], dst[3 * m + 1] = a[1], dst[3 * m + 2] = a[2];
  }
}
static void scatter(const size_t *perm, size_t n, const double *src, double *dst) {
  for (size_t m = 0; m < n; m++) {
    double *a = dst + 3 * perm[m];
    a[0] = src[3 * m], a[1] = src[3 * m + 1], a[2] = src[3 * m + 2];
  }
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
void ibv_ib_set_oneshot(ibv_ib *ib, int on) { ib->oneshot = on != 0; }
int ibv_ib_set_simd(ibv_ib *ib, int simd) { return ibv_stencil_set_simd(ib->st, simd); }
void ibv_ib_get_times(const ibv_ib *ib, ibv_ib_times *t) { *t = ib->times; }
void ibv_ib_reset_times(ibv_ib *ib) { memset(&ib->times, 0, sizeof ib->times); }

void ibv_ib_free(ibv_ib *ib) {
  if (!ib) return;
  free(ib->X);
  free(ib->Xh);
  free(ib->Xn);
  free(ib->U);
  free(ib->F);
  free(ib->perm);
  free(ib->Xs);
  free(ib->Ws);
  ibv_stencil_free(ib->st);
  for (int c = 0; c < 3; c++) {
    free(ib->un[c]);
    free(ib->f[c]);
    free(ib->uavg[c]);
  }
  free(ib);
}

int ibv_ib_create(ibv_ib **out, ibv_fluid *fl, const ibv_structure *s, const ibv_kernel *k, ibv_err *err) {
  *out = NULL;
  if (!fl || !s || !k) return ibv_fail(err, IBV_EINPUT, "ib: null argument");
  int st = ibv_structure_check(s, err);
  if (st) return st;
  const ibv_grid *g = ibv_fluid_grid(fl);
  size_t bad = bad_marker(g, s->X, s->n);
  if (bad < s->n) { /* in file order, before the cell sort would clamp it into the box */
    char box[160];
    box_text(g, box, sizeof box);
    const double *x = s->X + 3 * bad;
    return ibv_fail(err, IBV_EINPUT, "ib: marker %zu at (%.5g, %.5g, %.5g) is outside the box %s (cm) or not finite",
                    bad, x[0], x[1], x[2], box);
  }
  ibv_ib *ib = calloc(1, sizeof *ib);
  if (!ib) return ibv_fail(err, IBV_ENOMEM, "ib: out of memory");
  ib->fl = fl;
  ib->s = s;
  ib->k = *k;
  ib->n = s->n;
  size_t b = (3 * s->n + 1) * sizeof(double);
  ib->X = malloc(b);
  ib->Xh = malloc(b);
  ib->Xn = malloc(b);
  ib->U = malloc(b);
  ib->F = malloc(b);
  ib->Xs = malloc(b);
  ib->Ws = malloc(b);
  ib->perm = malloc((s->n + 1) * sizeof *ib->perm);
  int rc = ibv_stencil_create(&ib->st, g, k, s->n, err);
  if (rc) {
    ibv_ib_free(ib);
    return rc;
  }
  ib->tmax = ibv_fluid_threads(fl); /* the fluid's threads: --threads 1 means 1 */
  ib->tuse = 1;
  ibv_stencil_set_threads(ib->st, ib->tmax);
  int ok = ib->X && ib->Xh && ib->Xn && ib->U && ib->F && ib->Xs && ib->Ws && ib->perm;
  for (int c = 0; c < 3; c++) {
    size_t m = ibv_grid_size(g, c);
    ib->un[c] = malloc(m * sizeof(double));
    ib->f[c] = malloc(m * sizeof(double));
    ib->uavg[c] = malloc(m * sizeof(double));
    ok = ok && ib->un[c] && ib->f[c] && ib->uavg[c];
  }
  if (!ok) {
    ibv_ib_free(ib);
    return ibv_fail(err, IBV_ENOMEM, "ib: out of memory for %zu markers", s->n);
  }
  memcpy(ib->X, s->X, 3 * s->n * sizeof(double));
  if ((rc = sort_markers(ib, err))) {
    ibv_ib_free(ib);
    return rc;
  }
  *out = ib;
  return IBV_OK;
}

double *ibv_ib_positions(ibv_ib *ib) { return ib->X; }
long ibv_ib_steps(const ibv_ib *ib) { return ib->step; }
double ibv_ib_last_cfl(const ibv_ib *ib) { return ib->cfl; }
void ibv_ib_set_counters(ibv_ib *ib, long steps, double cfl) {
  ib->step = steps;
  ib->cfl = cfl;
}

const size_t *ibv_ib_order(const ibv_ib *ib) { return ib->perm; }

int ibv_ib_set_order(ibv_ib *ib, const size_t *order, ibv_err *err) {
  unsigned char *seen = calloc(ib->n + 1, 1);
  if (!seen) return ibv_fail(err, IBV_ENOMEM, "ib: out of memory checking a marker order");
  int ok = 1;
  for (size_t m = 0; m < ib->n && ok; m++) {
    ok = order[m] < ib->n && !seen[order[m]];
    if (ok) seen[order[m]] = 1;
  }
  free(seen);
  if (!ok) return ibv_fail(err, IBV_EINPUT, "ib: the marker order is not a permutation of the %zu markers", ib->n);
  memcpy(ib->perm, order, ib->n * sizeof *order);
  return IBV_OK;
}

double ibv_ib_energy(const ibv_ib *ib) {
  double E = 0.0;
  /* F is scratch between steps */
  ibv_structure_forces(ib->s, ib->X, IBV_FORCE_ALL, ib->F, &E, NULL);
  return E;
}

/* Largest |u| over the stored faces; *where gets "component c at (i,j,k)";
 * returns NaN (and its place) as soon as a value is not finite. */
static double max_speed(const ibv_grid *g, double *const u[3], int *wc, int wijk[3]) {
  double big = 0.0;
  *wc = -1;
  for (int c = 0; c < 3; c++) {
    size_t m = ibv_grid_size(g, c);
    for (size_t q = 0; q < m; q++) {
      double a = fabs(u[c][q]);
      if (!(a <= big)) {
        big = a;
        *wc = c;
        size_t n0 = (size_t)ibv_grid_count(g, c, 0), n1 = (size_t)ibv_grid_count(g, c, 1);
        wijk[0] = (int)(q % n0);
        wijk[1] = (int)((q / n0) % n1);
        wijk[2] = (int)(q / (n0 * n1));
        if (isnan(a)) return a;
      }
    }
  }
  return big;
}

/* The marker with the largest |U| (or the first non-finite one). */
static size_t fastest_marker(const double *U, size_t n, double *speed) {
  size_t w = 0;
  double big = -1.0;
  for (size_t m = 0; m < n; m++) {
    double v = sqrt(U[3 * m] * U[3 * m] + U[3 * m + 1] * U[3 * m + 1] + U[3 * m + 2] * U[3 * m + 2]);
    if (!(v <= big)) {
      big = v;
      w = m;
      if (isnan(v)) break;
    }
  }
  *speed = big;
  return w;
}

/* out: the marker that left the box (bad_marker), or n when the cause is the velocity. */
static int blowup(ibv_ib *ib, double dt, const char *why, size_t out, const double *Xout, double *const u[3],
                  ibv_err *err) {
  const ibv_grid *g = ibv_fluid_grid(ib->fl);
  if (out < ib->n) {
    char box[160];
    box_text(g, box, sizeof box);
    const double *x = Xout + 3 * out;
    return ibv_fail(err, IBV_EBLOWUP,
                    "blow-up at step %ld, t = %.6g s (dt = %.3g s): %s: marker %zu at (%.5g, %.5g, %.5g), box %s (cm)",
                    ib->step + 1, ibv_fluid_time(ib->fl), dt, why, out, x[0], x[1], x[2], box);
  }
  int wc, wijk[3] = {0, 0, 0};
  double umax = max_speed(g, u, &wc, wijk);
  /* the markers' speed in u^{n+1} at X^{n+1/2} (U still holds the half step's, from u^n,
   * which is 0 at a first step); the file order, so the index is the structure's */
  ibv_err e2;
  if (ibv_interp_velocity(g, &ib->k, (const double *const *)u, ib->n, ib->Xh, ib->U, &e2))
    for (size_t q = 0; q < 3 * ib->n; q++) ib->U[q] = NAN;
  double vmax;
  size_t m = fastest_marker(ib->U, ib->n, &vmax);
  double strain = 0.0;
  long e = ibv_structure_worst_spring(ib->s, ib->Xh, &strain);
  return ibv_fail(err, IBV_EBLOWUP,
                  "blow-up at step %ld, t = %.6g s (dt = %.3g s): %s; max |u| = %.4g cm/s "
                  "(CFL %.3g) at component %d face (%d,%d,%d); fastest marker %zu (u^{n+1} at X^{n+1/2}) at "
                  "(%.5g, %.5g, %.5g) moving %.4g cm/s; largest spring strain %.4g (spring %ld)",
                  ib->step + 1, ibv_fluid_time(ib->fl), dt, why, umax, umax * dt / g->h, wc, wijk[0], wijk[1], wijk[2],
                  m, ib->n ? ib->Xh[3 * m] : NAN, ib->n ? ib->Xh[3 * m + 1] : NAN, ib->n ? ib->Xh[3 * m + 2] : NAN,
                  vmax, strain, e);
}

int ibv_ib_step(ibv_ib *ib, double dt, const double body[3], ibv_err *err) {
  if (!(dt > 0) || !isfinite(dt)) return ibv_fail(err, IBV_EINPUT, "ib: dt = %g", dt);
  const ibv_grid *g = ibv_fluid_grid(ib->fl);
  size_t n = ib->n;
  double *u[3];
  for (int c = 0; c < 3; c++) u[c] = ibv_fluid_velocity(ib->fl, c);
  int st;
  ibv_ib_times *tm = &ib->times;
  double t0 = now(), t1;
  const double t_start = t0;
  const int nth = policy_threads(ib);
  ibv_fluid_set_threads(ib->fl, nth);
  ibv_stencil_set_threads(ib->st, nth);
  size_t out = bad_marker(g, ib->X, n); /* positions written between steps (ibv_ib_positions) */
  if (out < n) {
    char box[160];
    box_text(g, box, sizeof box);
    const double *x = ib->X + 3 * out;
    return ibv_fail(err, IBV_EINPUT,
                    "ib: step %ld: marker %zu at (%.5g, %.5g, %.5g) is outside the box %s (cm) or not finite",
                    ib->step + 1, out, x[0], x[1], x[2], box);
  }
  if (ib->step > 0 && ib->step % IBV_IB_RESORT == 0 && (st = sort_markers(ib, err))) return st;
  /* X^{n+1/2} = X^n + dt/2 J(X^n) u^n (in cell order, U back in file order) */
  if (ib->oneshot) {
    gather(ib->perm, n, ib->X, ib->Xs);
    st = ibv_interp_velocity(g, &ib->k, (const double *const *)u, n, ib->Xs, ib->Ws, err);
  } else if (!(st = ibv_stencil_set_order(ib->st, n, ib->X, ib->perm, err))) /* reads X in cell order */
    ibv_stencil_interp(ib->st, (const double *const *)u, ib->Ws);
  if (st) return st;
  scatter(ib->perm, n, ib->Ws, ib->U);
  for (size_t q = 0; q < 3 * n; q++) ib->Xh[q] = ib->X[q] + 0.5 * dt * ib->U[q];
  out = bad_marker(g, ib->Xh, n);
  if (out < n) return blowup(ib, dt, "a half-step position left the box or is not finite", out, ib->Xh, u, err);
  t1 = now(), tm->interp_n += t1 - t0, t0 = t1;
  /* F^{n+1/2} and f = S F */
  st = ibv_structure_forces(ib->s, ib->Xh, IBV_FORCE_ALL, ib->F, NULL, err);
  if (st) return st;
  t1 = now(), tm->forces += t1 - t0, t0 = t1;
  if (ib->oneshot)
    gather(ib->perm, n, ib->Xh, ib->Xs);
  else if ((st = ibv_stencil_set_order(ib->st, n, ib->Xh, ib->perm, err)))
    return st;
  t1 = now(), tm->weights += t1 - t0, t0 = t1;
  for (int c = 0; c < 3; c++) {
    memset(ib->f[c], 0, ibv_grid_size(g, c) * sizeof(double));
    memcpy(ib->un[c], u[c], ibv_grid_size(g, c) * sizeof(double));
  }
  gather(ib->perm, n, ib->F, ib->Ws);
  if (ib->oneshot)
    st = ibv_spread_force(g, &ib->k, n, ib->Xs, ib->Ws, ib->f, err);
  else
    ibv_stencil_spread(ib->st, ib->Ws, ib->f);
  if (st) return st;
  t1 = now(), tm->spread += t1 - t0, t0 = t1;
  ibv_fluid_forcing fo;
  memset(&fo, 0, sizeof fo);
  for (int c = 0; c < 3; c++) {
    fo.body[c] = body ? body[c] : 0.0;
    fo.face[c] = ib->f[c];
  }
  st = ibv_fluid_step(ib->fl, dt, &fo, err);
  if (st) return st;
  t1 = now(), tm->fluid += t1 - t0, t0 = t1;
  /* guard on u^{n+1}, folded into the pass that forms (u^n + u^{n+1})/2: max |u| and
   * whether every value is finite; the full scan of max_speed runs only to word a blow-up. */
  double umax = 0.0;
  int finite = 1;
  const int nt = nth;
  for (int c = 0; c < 3; c++) {
    const size_t m = ibv_grid_size(g, c);
    const double *a = ib->un[c], *b = u[c];
    double *avg = ib->uavg[c];
#pragma omp parallel for schedule(static) reduction(max : umax) reduction(& : finite) num_threads(nt) if (nt > 1)
    for (size_t q = 0; q < m; q++) {
      avg[q] = 0.5 * (a[q] + b[q]);
      const double v = fabs(b[q]);
      finite &= v <= DBL_MAX; /* 0 for NaN and inf */
      umax = v > umax ? v : umax;
    }
  }
  if (!finite) return blowup(ib, dt, "the velocity is not finite", n, NULL, u, err);
  ib->cfl = umax * dt / g->h;
  if (ib->cfl > 1.0) return blowup(ib, dt, "the CFL number passed 1", n, NULL, u, err);
  /* X^{n+1} = X^n + dt J(X^{n+1/2}) (u^n + u^{n+1})/2 */
  t1 = now(), tm->guard += t1 - t0, t0 = t1;
  if (ib->oneshot)
    st = ibv_interp_velocity(g, &ib->k, (const double *const *)ib->uavg, n, ib->Xs, ib->Ws, err);
  else
    ibv_stencil_interp(ib->st, (const double *const *)ib->uavg, ib->Ws);
  if (st) return st;
  scatter(ib->perm, n, ib->Ws, ib->U);
  for (size_t q = 0; q < 3 * n; q++) ib->Xn[q] = ib->X[q] + dt * ib->U[q];
  out = bad_marker(g, ib->Xn, n);
  if (out < n) return blowup(ib, dt, "a marker left the box or is not finite", out, ib->Xn, u, err);
  memcpy(ib->X, ib->Xn, 3 * n * sizeof(double)); /* X keeps its address (ibstep.h) */
  t1 = now(), tm->interp_h += t1 - t0;
  policy_record(ib, t1 - t_start);
  ib->step++;
  tm->steps++;
  if (nth > 1) tm->threaded_steps++;
  return IBV_OK;
}
