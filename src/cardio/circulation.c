/* circulation.c -- Windkessel and ventricular pressure of circulation.h. */
#include "cardio/circulation.h"

#include <errno.h>
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int ibv_load_from_name(const char *name, ibv_load *load, ibv_err *err) {
  if (!strcmp(name, "normal"))
    *load = IBV_LOAD_NORMAL;
  else if (!strcmp(name, "hypotensive"))
    *load = IBV_LOAD_HYPO;
  else if (!strcmp(name, "hypertensive"))
    *load = IBV_LOAD_HYPER;
  else
    return ibv_fail(err, IBV_EINPUT, "load '%s': expected normal, hypotensive or hypertensive", name);
  return IBV_OK;
}

void ibv_rcr_preset(ibv_rcr *w, ibv_load load) {
  /* model.md §S7; verify/data/rcr_windkessel_parameters.txt */
  switch (load) {
    case IBV_LOAD_HYPO: *w = (ibv_rcr){38.4058199679, 591.050605999, 0.00363942043993, 60.0, 60.0}; break;
    case IBV_LOAD_HYPER: *w = (ibv_rcr){153.623279872, 2364.202424, 0.000909855109983, 240.0, 240.0}; break;
    case IBV_LOAD_NORMAL:
    default: *w = (ibv_rcr){76.8116399358, 1182.101212, 0.00181971021997, 120.0, 120.0}; break;
  }
  w->P_wk *= IBV_MMHG;
  w->P_ao *= IBV_MMHG;
}

void ibv_rcr_step(ibv_rcr *w, double Q, double dt) {
  w->P_wk = ((w->C / dt) * w->P_wk + Q) / (w->C / dt + 1.0 / w->R_d);
  w->P_ao = w->P_wk + w->R_p * Q;
}

void ibv_fourier_free(ibv_fourier *f) {
  free(f->a);
  free(f->b);
  memset(f, 0, sizeof *f);
}

static int fourier_alloc(ibv_fourier *f, int n_terms, double period, ibv_err *err) {
  memset(f, 0, sizeof *f);
  f->n_terms = n_terms;
  f->period = period;
  f->a = calloc((size_t)n_terms, sizeof(double));
  f->b = calloc((size_t)n_terms, sizeof(double));
  if (!f->a || !f->b) {
    ibv_fourier_free(f);
    return ibv_fail(err, IBV_ENOMEM, "fourier: out of memory for %d terms", n_terms);
  }
  return IBV_OK;
}

double ibv_fourier_eval(const ibv_fourier *f, double t, int n_use) {
  if (n_use > f->n_terms) n_use = f->n_terms;
  double p = f->a0, w = 2 * IBV_PI * t / f->period;
  for (int n = 1; n <= n_use; n++) p += f->a[n - 1] * cos(n * w) + f->b[n - 1] * sin(n * w);
  return p;
}

