/* fastsolve.c -- x = (alpha I + beta L)^{-1} b by FFTW r2r transforms (see fastsolve.h).
 *
 * Layout. The packed field (the interior faces only, for a velocity component on its own
 * wall axis) lives in a work array of m2 planes of m1 rows; a row holds the m0 points along
 * x and is padded to R doubles (R a multiple of 8, 64 bytes), a plane to P = R m1, so that
 * every row and every plane starts with the alignment of the array itself and one FFTW plan
 * serves them all through fftw_execute_r2r (FFTW's new-array interface). The padding holds
 * 0 for ever in a solve: no pass of it writes anything else there (the benchmarks'
 * reference transforms, ibv_fastsolve_transforms_only with opts.reference, run FFTW's 3-D
 * plans over the unpadded layout and do write it; a later solve is unaffected: the padding
 * is transformed on its own and never copied out).
 *
 * One solve is one OpenMP parallel region of three passes, each a loop over independent
 * pieces handed out one at a time (schedule dynamic: a thread that the machine's other
 * load delays takes fewer pieces instead of holding the others at the barrier):
 *   1. plane by plane (k): copy b in, 2-D transform along x and y;
 *   2. row by row (j): 1-D transform along z of the row's R columns, the division
 *      mode by mode by norm * (alpha + beta lambda), the inverse 1-D transform back
 *      -- a row's columns (R m2 doubles) stay in cache through all three;
 *   3. plane by plane: inverse 2-D transform, copy out to x (and the wall zeros).
 * Each piece is transformed by the same single-threaded plan whatever thread takes it, so
 * x does not depend on the thread count, bit for bit. The separable passes add in another
 * order than a 3-D FFTW plan: x changes in the last bits (about 1e-16 relative) against
 * the 3-D plans of the first version.
 *
 * FFTW's row-major plans take the axes in the order (z, y, x) so that x, the fastest index
 * of grid.h, is FFTW's last dimension. */
#include "fluid/fastsolve.h"

#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fluid/stencil.h"

struct ibv_fastsolve {
  ibv_grid g;
  int c;                    /* component */
  int kind[3];              /* IBV_AX_* of stencil.h per axis */
  int m[3];                 /* packed (transformed) length per axis */
  int off[3];               /* first stored index that is packed (1 for DIR_FACE, else 0) */
  size_t R, P;              /* padded row and plane strides of work (doubles) */
  double norm;              /* product of the per-axis transform norms */
  double *eig[3];           /* per-axis eigenvalues of the 1-D second difference, 1/cm^2 */
  double *work;             /* P * m2 doubles */
  int singular;             /* constant null vector when alpha = 0 */
  int nthreads;             /* threads of a solve (1 on small grids) */
  int maxthreads;           /* opts.threads, or 1 on small grids */
  fftw_plan fplane, bplane; /* 2-D (y, x) transform of one plane */
  fftw_plan fcol, bcol;     /* 1-D z transform of the R columns of one row */
  fftw_plan fref, bref;     /* NULL, or the 3-D reference plans (opts->reference) */
};

void ibv_fastsolve_opts_default(ibv_fastsolve_opts *o) {
  o->threads = 2;
  o->estimate = 0;
  o->wisdom_path = NULL;
  o->reference = 0;
}

int ibv_fastsolve_singular(const ibv_grid *g, int c) {
  for (int a = 0; a < 3; a++) {
    int k = ibv_axis_kind(g, c, a);
    if (k == IBV_AX_DIR_CELL || k == IBV_AX_DIR_FACE) return 0;
  }
  return 1;
}

void ibv_fastsolve_free(ibv_fastsolve *fs) {
  if (!fs) return;
  fftw_plan pl[6] = {fs->fplane, fs->bplane, fs->fcol, fs->bcol, fs->fref, fs->bref};
  for (int q = 0; q < 6; q++)
    if (pl[q]) fftw_destroy_plan(pl[q]);
  fftw_free(fs->work);
  for (int a = 0; a < 3; a++) free(fs->eig[a]);
  free(fs);
}

/* FFTW wisdom to path, through a temporary file in the same folder and a rename, so that a
 * reader (another run starting at the same time) sees the old file or the new, never half. */
static int export_wisdom(const char *path) {
  char tmp[4096];
  if (snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid()) >= (int)sizeof tmp) return 0;
  FILE *f = fopen(tmp, "w");
  if (!f) return 0;
  fftw_export_wisdom_to_file(f);
  int ok = !ferror(f);
  ok = (fclose(f) == 0) && ok;
  if (ok) ok = rename(tmp, path) == 0;
  if (!ok) remove(tmp);
  return ok;
}

