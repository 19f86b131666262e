/* fluid.c -- the staggered-grid Navier-Stokes integrator of fluid.h.
 *
 * Discrete operators (h the cell width, grid.h indexing):
 *   G_c p  at face i_c of component c:  (p_{i_c} - p_{i_c - 1}) / h   (periodic wrap; the wall
 *          faces of a wall axis are not unknowns and get nothing);
 *   D u    at cell i:  sum_c (u_c at face i_c + 1  -  u_c at face i_c) / h;
 *   L      the 7-point Laplacian of fastsolve.h with each field's boundary rule;
 *   N_c = sum_a U_a d_a u_c, the advective form, with U_c = u_c at the face and, for a != c,
 *          U_a = the average of the four u_a faces around the u_c face;
 *          d_a centred: (u_{+1} - u_{-1}) / 2h;
 *          d_a upwind-biased third order (U_a > 0):
 *              (2 u_{+1} + 3 u_0 - 6 u_{-1} + u_{-2}) / 6h,  mirrored for U_a < 0.
 * Convection reads each component from a copy padded by two layers of ghost values:
 * periodic axes wrap; across a wall a tangential component is odd (u_{-1-m} = -u_m, zero at
 * the wall) and the normal component even about the wall face (u_{-m} = u_m; it vanishes
 * there with its first derivative, by continuity, so the even extension is smooth).
 * Threads: the row loops are orphaned worksharing loops, schedule(guided): each thread streams
 * large contiguous blocks of rows first (small interleaved chunks kept two threads from any
 * gain, README "The FSI step"), small ones at the end for a thread the machine's load delays.
 * Every row is computed alone, so no result depends on the thread count. */
#include "fluid/fluid.h"

#include <fftw3.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/ibv.h"
#include "fluid/fastsolve.h"
#include "fluid/stencil.h"

struct ibv_fluid {
  ibv_grid g;
  ibv_fluid_params par;
  int cnt[4][3];                 /* stored counts of component c along axis a */
  size_t size[4];                /* stored points of component c */
  int pcnt[3][3];                /* padded counts (cnt + 4) for the convection copies */
  double *u[3];                  /* velocity, cm/s */
  double *p;                     /* pressure p^{n-1/2}, dyn/cm^2 */
  double *phi, *div;             /* cell work arrays */
  double *rhs;                   /* face work array (largest component) */
  double *N[3], *Nold[3];        /* convection N^n and N^{n-1} (only with convection) */
  double *pad[3];                /* padded velocity copies (only with convection) */
  ibv_fluid_state_force *sforce; /* NULL or the caller's state force (fluid.h) */
  void *sforce_ctx;              /* its context, borrowed */
  ibv_fastsolve *fs[4];
  int have_old;   /* N^{n-1} is available */
  double dt_old;  /* the step that produced N^{n-1}'s successor (for variable-step AB2) */
  int nthreads;   /* OpenMP threads of the loops: params.threads, 1 on grids below
                         * IBV_FLUID_OMP_MIN_POINTS cells (fastsolve.h) */
  int maxthreads; /* nthreads at creation: the most ibv_fluid_set_threads allows */
  int avx2;       /* the convection rows in AVX2 (ibv_fluid_set_simd; default: where the CPU has it) */
  double t;       /* s */
  size_t bytes;
  ibv_fluid_times times; /* phase clocks (ibv_fluid_get_times) */
};

void ibv_fluid_params_default(ibv_fluid_params *p) {
  memset(p, 0, sizeof *p);
  p->rho = 1.0;
  p->mu = 0.04;
  p->convection = IBV_CONV_UPWIND3;
  p->threads = 2;
  p->fft_estimate = 0;
  p->wisdom_path = NULL;
}

void ibv_fluid_free(ibv_fluid *fl) {
  if (!fl) return;
  for (int c = 0; c < 3; c++) {
    fftw_free(fl->u[c]);
    fftw_free(fl->N[c]);
    fftw_free(fl->Nold[c]);
    fftw_free(fl->pad[c]);
  }
  fftw_free(fl->p);
  fftw_free(fl->phi);
  fftw_free(fl->div);
  fftw_free(fl->rhs);
  for (int c = 0; c < 4; c++) ibv_fastsolve_free(fl->fs[c]);
  free(fl);
}

static double *zalloc(ibv_fluid *fl, size_t n) {
  double *a = fftw_alloc_real(n ? n : 1);
  if (a) {
    memset(a, 0, (n ? n : 1) * sizeof *a);
    fl->bytes += n * sizeof *a;
  }
  return a;
}

