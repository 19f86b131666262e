/* lambda_fit.c -- least-squares exponential rates of the collagen law
 * (lambda_fit.h). */
#include "valve/lambda_fit.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

int ibv_may_newman_read(const char *path, ibv_stress_curve *radial, ibv_stress_curve *circ, ibv_err *err) {
  FILE *f = fopen(path, "r");
  if (!f) return ibv_fail(err, IBV_EIO, "%s: %s", path, strerror(errno));
  radial->n = circ->n = 0;
  ibv_stress_curve *cur = NULL;
  char line[512];
  int lineno = 0, rc = IBV_OK;
  while (fgets(line, sizeof line, f)) {
    lineno++;
    if (line[0] == '#') {
      if (strstr(line, "--- radial"))
        cur = radial;
      else if (strstr(line, "--- circumferential"))
        cur = circ;
      continue;
    }
    double stretch, stress;
    char extra;
    int got = sscanf(line, "%lf %lf %c", &stretch, &stress, &extra);
    if (got == EOF) continue; /* a blank line */
    if (got != 2) {
      rc = ibv_fail(err, IBV_EINPUT, "%s:%d: expected two numbers (stretch, stress)", path, lineno);
      break;
    }
    if (!cur) {
      rc = ibv_fail(err, IBV_EINPUT, "%s:%d: data before a '# --- radial/circumferential ---' line", path, lineno);
      break;
    }
    if (cur->n == 64) {
      rc = ibv_fail(err, IBV_EINPUT, "%s:%d: more than 64 points in one curve", path, lineno);
      break;
    }
    cur->E[cur->n] = stretch - 1;
    cur->stress[cur->n] = stress;
    cur->n++;
  }
  fclose(f);
  if (rc == IBV_OK && (radial->n < 3 || circ->n < 3))
    rc = ibv_fail(err, IBV_EINPUT, "%s: need at least 3 points per curve (radial %d, circumferential %d)", path,
                  radial->n, circ->n);
  return rc;
}

double ibv_exp_fit_profile(const double *E, const double *s, int n, int zero_first, double lambda, double *A) {
  double sp = 0, pp = 0, ss = 0;
  for (int i = 0; i < n; i++) {
    double e = zero_first && i == 0 ? 0 : E[i], si = zero_first && i == 0 ? 0 : s[i];
    double phi = expm1(lambda * e);
    sp += si * phi;
    pp += phi * phi;
    ss += si * si;
  }
  double a = pp > 0 ? sp / pp : 0;
  if (A) *A = a;
  double rss = ss - a * sp; /* = sum (s - a phi)^2 at the linear optimum */
  return rss > 0 ? rss : 0;
}

/* The exact sum of squares (the profile formula above loses digits when the fit is close). */
static double rss_at(const double *E, const double *s, int n, int zero_first, double A, double lambda) {
  double r = 0;
  for (int i = 0; i < n; i++) {
    double e = zero_first && i == 0 ? 0 : E[i], si = zero_first && i == 0 ? 0 : s[i];
    double d = si - A * expm1(lambda * e);
    r += d * d;
  }
  return r;
}

static double profile_exact(const double *E, const double *s, int n, int zf, double lambda) {
  double A;
  ibv_exp_fit_profile(E, s, n, zf, lambda, &A);
  return rss_at(E, s, n, zf, A, lambda);
}

int ibv_exp_fit_rate(const double *E, const double *s, int n, int zero_first, double lambda_lo, double lambda_hi,
                     ibv_exp_fit *out, ibv_err *err) {
  if (n < 3) return ibv_fail(err, IBV_EINPUT, "exponential fit: %d points, need at least 3", n);
  if (!(lambda_lo > 0) || !(lambda_hi > lambda_lo))
    return ibv_fail(err, IBV_EINPUT, "exponential fit: bad rate range [%g, %g]", lambda_lo, lambda_hi);
  /* scan on a geometric grid, then golden section around the best grid point */
  const int M = 4000;
  double q = pow(lambda_hi / lambda_lo, 1.0 / M), best = INFINITY;
  int ib = 0;
  for (int m = 0; m <= M; m++) {
    double r = profile_exact(E, s, n, zero_first, lambda_lo * pow(q, m));
    if (r < best) {
      best = r;
      ib = m;
    }
  }
  double a = lambda_lo * pow(q, ib > 0 ? ib - 1 : 0), b = lambda_lo * pow(q, ib < M ? ib + 1 : M);
  const double g = 0.5 * (sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = profile_exact(E, s, n, zero_first, c), fd = profile_exact(E, s, n, zero_first, d);
  for (int it = 0; it < 200 && (b - a) > 1e-12 * b; it++) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = profile_exact(E, s, n, zero_first, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = profile_exact(E, s, n, zero_first, d);
    }
  }
  double lam = 0.5 * (a + b), A;
  ibv_exp_fit_profile(E, s, n, zero_first, lam, &A);
  double rss = rss_at(E, s, n, zero_first, A, lam), mean = 0, tss = 0;
  for (int i = 0; i < n; i++) mean += zero_first && i == 0 ? 0 : s[i];
  mean /= n;
  for (int i = 0; i < n; i++) {
    double d2 = (zero_first && i == 0 ? 0 : s[i]) - mean;
    tss += d2 * d2;
  }
  *out = (ibv_exp_fit){A, lam, rss, sqrt(rss / n), tss > 0 ? 1 - rss / tss : 0, n};
  if (ib == 0 || ib == M)
    return ibv_fail(err, IBV_ESOLVE, "exponential fit: minimum at the end of the rate range [%g, %g] (lambda %g)",
                    lambda_lo, lambda_hi, lam);
  return IBV_OK;
}