int ibv_fastsolve_create(ibv_fastsolve **out, const ibv_grid *g, int c, const ibv_fastsolve_opts *opts, ibv_err *err) {
  *out = NULL;
  if (c < 0 || c > IBV_CELL) return ibv_fail(err, IBV_EINPUT, "fastsolve: component %d is not 0, 1, 2 or IBV_CELL", c);
  ibv_fastsolve_opts def;
  if (!opts) {
    ibv_fastsolve_opts_default(&def);
    opts = &def;
  }
  if (opts->threads < 1) return ibv_fail(err, IBV_EINPUT, "fastsolve: threads = %d must be >= 1", opts->threads);
  ibv_fastsolve *fs = calloc(1, sizeof *fs);
  if (!fs) return ibv_fail(err, IBV_ENOMEM, "fastsolve: out of memory");
  fs->g = *g;
  fs->c = c;
  fs->norm = 1;
  fftw_r2r_kind fk[3], bk[3];
  size_t total = 1;
  for (int a = 0; a < 3; a++) {
    int n = g->n[a];
    int kind = ibv_axis_kind(g, c, a);
    fs->kind[a] = kind;
    fs->m[a] = kind == IBV_AX_DIR_FACE ? n - 1 : n;
    fs->off[a] = kind == IBV_AX_DIR_FACE ? 1 : 0;
    fs->norm *= kind == IBV_AX_PERIODIC ? n : 2.0 * n;
    total *= (size_t)fs->m[a];
    fs->eig[a] = malloc((size_t)fs->m[a] * sizeof(double) + 1);
    if (!fs->eig[a]) {
      ibv_fastsolve_free(fs);
      return ibv_fail(err, IBV_ENOMEM, "fastsolve: out of memory");
    }
    for (int k = 0; k < fs->m[a]; k++) {
      double theta;
      switch (kind) {
        case IBV_AX_PERIODIC: theta = 2 * IBV_PI * (k <= n / 2 ? k : n - k) / n; break;
        case IBV_AX_NEU: theta = IBV_PI * k / n; break;
        default: theta = IBV_PI * (k + 1) / n; break; /* DIR_CELL, DIR_FACE */
      }
      double s = sin(0.5 * theta);
      fs->eig[a][k] = -4 * s * s / (g->h * g->h);
    }
    switch (kind) {
      case IBV_AX_PERIODIC:
        fk[a] = FFTW_R2HC;
        bk[a] = FFTW_HC2R;
        break;
      case IBV_AX_NEU:
        fk[a] = FFTW_REDFT10;
        bk[a] = FFTW_REDFT01;
        break;
      case IBV_AX_DIR_CELL:
        fk[a] = FFTW_RODFT10;
        bk[a] = FFTW_RODFT01;
        break;
      default:
        fk[a] = FFTW_RODFT00;
        bk[a] = FFTW_RODFT00;
        break;
    }
  }
  if (total == 0) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_EINPUT, "fastsolve: component %d has no unknowns on a %dx%dx%d grid", c, g->n[0], g->n[1],
                    g->n[2]);
  }
  fs->singular = ibv_fastsolve_singular(g, c);
  fs->nthreads = fs->maxthreads = total >= IBV_FLUID_OMP_MIN_POINTS ? opts->threads : 1;
  fs->R = ((size_t)fs->m[0] + 7) / 8 * 8;
  fs->P = fs->R * (size_t)fs->m[1];
  const size_t wsize = fs->P * (size_t)fs->m[2];
  fs->work = fftw_alloc_real(wsize);
  if (!fs->work) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_ENOMEM, "fastsolve: out of memory for a %zu-point work array", wsize);
  }
  if (!fftw_init_threads()) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_ESOLVE, "fastsolve: fftw_init_threads failed");
  }
  if (opts->wisdom_path) fftw_import_wisdom_from_filename(opts->wisdom_path); /* absent: fine */
  const unsigned flags = opts->estimate ? FFTW_ESTIMATE : FFTW_MEASURE;
  /* FFTW_MEASURE overwrites the array while planning: plan before any data is there, then
   * clear it (the padding must hold 0). */
  fftw_plan_with_nthreads(1); /* the planner's thread count is process-wide: say it each time */
  const int n2d[2] = {fs->m[1], fs->m[0]}, emb[2] = {fs->m[1], (int)fs->R};
  const int nz = fs->m[2], P = (int)fs->P, R = (int)fs->R;
  const fftw_r2r_kind f2[2] = {fk[1], fk[0]}, b2[2] = {bk[1], bk[0]};
  double *w = fs->work;
  fs->fplane = fftw_plan_many_r2r(2, n2d, 1, w, emb, 1, P, w, emb, 1, P, f2, flags);
  fs->bplane = fftw_plan_many_r2r(2, n2d, 1, w, emb, 1, P, w, emb, 1, P, b2, flags);
  fs->fcol = fftw_plan_many_r2r(1, &nz, R, w, NULL, P, 1, w, NULL, P, 1, &fk[2], flags);
  fs->bcol = fftw_plan_many_r2r(1, &nz, R, w, NULL, P, 1, w, NULL, P, 1, &bk[2], flags);
  int ok = fs->fplane && fs->bplane && fs->fcol && fs->bcol;
  if (ok && opts->reference) { /* the 3-D plans on the packed m0 m1 m2 layout, FFTW's threads */
    fftw_plan_with_nthreads(fs->nthreads);
    fs->fref = fftw_plan_r2r_3d(fs->m[2], fs->m[1], fs->m[0], w, w, fk[2], fk[1], fk[0], flags);
    fs->bref = fftw_plan_r2r_3d(fs->m[2], fs->m[1], fs->m[0], w, w, bk[2], bk[1], bk[0], flags);
    fftw_plan_with_nthreads(1);
    ok = fs->fref && fs->bref;
  }
  if (!ok) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_ESOLVE, "fastsolve: FFTW could not plan a %dx%dx%d transform", fs->m[0], fs->m[1],
                    fs->m[2]);
  }
  memset(w, 0, wsize * sizeof *w);
  if (opts->wisdom_path && !export_wisdom(opts->wisdom_path)) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_EIO, "fastsolve: cannot write FFTW wisdom to %s", opts->wisdom_path);
  }
  *out = fs;
  return IBV_OK;
}