/* Signed area of {0 <= X <= x, 0 <= Y <= y (orientations signed)} inside the disk X^2+Y^2 <= R^2. */
static double quadrant_area(double x, double y, double R) {
  double sx = x < 0 ? -1 : 1, sy = y < 0 ? -1 : 1;
  x = fmin(fabs(x), R);
  y = fmin(fabs(y), R);
  double area;
  if (x * x + y * y <= R * R) {
    area = x * y;
  } else {
    double a = sqrt(R * R - y * y); /* where the circle meets Y = y; a < x */
    double F1 = 0.5 * (x * sqrt(fmax(R * R - x * x, 0)) + R * R * asin(fmin(x / R, 1)));
    double F0 = 0.5 * (a * sqrt(fmax(R * R - a * a, 0)) + R * R * asin(fmin(a / R, 1)));
    area = a * y + (F1 - F0);
  }
  return sx * sy * area;
}

/* Area of the rectangle [x0,x1] x [y0,y1] inside the disk of radius R at the origin. */
static double rect_disk_area(double x0, double x1, double y0, double y1, double R) {
  return quadrant_area(x1, y1, R) - quadrant_area(x0, y1, R) - quadrant_area(x1, y0, R) + quadrant_area(x0, y0, R);
}

int ibv_fluid_create(ibv_fluid **out, const ibv_grid *g, const ibv_fluid_params *p, ibv_err *err) {
  *out = NULL;
  ibv_fluid_params def;
  if (!p) {
    ibv_fluid_params_default(&def);
    p = &def;
  }
  if (!(p->rho > 0) || !(p->mu >= 0))
    return ibv_fail(err, IBV_EINPUT, "fluid: need rho > 0 and mu >= 0 (got %g, %g)", p->rho, p->mu);
  if (p->convection < IBV_CONV_UPWIND3 || p->convection > IBV_CONV_NONE)
    return ibv_fail(err, IBV_EINPUT, "fluid: unknown convection scheme %d", p->convection);
  ibv_fluid *fl = calloc(1, sizeof *fl);
  if (!fl) return ibv_fail(err, IBV_ENOMEM, "fluid: out of memory");
  fl->g = *g;
  fl->par = *p;
  size_t maxface = 0;
  for (int c = 0; c < 4; c++) {
    for (int a = 0; a < 3; a++) fl->cnt[c][a] = ibv_grid_count(g, c, a);
    fl->size[c] = ibv_grid_size(g, c);
    if (c < 3 && fl->size[c] > maxface) maxface = fl->size[c];
  }
  int ok = 1;
  for (int c = 0; c < 3; c++) ok = ok && (fl->u[c] = zalloc(fl, fl->size[c]));
  ok = ok && (fl->p = zalloc(fl, fl->size[3])) && (fl->phi = zalloc(fl, fl->size[3])) &&
       (fl->div = zalloc(fl, fl->size[3])) && (fl->rhs = zalloc(fl, maxface));
  if (ok && p->convection != IBV_CONV_NONE) {
    for (int c = 0; c < 3; c++) {
      size_t np = 1;
      for (int a = 0; a < 3; a++) {
        fl->pcnt[c][a] = fl->cnt[c][a] + 4;
        np *= (size_t)fl->pcnt[c][a];
      }
      ok = ok && (fl->N[c] = zalloc(fl, fl->size[c])) && (fl->Nold[c] = zalloc(fl, fl->size[c])) &&
           (fl->pad[c] = zalloc(fl, np));
    }
  }
  if (!ok) {
    ibv_fluid_free(fl);
    return ibv_fail(err, IBV_ENOMEM, "fluid: out of memory for a %dx%dx%d grid", g->n[0], g->n[1], g->n[2]);
  }
  fl->avx2 = ibv_fluid_has_avx2();
  fl->nthreads = fl->maxthreads = (p->threads > 0 && fl->size[3] >= IBV_FLUID_OMP_MIN_POINTS) ? p->threads : 1;
  ibv_fastsolve_opts fo;
  ibv_fastsolve_opts_default(&fo);
  fo.threads = fl->nthreads;
  fo.estimate = p->fft_estimate;
  fo.wisdom_path = p->wisdom_path;
  for (int c = 0; c < 4; c++) {
    int st = ibv_fastsolve_create(&fl->fs[c], g, c, &fo, err);
    if (st) {
      ibv_fluid_free(fl);
      return st;
    }
  }
  size_t fsbytes = 0;
  for (int c = 0; c < 4; c++) fsbytes += fl->size[c] * sizeof(double); /* FFTW work arrays */
  fl->bytes += fsbytes;
  *out = fl;
  return IBV_OK;
}

