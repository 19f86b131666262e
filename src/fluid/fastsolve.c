/* fastsolve.c -- x = (alpha I + beta L)^{-1} b by FFTW r2r transforms (see fastsolve.h).
 *
 * The field is copied into a packed work array (the interior faces only, for a velocity
 * component on its own wall axis), transformed in place by one 3-D r2r plan, divided
 * mode by mode by alpha + beta * lambda_k / (product of the transform norms), transformed
 * back by the inverse plan and copied out. FFTW's row-major 3-D plans take the axes in the
 * order (z, y, x) so that x, the fastest index of grid.h, is FFTW's last dimension. */
#include "fluid/fastsolve.h"
#include "fluid/stencil.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct ibv_fastsolve {
  ibv_grid g;
  int c;          /* component */
  int kind[3];    /* IBV_AX_* of stencil.h per axis */
  int m[3];       /* packed (transformed) length per axis */
  int off[3];     /* first stored index that is packed (1 for DIR_FACE, else 0) */
  double norm;    /* product of the per-axis transform norms */
  double *eig[3]; /* per-axis eigenvalues of the 1-D second difference, 1/cm^2 */
  double *work;   /* packed array, m0*m1*m2 */
  int singular;   /* constant null vector when alpha = 0 */
  int nthreads;   /* threads of the loops and of FFTW (1 on small grids) */
  fftw_plan forward, backward;
};

void ibv_fastsolve_opts_default(ibv_fastsolve_opts *o) {
  o->threads = 2;
  o->estimate = 0;
  o->wisdom_path = NULL;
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
  if (fs->forward) fftw_destroy_plan(fs->forward);
  if (fs->backward) fftw_destroy_plan(fs->backward);
  fftw_free(fs->work);
  for (int a = 0; a < 3; a++) free(fs->eig[a]);
  free(fs);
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
    fs->eig[a] = malloc((size_t)fs->m[a] * sizeof(double));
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
  fs->singular = ibv_fastsolve_singular(g, c);
  fs->nthreads = total >= IBV_FLUID_OMP_MIN_POINTS ? opts->threads : 1;
  fs->work = fftw_alloc_real(total);
  if (!fs->work) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_ENOMEM, "fastsolve: out of memory for a %zu-point work array", total);
  }
  if (!fftw_init_threads()) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_ESOLVE, "fastsolve: fftw_init_threads failed");
  }
  fftw_plan_with_nthreads(fs->nthreads);
  if (opts->wisdom_path) fftw_import_wisdom_from_filename(opts->wisdom_path); /* absent: fine */
  unsigned flags = opts->estimate ? FFTW_ESTIMATE : FFTW_MEASURE;
  /* FFTW_MEASURE overwrites the array while planning: plan before any data is there. */
  fs->forward = fftw_plan_r2r_3d(fs->m[2], fs->m[1], fs->m[0], fs->work, fs->work, fk[2], fk[1], fk[0], flags);
  fs->backward = fftw_plan_r2r_3d(fs->m[2], fs->m[1], fs->m[0], fs->work, fs->work, bk[2], bk[1], bk[0], flags);
  if (!fs->forward || !fs->backward) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_ESOLVE, "fastsolve: FFTW could not plan a %dx%dx%d transform", fs->m[0], fs->m[1],
                    fs->m[2]);
  }
  if (opts->wisdom_path && !fftw_export_wisdom_to_filename(opts->wisdom_path)) {
    ibv_fastsolve_free(fs);
    return ibv_fail(err, IBV_EIO, "fastsolve: cannot write FFTW wisdom to %s", opts->wisdom_path);
  }
  *out = fs;
  return IBV_OK;
}

int ibv_fastsolve_solve(ibv_fastsolve *fs, double alpha, double beta, const double *b, double *x, ibv_err *err) {
  const ibv_grid *g = &fs->g;
  const int c = fs->c, m0 = fs->m[0], m1 = fs->m[1], m2 = fs->m[2];
  const int o0 = fs->off[0], o1 = fs->off[1], o2 = fs->off[2];
  double *w = fs->work;
#pragma omp parallel for collapse(2) num_threads(fs->nthreads)
  for (int k = 0; k < m2; k++)
    for (int j = 0; j < m1; j++) {
      const double *src = b + ibv_grid_index(g, c, o0, j + o1, k + o2);
      double *dst = w + (size_t)m0 * ((size_t)j + (size_t)m1 * k);
      for (int i = 0; i < m0; i++) dst[i] = src[i];
    }
  fftw_execute(fs->forward);
  const double *e0 = fs->eig[0], *e1 = fs->eig[1], *e2 = fs->eig[2];
  const double inv_norm = 1.0 / fs->norm;
  const int drop_mean = fs->singular && alpha == 0;
  int bad = 0;
#pragma omp parallel for collapse(2) reduction(| : bad) num_threads(fs->nthreads)
  for (int k = 0; k < m2; k++)
    for (int j = 0; j < m1; j++) {
      double *row = w + (size_t)m0 * ((size_t)j + (size_t)m1 * k);
      double ejk = e1[j] + e2[k];
      for (int i = 0; i < m0; i++) {
        double d = alpha + beta * (e0[i] + ejk);
        if (drop_mean && i == 0 && j == 0 && k == 0) {
          row[i] = 0;
        } else if (d == 0) {
          bad = 1;
          row[i] = 0;
        } else {
          row[i] *= inv_norm / d;
        }
      }
    }
  if (bad) return ibv_fail(err, IBV_ESOLVE, "fastsolve: alpha = %g, beta = %g make the operator singular", alpha, beta);
  fftw_execute(fs->backward);
  /* The walls of a DIR_FACE axis (only the component's own axis can be one) are not in the
   * packed array: zero them in x. */
  if (c < 3 && fs->kind[c] == IBV_AX_DIR_FACE) {
    const int cnt0 = ibv_grid_count(g, c, 0), cnt1 = ibv_grid_count(g, c, 1), cnt2 = ibv_grid_count(g, c, 2),
              n = g->n[c];
    for (int k = 0; k < cnt2; k++)
      for (int j = 0; j < cnt1; j++) {
        double *row = x + ibv_grid_index(g, c, 0, j, k);
        if (c == 0) {
          row[0] = row[n] = 0;
        } else if ((c == 1 && (j == 0 || j == n)) || (c == 2 && (k == 0 || k == n))) {
          for (int i = 0; i < cnt0; i++) row[i] = 0;
        }
      }
  }
#pragma omp parallel for collapse(2) num_threads(fs->nthreads)
  for (int k = 0; k < m2; k++)
    for (int j = 0; j < m1; j++) {
      double *dst = x + ibv_grid_index(g, c, o0, j + o1, k + o2);
      const double *src = w + (size_t)m0 * ((size_t)j + (size_t)m1 * k);
      for (int i = 0; i < m0; i++) dst[i] = src[i];
    }
  return IBV_OK;
}

void ibv_fastsolve_transforms_only(ibv_fastsolve *fs) {
  fftw_execute(fs->forward);
  fftw_execute(fs->backward);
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