int ibv_fourier_lv_pressure(ibv_fourier *f, ibv_load load, int n_terms, int shift_samples, ibv_err *err) {
  /* Yellin-based control points (t s, p mmHg), period 0.8 s; the two systolic
     peaks (0.58 s, 0.75 s) carry the load */
  static const double tc[] = {0, 0.02, 0.06, 0.40, 0.53, 0.58, 0.75, 0.8};
  double pc[] = {0, -4, 2, 6, 14, 120, 130, 8};
  double scale = load == IBV_LOAD_HYPO ? 0.5 : load == IBV_LOAD_HYPER ? 2.0 : 1.0;
  pc[5] *= scale;
  pc[6] *= scale;
  const double T = 0.8, dt = 5e-6, radius = 0.05;
  const int M = 160000; /* samples in one period */
  if (n_terms < 1 || n_terms >= M / 2)
    return ibv_fail(err, IBV_EINPUT, "fourier: n_terms = %d out of range 1..%d", n_terms, M / 2 - 1);
  double *y = fftw_alloc_real((size_t)M), *k = fftw_alloc_real((size_t)M);
  fftw_complex *Y = fftw_alloc_complex((size_t)M / 2 + 1), *Kf = fftw_alloc_complex((size_t)M / 2 + 1);
  if (!y || !k || !Y || !Kf) {
    fftw_free(y);
    fftw_free(k);
    fftw_free(Y);
    fftw_free(Kf);
    return ibv_fail(err, IBV_ENOMEM, "fourier: out of memory");
  }
  /* 1. piecewise-linear samples */
  int seg = 0;
  for (int i = 0; i < M; i++) {
    double t = i * dt;
    while (seg < 6 && t > tc[seg + 1]) seg++;
    double s = (t - tc[seg]) / (tc[seg + 1] - tc[seg]);
    y[i] = (1 - s) * pc[seg] + s * pc[seg + 1];
  }
  /* 2. the periodic bump, sampled on the same grid, times dt (a quadrature) */
  double w = 2 * radius / IBV_PI;
  for (int i = 0; i < M; i++) {
    int m = i <= M / 2 ? i : i - M; /* signed offset */
    double x = m * dt;
    k[i] = fabs(x) <= radius ? dt * (2 / (IBV_PI * w)) * pow(cos(x / w), 2) : 0;
  }
  fftw_plan py = fftw_plan_dft_r2c_1d(M, y, Y, FFTW_ESTIMATE);
  fftw_plan pk = fftw_plan_dft_r2c_1d(M, k, Kf, FFTW_ESTIMATE);
  fftw_execute(py);
  fftw_execute(pk);
  int rc = fourier_alloc(f, n_terms, T, err);
  if (rc == IBV_OK) {
    /* 3. convolution = product of transforms; a delay of s samples multiplies
       mode n by exp(-2 pi i n s / M); rectangle-rule coefficients:
       a_n - i b_n = (2/M) sum_i y_i exp(-2 pi i n i/M) */
    f->a0 = Y[0][0] * Kf[0][0] / M;
    for (int n = 1; n <= n_terms; n++) {
      double re = Y[n][0] * Kf[n][0] - Y[n][1] * Kf[n][1];
      double im = Y[n][0] * Kf[n][1] + Y[n][1] * Kf[n][0];
      double ph = -2 * IBV_PI * n * (double)shift_samples / M, c = cos(ph), s = sin(ph);
      double re2 = re * c - im * s, im2 = re * s + im * c;
      f->a[n - 1] = 2 * re2 / M;
      f->b[n - 1] = -2 * im2 / M;
    }
  }
  fftw_destroy_plan(py);
  fftw_destroy_plan(pk);
  fftw_free(y);
  fftw_free(k);
  fftw_free(Y);
  fftw_free(Kf);
  return rc;
}

int ibv_fourier_read(ibv_fourier *f, const char *path, ibv_err *err) {
  memset(f, 0, sizeof *f);
  FILE *in = fopen(path, "r");
  if (!in) return ibv_fail(err, IBV_EINPUT, "%s: cannot open: %s", path, strerror(errno));
  char line[512];
  int lineno = 0, stage = 0, n = 0, got = 0, rc = IBV_OK;
  double T = 0, a0 = 0;
  while (rc == IBV_OK && fgets(line, sizeof line, in)) {
    lineno++;
    char *p = line;
    while (*p == ' ' || *p == '\t') p++;
    if (*p == '#' || *p == '\n' || *p == 0) continue;
    if (stage == 0) {
      if (sscanf(p, "%d", &n) != 1 || n < 1)
        rc = ibv_fail(err, IBV_EINPUT, "%s:%d: expected the number of coefficient pairs", path, lineno);
      stage = 1;
    } else if (stage == 1) {
      if (sscanf(p, "%lf", &T) != 1 || !(T > 0))
        rc = ibv_fail(err, IBV_EINPUT, "%s:%d: expected the period T > 0 (s)", path, lineno);
      stage = 2;
    } else if (stage == 2) {
      if (sscanf(p, "%lf", &a0) != 1)
        rc = ibv_fail(err, IBV_EINPUT, "%s:%d: expected a_0", path, lineno);
      else if ((rc = fourier_alloc(f, n, T, err)) == IBV_OK)
        f->a0 = a0;
      stage = 3;
    } else {
      if (got >= n) {
        rc = ibv_fail(err, IBV_EINPUT, "%s:%d: more than %d coefficient pairs", path, lineno, n);
        break;
      }
      if (sscanf(p, "%lf %lf", &f->a[got], &f->b[got]) != 2)
        rc = ibv_fail(err, IBV_EINPUT, "%s:%d: expected two numbers \"a_n b_n\"", path, lineno);
      got++;
    }
  }
  fclose(in);
  if (rc == IBV_OK && (stage < 3 || got < n))
    rc = ibv_fail(err, IBV_EINPUT, "%s:%d: file ends after %d of %d coefficient pairs", path, lineno, got, n);
  if (rc) ibv_fourier_free(f);
  return rc;
}