double *ibv_fluid_velocity(ibv_fluid *fl, int c) { return (c >= 0 && c < 3) ? fl->u[c] : NULL; }
double *ibv_fluid_pressure(ibv_fluid *fl) { return fl->p; }
const ibv_grid *ibv_fluid_grid(const ibv_fluid *fl) { return &fl->g; }
double ibv_fluid_time(const ibv_fluid *fl) { return fl->t; }
void ibv_fluid_set_time(ibv_fluid *fl, double t) { fl->t = t; }
void ibv_fluid_restart(ibv_fluid *fl) { fl->have_old = 0; }
void ibv_fluid_set_threads(ibv_fluid *fl, int threads) {
  fl->nthreads = threads < 1 ? 1 : threads > fl->maxthreads ? fl->maxthreads : threads;
  for (int c = 0; c < 4; c++) ibv_fastsolve_set_threads(fl->fs[c], fl->nthreads);
}
double ibv_fluid_density(const ibv_fluid *fl) { return fl->par.rho; }
int ibv_fluid_threads(const ibv_fluid *fl) { return fl->nthreads; }
void ibv_fluid_set_state_force(ibv_fluid *fl, ibv_fluid_state_force *fn, void *ctx) {
  fl->sforce = fn;
  fl->sforce_ctx = fn ? ctx : NULL;
}
size_t ibv_fluid_bytes(const ibv_fluid *fl) { return fl->bytes; }
/* after a step Nold holds N^n (the swap at the end of ibv_fluid_step); the next step's
 * convection() overwrites N entirely, so Nold, have_old and dt_old are the whole history */
double *ibv_fluid_history(ibv_fluid *fl, int c) { return (c >= 0 && c < 3) ? fl->Nold[c] : NULL; }
void ibv_fluid_history_get(const ibv_fluid *fl, int *have_old, double *dt_old) {
  *have_old = fl->have_old;
  *dt_old = fl->dt_old;
}
void ibv_fluid_history_set(ibv_fluid *fl, int have_old, double dt_old) {
  fl->have_old = have_old && fl->par.convection != IBV_CONV_NONE;
  fl->dt_old = dt_old;
}
void ibv_fluid_get_times(const ibv_fluid *fl, ibv_fluid_times *t) { *t = fl->times; }
void ibv_fluid_reset_times(ibv_fluid *fl) { memset(&fl->times, 0, sizeof fl->times); }

/* ---- discrete operators ------------------------------------------------------------------ */

/* div = D u (1/s). */
static void divergence(const ibv_fluid *fl, double *const u[3], double *div) {
  const ibv_grid *g = &fl->g;
  const int n0 = g->n[0], n1 = g->n[1], n2 = g->n[2];
  const double ih = 1.0 / g->h;
#pragma omp for collapse(2) schedule(guided) nowait
  for (int k = 0; k < n2; k++)
    for (int j = 0; j < n1; j++) {
      int jp = (g->periodic[1] && j + 1 == n1) ? 0 : j + 1;
      int kp = (g->periodic[2] && k + 1 == n2) ? 0 : k + 1;
      const double *u0 = u[0] + ibv_grid_index(g, 0, 0, j, k);
      const double *v0 = u[1] + ibv_grid_index(g, 1, 0, j, k);
      const double *v1 = u[1] + ibv_grid_index(g, 1, 0, jp, k);
      const double *w0 = u[2] + ibv_grid_index(g, 2, 0, j, k);
      const double *w1 = u[2] + ibv_grid_index(g, 2, 0, j, kp);
      double *d = div + ibv_grid_index(g, IBV_CELL, 0, j, k);
#pragma omp simd
      for (int i = 0; i < n0 - 1; i++) d[i] = ((u0[i + 1] - u0[i]) + (v1[i] - v0[i]) + (w1[i] - w0[i])) * ih;
      const int i = n0 - 1, ip = g->periodic[0] ? 0 : n0; /* the last cell: its x face wraps where periodic */
      d[i] = ((u0[ip] - u0[i]) + (v1[i] - v0[i]) + (w1[i] - w0[i])) * ih;
    }
}

/* One row (j, k) of component c: y[i] += s (G_c p)_i on its interior faces (the caller skips
 * wall rows of c's own axis). */
static inline void gradient_row(const ibv_grid *g, int c, int j, int k, double sh, const double *p, double *y) {
  const int n0 = g->n[0];
  const ptrdiff_t ps1 = n0, ps2 = (ptrdiff_t)n0 * g->n[1];
  if (c == 0) {
    const double *pr = p + ps1 * j + ps2 * k;
#pragma omp simd
    for (int i = 1; i < n0; i++) y[i] += sh * (pr[i] - pr[i - 1]);
    if (g->periodic[0]) y[0] += sh * (pr[0] - pr[n0 - 1]);
    return;
  }
  const double *pr, *pm;
  if (c == 1) {
    pr = p + ps1 * (j == g->n[1] ? 0 : j) + ps2 * k;
    pm = p + ps1 * (j > 0 ? j - 1 : g->n[1] - 1) + ps2 * k;
  } else {
    pr = p + ps1 * j + ps2 * (k == g->n[2] ? 0 : k);
    pm = p + ps1 * j + ps2 * (k > 0 ? k - 1 : g->n[2] - 1);
  }
#pragma omp simd
  for (int i = 0; i < n0; i++) y[i] += sh * (pr[i] - pm[i]);
}