void ibv_fastsolve_set_threads(ibv_fastsolve *fs, int threads) {
  fs->nthreads = threads < 1 ? 1 : threads > fs->maxthreads ? fs->maxthreads : threads;
}

int ibv_fastsolve_solve(ibv_fastsolve *fs, double alpha, double beta, const double *b, double *x, ibv_err *err) {
  const ibv_grid *g = &fs->g;
  const int c = fs->c, m0 = fs->m[0], m1 = fs->m[1], m2 = fs->m[2];
  const int o0 = fs->off[0], o1 = fs->off[1], o2 = fs->off[2];
  const size_t R = fs->R, P = fs->P;
  double *w = fs->work;
  const double *e0 = fs->eig[0], *e1 = fs->eig[1], *e2 = fs->eig[2];
  const double inv_norm = 1.0 / fs->norm;
  const int drop_mean = fs->singular && alpha == 0;
  /* DIR_FACE walls (only the component's own axis can be one) are not in the packed array:
   * pass 3 writes 0 there. */
  const int face_wall = c < 3 && fs->kind[c] == IBV_AX_DIR_FACE;
  const int cnt0 = ibv_grid_count(g, c, 0), cnt1 = ibv_grid_count(g, c, 1);
  const size_t s1 = (size_t)cnt0, s2 = (size_t)cnt0 * (size_t)cnt1;
  int bad = 0;
#pragma omp parallel num_threads(fs->nthreads) if (fs->nthreads > 1)
  {
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < m2; k++) {
      double *pl = w + P * (size_t)k;
      for (int j = 0; j < m1; j++) memcpy(pl + R * j, b + ibv_grid_index(g, c, o0, j + o1, k + o2), m0 * sizeof *w);
      fftw_execute_r2r(fs->fplane, pl, pl);
    }
#pragma omp for schedule(dynamic, 1) reduction(| : bad)
    for (int j = 0; j < m1; j++) {
      double *row = w + R * (size_t)j;
      fftw_execute_r2r(fs->fcol, row, row);
      for (int k = 0; k < m2; k++) {
        double *r = row + P * (size_t)k;
        const double ejk = e1[j] + e2[k];
        int zero = 0; /* a mode of the operator is 0: r there is 0 (the mean) or the solve fails */
#pragma omp simd reduction(| : zero)
        for (int i = 0; i < m0; i++) {
          double d = alpha + beta * (e0[i] + ejk);
          zero |= d == 0;
          r[i] *= inv_norm / d;
        }
        if (zero)
          for (int i = 0; i < m0; i++)
            if (alpha + beta * (e0[i] + ejk) == 0) {
              if (!(drop_mean && i == 0 && j == 0 && k == 0)) bad = 1;
              r[i] = 0;
            }
      }
      fftw_execute_r2r(fs->bcol, row, row);
    }
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < m2; k++) {
      double *pl = w + P * (size_t)k;
      fftw_execute_r2r(fs->bplane, pl, pl);
      for (int j = 0; j < m1; j++) {
        double *dst = x + ibv_grid_index(g, c, o0, j + o1, k + o2);
        memcpy(dst, pl + R * j, m0 * sizeof *w);
        if (face_wall && c == 0) dst[-1] = dst[m0] = 0;
      }
      if (face_wall && c == 1) {
        double *lo = x + s2 * (size_t)k, *hi = lo + s1 * (size_t)(cnt1 - 1);
        memset(lo, 0, s1 * sizeof *x);
        memset(hi, 0, s1 * sizeof *x);
      }
      if (face_wall && c == 2 && k == 0) memset(x, 0, s2 * sizeof *x);
      if (face_wall && c == 2 && k == m2 - 1) memset(x + s2 * (size_t)(m2 + 1), 0, s2 * sizeof *x);
    }
  }
  if (bad) return ibv_fail(err, IBV_ESOLVE, "fastsolve: alpha = %g, beta = %g make the operator singular", alpha, beta);
  return IBV_OK;
}