/* 1 when row (j, k) of component c lies on a wall of c's own axis (y or z). */
static inline int wall_row(const ibv_grid *g, int c, int j, int k) {
  if (c == 1 && !g->periodic[1]) return j == 0 || j == g->n[1];
  if (c == 2 && !g->periodic[2]) return k == 0 || k == g->n[2];
  return 0;
}

/* y_c += s * (G_c p) on the interior faces of component c. */
static void add_gradient(const ibv_fluid *fl, int c, double s, const double *p, double *y) {
  const ibv_grid *g = &fl->g;
  const int *cnt = fl->cnt[c];
  const ptrdiff_t s1 = cnt[0], s2 = (ptrdiff_t)cnt[0] * cnt[1];
  const double sh = s / g->h;
#pragma omp for collapse(2) schedule(guided) nowait
  for (int k = 0; k < cnt[2]; k++)
    for (int j = 0; j < cnt[1]; j++)
      if (!wall_row(g, c, j, k)) gradient_row(g, c, j, k, sh, p, y + s1 * j + s2 * k);
}

/* The explicit part of step 2 of fluid.h for component c, fused row by row:
 * rhs = (I + nu dt/2 L) u^n - dt (wa Na + wb Nb) - (dt/rho) G p^{n-1/2} + (dt/rho) f, with f the
 * caller's body and face forces (the state force is added after it, by step_core). */
static void build_rhs(const ibv_fluid *fl, int c, double dt, double *const Na[3], double wa, double *const Nb[3],
                      double wb, const ibv_fluid_forcing *f, double *rhs) {
  const ibv_grid *g = &fl->g;
  const int *cnt = fl->cnt[c];
  int kind[3];
  for (int a = 0; a < 3; a++) kind[a] = ibv_axis_kind(g, c, a);
  const ptrdiff_t s1 = cnt[0], s2 = (ptrdiff_t)cnt[0] * cnt[1];
  const double nu = fl->par.mu / fl->par.rho;
  const double bh2 = 0.5 * nu * dt / (g->h * g->h), sh = -dt / (fl->par.rho * g->h);
  const double *u = fl->u[c], *p = fl->p;
  const double *A = Na ? Na[c] : NULL, *B = (Na && Nb) ? Nb[c] : NULL;
  const double fb = f ? dt / fl->par.rho * f->body[c] : 0, fs = dt / fl->par.rho;
  const double *F = f ? f->face[c] : NULL;
  const int i0 = (c == 0 && !g->periodic[0]) ? 1 : 0, i1 = cnt[0] - i0; /* interior faces */
#pragma omp for collapse(2) schedule(guided) nowait
  for (int k = 0; k < cnt[2]; k++)
    for (int j = 0; j < cnt[1]; j++) {
      const ptrdiff_t off = s1 * j + s2 * k;
      const double *row = u + off;
      double *out = rhs + off;
      ibv_nbr ny, nz;
      if (!ibv_nbr_rows(kind[1], j, cnt[1], row, s1, &ny) || !ibv_nbr_rows(kind[2], k, cnt[2], row, s2, &nz)) {
        for (int i = 0; i < cnt[0]; i++) out[i] = 0;
        continue;
      }
      ibv_lap_row(kind[0], cnt[0], row, &ny, &nz, 1.0, bh2, out);
      if (A && B) {
        const double *a = A + off, *b = B + off;
#pragma omp simd
        for (int i = 0; i < cnt[0]; i++) out[i] -= dt * (wa * a[i] + wb * b[i]);
      } else if (A) {
        const double *a = A + off;
#pragma omp simd
        for (int i = 0; i < cnt[0]; i++) out[i] -= dt * wa * a[i];
      }
      gradient_row(g, c, j, k, sh, p, out);
      if (F) {
        const double *Fr = F + off;
#pragma omp simd
        for (int i = i0; i < i1; i++) out[i] += fb + fs * Fr[i];
      } else if (fb != 0) {
        for (int i = i0; i < i1; i++) out[i] += fb;
      }
    }
}

/* The interior of component c's padded copy (two ghost layers per side, filled by
 * fill_ghosts with the rules of the file comment). */
static void fill_pad(ibv_fluid *fl, int c, const double *u) {
  const ibv_grid *g = &fl->g;
  const int *cnt = fl->cnt[c], *pc = fl->pcnt[c];
  double *q = fl->pad[c];
  const size_t s1 = (size_t)pc[0], s2 = (size_t)pc[0] * pc[1];
#pragma omp for collapse(2) schedule(guided) nowait
  for (int k = 0; k < cnt[2]; k++)
    for (int j = 0; j < cnt[1]; j++)
      memcpy(q + 2 + s1 * (j + 2) + s2 * (k + 2), u + ibv_grid_index(g, c, 0, j, k), (size_t)cnt[0] * sizeof(double));
}

/* The ghost layers of component c's padded copy along axis a (the interior and the ghosts
 * of the axes before a must be in place). */
static void fill_ghosts(ibv_fluid *fl, int c, int a) {
  const ibv_grid *g = &fl->g;
  const int *cnt = fl->cnt[c], *pc = fl->pcnt[c];
  double *q = fl->pad[c];
  const size_t s1 = (size_t)pc[0], s2 = (size_t)pc[0] * pc[1];
  const size_t st[3] = {1, s1, s2};
  {
    const int n = cnt[a];
    const int kindper = g->periodic[a], normal = (a == c);
    /* loop over all padded points of the two other axes */
    const int b1 = a == 0 ? 1 : 0, b2 = a == 2 ? 1 : 2;
#pragma omp for collapse(2) schedule(guided) nowait
    for (int r2 = 0; r2 < pc[b2]; r2++)
      for (int r1 = 0; r1 < pc[b1]; r1++) {
        double *line = q + st[b1] * r1 + st[b2] * r2 + 2 * st[a]; /* stored index 0 */
        const int ghosts[4] = {-2, -1, n, n + 1};
        for (int m = 0; m < 4; m++) {
          int gi = ghosts[m], src;
          double sign = 1;
          if (kindper) {
            src = ((gi % n) + n) % n;
          } else if (normal) { /* n = cells + 1; wall faces at 0 and n-1 */
            int nc = n - 1;
            src = gi < 0 ? -gi : 2 * nc - gi;
          } else {
            src = gi < 0 ? -1 - gi : 2 * n - 1 - gi;
            sign = -1;
          }
          line[(ptrdiff_t)gi * (ptrdiff_t)st[a]] = sign * line[(ptrdiff_t)src * (ptrdiff_t)st[a]];
        }
      }
  }
}

/* U d/ds along stride s at padded index id: upwind-biased third order (both one-sided
 * differences formed, one chosen by value with no branch, so that the row loop below
 * vectorises; each lane does the scalar operations in the scalar order) or centred. */
static inline double advect_upwind(const double *q, ptrdiff_t id, ptrdiff_t s, double U) {
  double dp = 2 * q[id + s] + 3 * q[id] - 6 * q[id - s] + q[id - 2 * s];
  double dm = -q[id + 2 * s] + 6 * q[id + s] - 3 * q[id] - 2 * q[id - s];
  uint64_t bp, bm, up = -(uint64_t)(U > 0); /* all ones where U > 0 */
  memcpy(&bp, &dp, sizeof bp);
  memcpy(&bm, &dm, sizeof bm);
  bp = (bp & up) | (bm & ~up);
  double d;
  memcpy(&d, &bp, sizeof d);
  return U * (1.0 / 6) * d;
}
static inline double advect_centred(const double *q, ptrdiff_t id, ptrdiff_t s, double U) {
  return U * 0.5 * (q[id + s] - q[id - s]);
}

/* One row of N_c: n points from padded index id of q (component c), its own advection along
 * the strides s0 (axis c), s1, s2 (the two other axes); the transverse velocities are the
 * four-face averages of q1 from e1 (offsets d1c, d1a) and of q2 from e2. */
#define CONVECTION_ROW(name, advect, attr)                                                                          \
  attr static void name(int n, const double *q, ptrdiff_t id, ptrdiff_t s0, ptrdiff_t s1, ptrdiff_t s2, const double *q1, \
                   ptrdiff_t e1, ptrdiff_t d1c, ptrdiff_t d1a, const double *q2, ptrdiff_t e2, ptrdiff_t d2c,        \
                   ptrdiff_t d2a, double ih, double *out) {                                                          \
    _Pragma("omp simd") for (int i = 0; i < n; i++) {                                                                \
      const ptrdiff_t a = id + i, b = e1 + i, c = e2 + i;                                                            \
      double Uc = q[a];                                                                                              \
      double U1 = 0.25 * (q1[b] + q1[b - d1c] + q1[b + d1a] + q1[b - d1c + d1a]);                                    \
      double U2 = 0.25 * (q2[c] + q2[c - d2c] + q2[c + d2a] + q2[c - d2c + d2a]);                                    \
      out[i] = ih * (advect(q, a, s0, Uc) + advect(q, a, s1, U1) + advect(q, a, s2, U2));                            \
    }                                                                                                                \
  }