void ibv_fastsolve_transforms_only(ibv_fastsolve *fs) {
  if (fs->fref) {
    fftw_execute(fs->fref);
    fftw_execute(fs->bref);
    return;
  }
  const int m1 = fs->m[1], m2 = fs->m[2];
  double *w = fs->work;
#pragma omp parallel num_threads(fs->nthreads) if (fs->nthreads > 1)
  {
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < m2; k++) fftw_execute_r2r(fs->fplane, w + fs->P * k, w + fs->P * k);
#pragma omp for schedule(dynamic, 1)
    for (int j = 0; j < m1; j++) {
      fftw_execute_r2r(fs->fcol, w + fs->R * j, w + fs->R * j);
      fftw_execute_r2r(fs->bcol, w + fs->R * j, w + fs->R * j);
    }
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < m2; k++) fftw_execute_r2r(fs->bplane, w + fs->P * k, w + fs->P * k);
  }
}
/* The 7-point Laplacian with the per-axis rules of fastsolve.h, row by row (stencil.h); the
 * wall faces of a velocity component on its own wall axis must hold 0 (grid.h). */
void ibv_fastsolve_apply(const ibv_grid *g, int c, double alpha, double beta, const double *x, double *y, int threads) {
  if (threads < 1) threads = 1;
  int kind[3], cnt[3];
  for (int a = 0; a < 3; a++) {
    kind[a] = ibv_axis_kind(g, c, a);
    cnt[a] = ibv_grid_count(g, c, a);
  }
  const ptrdiff_t s1 = cnt[0], s2 = (ptrdiff_t)cnt[0] * cnt[1];
  const double bh2 = beta / (g->h * g->h);
  const int nthreads = ibv_grid_size(g, c) >= IBV_FLUID_OMP_MIN_POINTS ? threads : 1;
#pragma omp parallel for collapse(2) num_threads(nthreads)
  for (int k = 0; k < cnt[2]; k++)
    for (int j = 0; j < cnt[1]; j++) {
      const double *row = x + s1 * j + s2 * k;
      double *out = y + s1 * j + s2 * k;
      ibv_nbr ny, nz;
      if (!ibv_nbr_rows(kind[1], j, cnt[1], row, s1, &ny) || !ibv_nbr_rows(kind[2], k, cnt[2], row, s2, &nz)) {
        for (int i = 0; i < cnt[0]; i++) out[i] = 0;
        continue;
      }
      ibv_lap_row(kind[0], cnt[0], row, &ny, &nz, alpha, bh2, out);
    }
}

char *ibv_fastsolve_wisdom_export(void) {
  char *w = fftw_export_wisdom_to_string(); /* fftw's allocator: copy into malloc's */
  if (!w) return NULL;
  size_t n = strlen(w) + 1;
  char *out = malloc(n);
  if (out) memcpy(out, w, n);
  fftw_free(w);
  return out;
}

int ibv_fastsolve_wisdom_import(const char *wisdom, ibv_err *err) {
  /* the threaded planner must be registered first: wisdom may name its solvers */
  if (!fftw_init_threads()) return ibv_fail(err, IBV_ESOLVE, "fastsolve: fftw_init_threads failed");
  if (!wisdom || !fftw_import_wisdom_from_string(wisdom))
    return ibv_fail(err, IBV_EINPUT, "fastsolve: FFTW cannot read the stored wisdom");
  return IBV_OK;
}