CONVECTION_ROW(convection_row_upwind, advect_upwind, )
CONVECTION_ROW(convection_row_centred, advect_centred, )
/* The same rows compiled for AVX2 (four lanes instead of SSE2's two; GCC's target attribute,
 * the rest of the library stays x86-64-v2), run where the CPU has it (ibv_fluid_set_simd).
 * No fused multiply-add (ISO C mode contracts nothing), so every lane does the scalar
 * operations in the scalar order: N is bitwise the SSE2 rows' (tests/test_fluid.c). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(IBV_NO_AVX2)
#define FLUID_AVX2 1
CONVECTION_ROW(convection_row_upwind_avx2, advect_upwind, __attribute__((target("avx2"))))
CONVECTION_ROW(convection_row_centred_avx2, advect_centred, __attribute__((target("avx2"))))
#else
#define FLUID_AVX2 0
#define convection_row_upwind_avx2  convection_row_upwind
#define convection_row_centred_avx2 convection_row_centred
#endif

int ibv_fluid_has_avx2(void) {
#if FLUID_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
  return 0;
#endif
}

int ibv_fluid_set_simd(ibv_fluid *fl, int avx2) {
  fl->avx2 = avx2 && ibv_fluid_has_avx2();
  return fl->avx2;
}
int ibv_fluid_simd(const ibv_fluid *fl) { return fl->avx2; }

/* N_c = (u . grad) u_c for all c, from the padded copies of u. */
static void convection_rows(ibv_fluid *fl, double *const N[3]);
static void convection(ibv_fluid *fl, double *const u[3], double *const N[3]) {
#pragma omp parallel num_threads(fl->nthreads) if (fl->nthreads > 1)
  {
    for (int c = 0; c < 3; c++) fill_pad(fl, c, u[c]);
#pragma omp barrier
    for (int a = 0; a < 3; a++) {
      for (int c = 0; c < 3; c++) fill_ghosts(fl, c, a);
#pragma omp barrier
    }
    convection_rows(fl, N);
  }
}

/* N_c = (u . grad) u_c for all c from the filled padded copies (inside a parallel region). */
static void convection_rows(ibv_fluid *fl, double *const N[3]) {
  const ibv_grid *g = &fl->g;
  const double ih = 1.0 / g->h;
  const int upwind = fl->par.convection == IBV_CONV_UPWIND3;
  typedef void row_fn(int, const double *, ptrdiff_t, ptrdiff_t, ptrdiff_t, ptrdiff_t, const double *, ptrdiff_t,
                      ptrdiff_t, ptrdiff_t, const double *, ptrdiff_t, ptrdiff_t, ptrdiff_t, double, double *);
  row_fn *row = fl->avx2 ? (upwind ? convection_row_upwind_avx2 : convection_row_centred_avx2)
                         : (upwind ? convection_row_upwind : convection_row_centred);
  ptrdiff_t sa[3][3]; /* strides of every component's padded array */
  for (int a = 0; a < 3; a++) {
    sa[a][0] = 1;
    sa[a][1] = fl->pcnt[a][0];
    sa[a][2] = (ptrdiff_t)fl->pcnt[a][0] * fl->pcnt[a][1];
  }
  for (int c = 0; c < 3; c++) {
    const int *cnt = fl->cnt[c];
    const double *q = fl->pad[c];
    const ptrdiff_t *sc = sa[c];
    const int a1 = (c + 1) % 3, a2 = (c + 2) % 3; /* the two other axes */
    const double *q1 = fl->pad[a1], *q2 = fl->pad[a2];
    const ptrdiff_t d1c = sa[a1][c], d1a = sa[a1][a1], d2c = sa[a2][c], d2a = sa[a2][a2];
    const int i0 = (c == 0 && !g->periodic[0]) ? 1 : 0, i1 = cnt[0] - i0;
#pragma omp for collapse(2) schedule(guided) nowait
    for (int k = 0; k < cnt[2]; k++)
      for (int j = 0; j < cnt[1]; j++) {
        double *Nrow = N[c] + ibv_grid_index(g, c, 0, j, k);
        if (wall_row(g, c, j, k)) {
          for (int i = 0; i < cnt[0]; i++) Nrow[i] = 0;
          continue;
        }
        const ptrdiff_t base = 2 + (j + 2) * sc[1] + (k + 2) * sc[2];
        const ptrdiff_t b1 = 2 + (j + 2) * sa[a1][1] + (k + 2) * sa[a1][2];
        const ptrdiff_t b2 = 2 + (j + 2) * sa[a2][1] + (k + 2) * sa[a2][2];
        if (i0) Nrow[0] = Nrow[cnt[0] - 1] = 0;
        row(i1 - i0, q, base + i0, sc[c], sc[a1], sc[a2], q1, b1 + i0, d1c, d1a, q2, b2 + i0, d2c, d2a, ih, Nrow + i0);
      }
  }
}

/* ---- one projection step ---------------------------------------------------------------- */

/* From fl->u = u^n, fl->p = p^{n-1/2}: u^{n+1}, p^{n+1/2}, with the explicit convection
 * wa * Na + wb * Nb (Na, Nb may be NULL). */
static int step_core(ibv_fluid *fl, double dt, double *const Na[3], double wa, double *const Nb[3], double wb,
                     const ibv_fluid_forcing *f, ibv_err *err) {
  const double rho = fl->par.rho, nu = fl->par.mu / rho;
  const int nt = fl->nthreads;
  double *rhs = fl->rhs;
  double t0 = ibv_wall(), t1;
  for (int c = 0; c < 3; c++) {
    double *u = fl->u[c];
#pragma omp parallel num_threads(nt) if (nt > 1)
    build_rhs(fl, c, dt, Na, wa, Nb, wb, f, rhs);
    if (fl->sforce) fl->sforce(fl->sforce_ctx, fl, c, dt, u, rhs); /* u = u^n_c until solved */
    int st = ibv_fastsolve_solve(fl->fs[c], 1.0, -0.5 * nu * dt, rhs, u, err);
    if (st) return st;
  }
  t1 = ibv_wall(), fl->times.viscous += t1 - t0, t0 = t1;
#pragma omp parallel num_threads(nt) if (nt > 1)
  divergence(fl, fl->u, fl->div);
  int st = ibv_fastsolve_solve(fl->fs[3], 0.0, dt / rho, fl->div, fl->phi, err);
  if (st) return st;
  const size_t nc = fl->size[3];
  const double half_mu = 0.5 * fl->par.mu;
  double *p = fl->p, *phi = fl->phi, *div = fl->div;
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    for (int c = 0; c < 3; c++) add_gradient(fl, c, -dt / rho, phi, fl->u[c]);
#pragma omp for schedule(static) nowait
    for (size_t id = 0; id < nc; id++) p[id] += phi[id] - half_mu * div[id];
  }
  t1 = ibv_wall(), fl->times.projection += t1 - t0;
  return IBV_OK;
}

int ibv_fluid_step(ibv_fluid *fl, double dt, const ibv_fluid_forcing *forcing, ibv_err *err) {
  if (!(dt > 0)) return ibv_fail(err, IBV_EINPUT, "fluid: dt = %g must be > 0", dt);
  int st;
  const int conv = fl->par.convection != IBV_CONV_NONE;
  if (!conv) {
    st = step_core(fl, dt, NULL, 0, NULL, 0, forcing, err);
  } else if (fl->have_old) {
    double t0 = ibv_wall();
    convection(fl, fl->u, fl->N);
    fl->times.convection += ibv_wall() - t0;
    /* AB2 on a variable step: N^{n+1/2} ~ (1 + r/2) N^n - (r/2) N^{n-1}, r = dt / dt_old */
    const double r = dt / fl->dt_old;
    st = step_core(fl, dt, fl->N, 1 + 0.5 * r, fl->Nold, -0.5 * r, forcing, err);
    for (int c = 0; c < 3; c++) {
      double *tmp = fl->N[c];
      fl->N[c] = fl->Nold[c];
      fl->Nold[c] = tmp;
    }
  } else {
    /* explicit midpoint start: predictor with N^0, corrector with N at the midpoint */
    double *u0[3] = {NULL, NULL, NULL};
    int ok = 1;
    for (int c = 0; c < 3; c++) ok = ok && (u0[c] = fftw_alloc_real(fl->size[c]));
    if (!ok) {
      for (int c = 0; c < 3; c++) fftw_free(u0[c]);
      return ibv_fail(err, IBV_ENOMEM, "fluid: out of memory for the first step");
    }
    for (int c = 0; c < 3; c++) memcpy(u0[c], fl->u[c], fl->size[c] * sizeof(double));
    convection(fl, fl->u, fl->N);
    st = step_core(fl, dt, fl->N, 1.0, NULL, 0, forcing, err); /* u~^1, p~^{1/2} */
    if (!st) {
      for (int c = 0; c < 3; c++)
        for (size_t id = 0; id < fl->size[c]; id++) fl->u[c][id] = 0.5 * (fl->u[c][id] + u0[c][id]);
      convection(fl, fl->u, fl->Nold); /* N^{1/2}, kept in Nold for now */
      for (int c = 0; c < 3; c++) memcpy(fl->u[c], u0[c], fl->size[c] * sizeof(double));
      st = step_core(fl, dt, fl->Nold, 1.0, NULL, 0, forcing, err);
      for (int c = 0; c < 3; c++) { /* N^0 becomes N^{n-1} for the next step */
        double *tmp = fl->N[c];
        fl->N[c] = fl->Nold[c];
        fl->Nold[c] = tmp;
      }
      fl->have_old = 1;
    }
    for (int c = 0; c < 3; c++) fftw_free(u0[c]);
  }
  if (st) return st;
  fl->times.steps++;
  fl->t += dt;
  fl->dt_old = dt;
  for (int c = 0; c < 3; c++) { /* a cheap finiteness check on one interior value per component */
    const ibv_grid *g = &fl->g;
    size_t mid = ibv_grid_index(g, c, ibv_grid_count(g, c, 0) / 2, ibv_grid_count(g, c, 1) / 2, ibv_grid_count(g, c, 2) / 2);
    if (!isfinite(fl->u[c][mid])) return ibv_fail(err, IBV_EBLOWUP, "fluid: velocity not finite at t = %g", fl->t);
  }
  return IBV_OK;
}

int ibv_fluid_project(ibv_fluid *fl, ibv_err *err) {
#pragma omp parallel num_threads(fl->nthreads) if (fl->nthreads > 1)
  divergence(fl, fl->u, fl->div);
  int st = ibv_fastsolve_solve(fl->fs[3], 0.0, 1.0, fl->div, fl->phi, err);
  if (st) return st;
#pragma omp parallel num_threads(fl->nthreads) if (fl->nthreads > 1)
  for (int c = 0; c < 3; c++) add_gradient(fl, c, -1.0, fl->phi, fl->u[c]);
  return IBV_OK;
}

int ibv_fluid_init_pressure(ibv_fluid *fl, const ibv_fluid_forcing *forcing, ibv_err *err) {
  const ibv_grid *g = &fl->g;
  const int conv = fl->par.convection != IBV_CONV_NONE;
  if (conv) convection(fl, fl->u, fl->N);
  memset(fl->div, 0, fl->size[3] * sizeof(double));
  const double ih = 1.0 / g->h;
  for (int c = 0; c < 3; c++) {
    double *r = fl->rhs;
    ibv_fastsolve_apply(g, c, 0.0, fl->par.mu, fl->u[c], r, fl->nthreads);
    /* forcing (the body and face forces; the state force needs a dt and is left out) */
    const int *cnt = fl->cnt[c];
    const int wall_c = !g->periodic[c], nc = g->n[c];
    for (int k = 0; k < cnt[2]; k++)
      for (int j = 0; j < cnt[1]; j++)
        for (int i = 0; i < cnt[0]; i++) {
          int ic = c == 0 ? i : c == 1 ? j : k;
          size_t id = ibv_grid_index(g, c, i, j, k);
          if (wall_c && (ic == 0 || ic == nc)) {
            r[id] = 0;
            continue;
          }
          if (forcing) r[id] += forcing->body[c] + (forcing->face[c] ? forcing->face[c][id] : 0);
          if (conv) r[id] -= fl->par.rho * fl->N[c][id];
        }
    /* div += D_c r */
    for (int k = 0; k < g->n[2]; k++)
      for (int j = 0; j < g->n[1]; j++)
        for (int i = 0; i < g->n[0]; i++) {
          int ii[3] = {i, j, k};
          ii[c] += 1;
          if (g->periodic[c] && ii[c] == g->n[c]) ii[c] = 0;
          fl->div[ibv_grid_index(g, IBV_CELL, i, j, k)] +=
              (r[ibv_grid_index(g, c, ii[0], ii[1], ii[2])] - r[ibv_grid_index(g, c, i, j, k)]) * ih;
        }
  }
  return ibv_fastsolve_solve(fl->fs[3], 0.0, 1.0, fl->div, fl->p, err);
}

double ibv_fluid_max_divergence(const ibv_fluid *fl) {
  const ibv_grid *g = &fl->g;
  const double ih = 1.0 / g->h;
  double m = 0;
  for (int k = 0; k < g->n[2]; k++)
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++) {
        double d = 0;
        for (int c = 0; c < 3; c++) {
          int ii[3] = {i, j, k};
          double lo = fl->u[c][ibv_grid_index(g, c, i, j, k)];
          ii[c] += 1;
          if (g->periodic[c] && ii[c] == g->n[c]) ii[c] = 0;
          d += fl->u[c][ibv_grid_index(g, c, ii[0], ii[1], ii[2])] - lo;
        }
        m = fmax(m, fabs(d) * ih);
      }
  return m;
}

double ibv_fluid_kinetic_energy(const ibv_fluid *fl) {
  double e = 0;
  for (int c = 0; c < 3; c++)
    for (size_t id = 0; id < fl->size[c]; id++) e += fl->u[c][id] * fl->u[c][id];
  const double h = fl->g.h;
  return 0.5 * fl->par.rho * e * h * h * h;
}

double ibv_fluid_disk_flux(const ibv_fluid *fl, const double centre[3], double radius) {
  const ibv_grid *g = &fl->g;
  const double h = g->h;
  double kf = (centre[2] - g->lo[2]) / h;
  int nz = fl->cnt[2][2];
  int k0 = (int)floor(kf);
  if (k0 < 0) k0 = 0;
  if (k0 >= g->n[2]) k0 = g->n[2] - 1;
  double th = kf - k0;
  int k1 = k0 + 1;
  if (k1 >= nz) k1 = g->periodic[2] ? 0 : nz - 1;
  double q = 0;
  for (int j = 0; j < g->n[1]; j++)
    for (int i = 0; i < g->n[0]; i++) {
      double x0 = g->lo[0] + i * h - centre[0], y0 = g->lo[1] + j * h - centre[1];
      if (x0 > radius || y0 > radius || x0 + h < -radius || y0 + h < -radius) continue;
      double a = rect_disk_area(x0, x0 + h, y0, y0 + h, radius);
      if (a == 0) continue;
      q += a * ((1 - th) * fl->u[2][ibv_grid_index(g, 2, i, j, k0)] + th * fl->u[2][ibv_grid_index(g, 2, i, j, k1)]);
    }
  return q;
}
