/* beats.c -- per-beat volumes, pressures and valve events of a _bc.dat trace
 * (exact integrals of the piecewise-linear trace; see beats.h), and the frame
 * picker of the slice views. */
#include "cardio/beats.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void ibv_beats_defaults(ibv_beats_opts *o) {
  o->cycle = 0.8;
  o->q_threshold_frac = 0.05;
  o->q_threshold_ml_s = 0;
  o->closing_window = 0.1;
}

void ibv_beats_trace_free(ibv_trace *tr) {
  if (!tr) return;
  free(tr->t);
  free(tr->P_ao);
  free(tr->Q);
  free(tr->P_wk);
  free(tr->P_lv);
  memset(tr, 0, sizeof *tr);
}

/* Grow the five columns to hold cap rows. */
static int trace_reserve(ibv_trace *tr, size_t cap) {
  double **col[5] = {&tr->t, &tr->P_ao, &tr->Q, &tr->P_wk, &tr->P_lv};
  for (int c = 0; c < 5; c++) {
    double *p = realloc(*col[c], cap * sizeof **col[c]);
    if (!p) return IBV_ENOMEM;
    *col[c] = p;
  }
  return IBV_OK;
}

/* Is the line blank or a comment? */
static int skip_line(const char *s) {
  while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') s++;
  return *s == '\0' || *s == '#';
}

int ibv_beats_read(ibv_trace *tr, const char *path, ibv_err *err) {
  memset(tr, 0, sizeof *tr);
  FILE *f = fopen(path, "r");
  if (!f) return ibv_fail(err, IBV_EINPUT, "%s: cannot open: %s", path, strerror(errno));
  char *line = NULL;
  size_t len = 0, cap = 0, lineno = 0;
  ssize_t got;
  int rc = IBV_OK;
  while ((got = getline(&line, &len, f)) != -1) {
    lineno++;
    if (skip_line(line)) continue;
    if (line[got - 1] != '\n') { /* the run is still writing this line */
      tr->dropped_tail = 1;
      break;
    }
    double v[5];
    char *s = line, *end;
    int k;
    for (k = 0; k < 5; k++) {
      errno = 0;
      v[k] = strtod(s, &end);
      if (end == s || errno == ERANGE || !isfinite(v[k])) break;
      s = end;
    }
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') s++;
    if (k < 5 || *s) {
      rc = ibv_fail(err, IBV_EINPUT, "%s:%zu: expected five finite numbers (t P_ao Q P_wk P_lv), %s", path, lineno,
                    k < 5 ? "found fewer" : "found more text after them");
      break;
    }
    if (tr->n > 0 && !(v[0] > tr->t[tr->n - 1])) {
      rc = ibv_fail(err, IBV_EINPUT, "%s:%zu: t = %.9g does not increase (previous row t = %.9g)", path, lineno, v[0],
                    tr->t[tr->n - 1]);
      break;
    }
    if (tr->n == cap) {
      cap = cap ? 2 * cap : 4096;
      if (trace_reserve(tr, cap)) {
        rc = ibv_fail(err, IBV_ENOMEM, "%s: out of memory at line %zu", path, lineno);
        break;
      }
    }
    tr->t[tr->n] = v[0];
    tr->P_ao[tr->n] = v[1];
    tr->Q[tr->n] = v[2];
    tr->P_wk[tr->n] = v[3];
    tr->P_lv[tr->n] = v[4];
    tr->n++;
  }
  if (rc == IBV_OK && ferror(f)) rc = ibv_fail(err, IBV_EINPUT, "%s: read error", path);
  free(line);
  fclose(f);
  if (rc == IBV_OK && tr->n < 2)
    rc = ibv_fail(err, IBV_EINPUT, "%s: %zu data rows; the analysis needs at least two", path, tr->n);
  if (rc) {
    int keep = tr->dropped_tail;
    ibv_beats_trace_free(tr);
    tr->dropped_tail = keep;
  }
  return rc;
}

/* ---- walking the trace beat by beat ----
 * Every interval [t_i, t_{i+1}] is cut at the beat boundaries k T; the
 * visitor sees each piece [a, b] inside one beat k, with the row index i
 * whose interval holds it (values at a, b by linear interpolation). */
typedef void (*visit_fn)(void *ctx, size_t beat, size_t i, double a, double b);

static double lin(const double *y, const double *t, size_t i, double s) {
  double h = t[i + 1] - t[i];
  double w = h > 0 ? (s - t[i]) / h : 0;
  return y[i] + w * (y[i + 1] - y[i]);
}

/* The beat index k with k T <= t < (k+1) T, computed with the boundaries
 * (k+1) T the walk uses, so both agree at a row exactly on a boundary. */
static long beat_of(double t, double T) {
  long k = (long)floor(t / T);
  while ((double)(k + 1) * T <= t) k++;
  while ((double)k * T > t) k--;
  return k;
}

static void walk(const ibv_trace *tr, double T, long k0, visit_fn fn, void *ctx) {
  long k = k0;
  for (size_t i = 0; i + 1 < tr->n; i++) {
    double a = tr->t[i], b = tr->t[i + 1];
    while ((double)(k + 1) * T <= a) k++;
    for (;;) {
      double e = fmin(b, (double)(k + 1) * T);
      if (e > a) fn(ctx, (size_t)(k - k0), i, a, e);
      if (e >= b) break;
      a = e;
      k++;
    }
  }
}

/* int_a^b max(q, 0) for q linear from qa at a to qb at b: split at the zero. */
static double pos_area(double qa, double qb, double a, double b) {
  if (qa >= 0 && qb >= 0) return 0.5 * (qa + qb) * (b - a);
  if (qa <= 0 && qb <= 0) return 0;
  double tc = a + qa / (qa - qb) * (b - a);
  return qa > 0 ? 0.5 * qa * (tc - a) : 0.5 * qb * (b - tc);
}

typedef struct walk_ctx {
  const ibv_trace *tr;
  ibv_beat *b;
  double *ep[2];      /* per beat: the ejection [ep[0], ep[1]] (NaN: none) */
  double *dp_int;     /* per beat: int (P_lv - P_ao) over the ejection */
  double *close_c[3]; /* per beat: closure times whose windows may reach it */
  double window;
} walk_ctx;

static void widen(ibv_beat *b, double pao, double plv, double q) {
  if (pao < b->P_ao_min) b->P_ao_min = pao;
  if (pao > b->P_ao_max) b->P_ao_max = pao;
  if (plv > b->P_lv_max) b->P_lv_max = plv;
  if (q > b->Q_peak) b->Q_peak = q;
}

/* Pass 1: coverage, extremes, volumes, mean P_ao. */
static void visit_sums(void *vctx, size_t k, size_t i, double a, double e) {
  walk_ctx *c = vctx;
  const ibv_trace *tr = c->tr;
  ibv_beat *b = &c->b[k];
  double qa = lin(tr->Q, tr->t, i, a), qe = lin(tr->Q, tr->t, i, e);
  double pa = lin(tr->P_ao, tr->t, i, a), pe = lin(tr->P_ao, tr->t, i, e);
  double la = lin(tr->P_lv, tr->t, i, a), le = lin(tr->P_lv, tr->t, i, e);
  if (a < b->t_start) b->t_start = a;
  if (e > b->t_end) b->t_end = e;
  widen(b, pa, la, qa);
  widen(b, pe, le, qe);
  b->forward += pos_area(qa, qe, a, e);
  b->reverse += pos_area(-qa, -qe, a, e);
  b->P_ao_mean += 0.5 * (pa + pe) * (e - a); /* the integral until the end */
}

/* Pass 2: the ejection of beat b, rows r0 .. r1 - 1: the maximal stretch
 * around the beat's largest row value of Q with Q >= q_thr. Its ends are
 * the crossings t_open and t_close, NaN where the stretch reaches the end
 * of the trace's part of the beat (ep_start, ep_end are then those ends). */
static void ejection(const ibv_trace *tr, ibv_beat *b, size_t r0, size_t r1, double *ep_start, double *ep_end) {
  const double *t = tr->t, *q = tr->Q;
  double thr = b->q_threshold;
  *ep_start = *ep_end = NAN;
  if (r1 <= r0 || isnan(thr)) return;
  size_t p = r0;
  for (size_t i = r0; i < r1; i++)
    if (q[i] > q[p]) p = i;
  if (q[p] < thr) return;
  size_t l = p, r = p;
  while (l > 0 && q[l - 1] >= thr) l--;
  while (r + 1 < tr->n && q[r + 1] >= thr) r++;
  double tc;
  *ep_start = b->t_start;
  if (l > 0 && (tc = t[l - 1] + (thr - q[l - 1]) / (q[l] - q[l - 1]) * (t[l] - t[l - 1])) >= b->t_start)
    b->t_open = *ep_start = tc;
  *ep_end = b->t_end;
  if (r + 1 < tr->n && (tc = t[r] + (q[r] - thr) / (q[r] - q[r + 1]) * (t[r + 1] - t[r])) <= b->t_end)
    b->t_close = *ep_end = tc;
}

/* Pass 3: P_lv - P_ao over the ejection; the reverse flow inside the
 * closing windows (their union). */
static void visit_closing(void *vctx, size_t k, size_t i, double a, double e) {
  walk_ctx *c = vctx;
  const ibv_trace *tr = c->tr;
  double f0 = fmax(a, c->ep[0][k]), f1 = fmin(e, c->ep[1][k]); /* NaN: no ejection */
  if (f1 > f0) {
    double d0 = lin(tr->P_lv, tr->t, i, f0) - lin(tr->P_ao, tr->t, i, f0);
    double d1 = lin(tr->P_lv, tr->t, i, f1) - lin(tr->P_ao, tr->t, i, f1);
    c->dp_int[k] += 0.5 * (d0 + d1) * (f1 - f0);
  }
  double lo[3], hi[3];
  int m = 0;
  for (int j = 0; j < 3; j++) {
    double t0 = c->close_c[j][k];
    if (isnan(t0)) continue;
    double l = fmax(a, t0), h = fmin(e, t0 + c->window);
    if (h > l) {
      lo[m] = l;
      hi[m] = h;
      m++;
    }
  }
  /* sort the (at most three) pieces by start, then sum their union */
  for (int p = 1; p < m; p++)
    for (int q = p; q > 0 && lo[q] < lo[q - 1]; q--) {
      double x = lo[q];
      lo[q] = lo[q - 1];
      lo[q - 1] = x;
      x = hi[q];
      hi[q] = hi[q - 1];
      hi[q - 1] = x;
    }
  double reach = -INFINITY;
  for (int p = 0; p < m; p++) {
    double l = fmax(lo[p], reach), h = hi[p];
    if (h > l) c->b[k].closing_ml += pos_area(-lin(tr->Q, tr->t, i, l), -lin(tr->Q, tr->t, i, h), l, h);
    if (h > reach) reach = h;
  }
}

int ibv_beats_compute(const ibv_trace *tr, const ibv_beats_opts *o, ibv_beat **beats, size_t *n_beats, ibv_err *err) {
  *beats = NULL;
  *n_beats = 0;
  double T = o->cycle;
  if (!(T > 0) || !isfinite(T)) return ibv_fail(err, IBV_EINPUT, "beats: cycle length %g s: expected > 0", T);
  if (!(o->closing_window >= 0 && o->closing_window < T))
    return ibv_fail(err, IBV_EINPUT, "beats: closing window %g s: expected 0 <= window < cycle (%g s)",
                    o->closing_window, T);
  if (!(o->q_threshold_ml_s >= 0) || !(o->q_threshold_frac > 0 && o->q_threshold_frac < 1))
    return ibv_fail(err, IBV_EINPUT, "beats: threshold: expected 0 < fraction < 1 and ml/s >= 0");
  if (!tr || tr->n < 2) return ibv_fail(err, IBV_EINPUT, "beats: the trace needs at least two rows");
  for (size_t i = 0; i + 1 < tr->n; i++)
    if (!(tr->t[i + 1] > tr->t[i]))
      return ibv_fail(err, IBV_EINPUT, "beats: row %zu: t = %g does not increase", i + 2, tr->t[i + 1]);
  long k0 = beat_of(tr->t[0], T), k1 = beat_of(tr->t[tr->n - 1], T);
  if (k1 > k0 && (double)k1 * T >= tr->t[tr->n - 1]) k1--; /* last row on a boundary: no empty beat */
  size_t nb = (size_t)(k1 - k0 + 1);
  ibv_beat *b = calloc(nb, sizeof *b);
  double *scratch = calloc(6 * nb, sizeof *scratch);
  size_t *r0 = calloc(nb + 1, sizeof *r0);
  if (!b || !scratch || !r0) {
    free(b);
    free(scratch);
    free(r0);
    return ibv_fail(err, IBV_ENOMEM, "beats: out of memory for %zu beats", nb);
  }
  walk_ctx c = {tr,
                b,
                {scratch, scratch + nb},
                scratch + 2 * nb,
                {scratch + 3 * nb, scratch + 4 * nb, scratch + 5 * nb},
                o->closing_window};
  for (size_t k = 0; k < nb; k++) {
    b[k].beat = (int)(k0 + (long)k);
    b[k].t_start = INFINITY;
    b[k].t_end = -INFINITY;
    b[k].P_ao_min = INFINITY;
    b[k].P_ao_max = b[k].P_lv_max = b[k].Q_peak = -INFINITY;
    b[k].t_open = b[k].t_close = NAN;
  }
  walk(tr, T, k0, visit_sums, &c);
  for (size_t i = 0; i < tr->n; i++) { /* rows r0[k] .. r0[k+1] - 1 lie in beat k */
    long k = beat_of(tr->t[i], T) - k0;
    if (k < 0) k = 0;
    if ((size_t)k >= nb) k = (long)nb - 1; /* a last row on a boundary */
    b[k].rows++;
  }
  for (size_t k = 0; k < nb; k++) r0[k + 1] = r0[k] + b[k].rows;
  double tol = 1.5 * (tr->t[tr->n - 1] - tr->t[0]) / (double)(tr->n - 1);
  for (size_t k = 0; k < nb; k++) {
    ibv_beat *x = &b[k];
    double len = x->t_end - x->t_start;
    x->P_ao_mean = len > 0 ? x->P_ao_mean / len : x->P_ao_min;
    x->net = x->forward - x->reverse;
    x->regurgitant_fraction = x->forward > 0 ? x->reverse / x->forward : 0;
    x->partial = x->t_start - (double)x->beat * T > tol || (double)(x->beat + 1) * T - x->t_end > tol;
    x->q_threshold = o->q_threshold_ml_s > 0 ? o->q_threshold_ml_s
                     : x->Q_peak > 0         ? o->q_threshold_frac * x->Q_peak
                                             : NAN;
  }
  for (size_t k = 0; k < nb; k++) ejection(tr, &b[k], r0[k], r0[k + 1], &c.ep[0][k], &c.ep[1][k]);
  /* closures whose windows may reach beat k: its own, the previous beat's, and t = 0 */
  for (size_t k = 0; k < nb; k++) {
    c.close_c[0][k] = b[k].t_close;
    c.close_c[1][k] = k > 0 ? b[k - 1].t_close : NAN;
    c.close_c[2][k] = b[k].beat == 0 ? 0.0 : NAN;
  }
  walk(tr, T, k0, visit_closing, &c);
  for (size_t k = 0; k < nb; k++) {
    if (b[k].closing_ml > b[k].reverse) b[k].closing_ml = b[k].reverse; /* rounding */
    b[k].leakage_ml = b[k].reverse - b[k].closing_ml;
    double len = c.ep[1][k] - c.ep[0][k];
    b[k].dp_forward_mmHg = len > 0 ? c.dp_int[k] / len : NAN;
  }
  free(scratch);
  free(r0);
  *beats = b;
  *n_beats = nb;
  return IBV_OK;
}

static long nearest_frame(const double *t, long n, double when) {
  long best = 0;
  for (long i = 1; i < n; i++)
    if (fabs(t[i] - when) < fabs(t[best] - when)) best = i;
  return best;
}

int ibv_beats_pick_frames(const double *t, const double *Q, long n, double t0, double t1, int pick[8]) {
  long i0 = -1, i1 = -1, ip = -1; /* the beat's first and last frame, its peak */
  for (long i = 0; i < n; i++)
    if (t[i] >= t0 - 1e-9 && t[i] < t1 - 1e-9) {
      if (i0 < 0) i0 = i;
      i1 = i;
      if (ip < 0 || Q[i] > Q[ip]) ip = i;
    }
  if (i0 < 0) return -1;
  if (!(Q[ip] > 0) || ip == i0 || ip == i1) {
    for (int p = 0; p < 8; p++) pick[p] = (int)(i0 + (i1 - i0) * p / 7);
    return IBV_PICK_EVEN;
  }
  double thr = 0.05 * Q[ip];
  long io = ip, ic = ip;
  while (io > i0 && Q[io - 1] > thr) io--;
  while (ic < i1 && Q[ic] > thr) ic++;
  long imin = ic; /* the closing back-flow's minimum */
  for (long i = ic; i <= i1 && t[i] <= t[ic] + 0.15; i++)
    if (Q[i] < Q[imin]) imin = i;
  long ij = imin;
  while (ij < i1 && fabs(Q[ij]) >= thr) ij++;
  int unfinished = fabs(Q[ij]) >= thr;
  double to = t[io], tp = t[ip], tc = t[ic], tb = t[i0];
  double when[8] = {0.5 * (tb + to), to - (to - tb) / 8, to, 0.5 * (to + tp), tp, 0.5 * (tp + tc), tc, t[ij]};
  for (int p = 0; p < 8; p++) {
    pick[p] = (int)nearest_frame(t, n, when[p]);
    if (p && pick[p] <= pick[p - 1] && pick[p - 1] + 1 < n) pick[p] = pick[p - 1] + 1;
  }
  return unfinished ? IBV_PICK_UNFINISHED : IBV_PICK_FLOW;
}

int ibv_beats_write_tsv(const char *path, const ibv_beat *b, size_t n, ibv_err *err) {
  FILE *f = fopen(path, "w");
  if (!f) return ibv_fail(err, IBV_EIO, "%s: cannot write: %s", path, strerror(errno));
  fprintf(f, "%s\n", IBV_BEATS_COLUMNS);
  for (size_t k = 0; k < n; k++)
    fprintf(f, "%d\t%.8f\t%.8f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\n", b[k].beat, b[k].t_start,
            b[k].t_end, b[k].P_ao_min, b[k].P_ao_max, b[k].P_ao_mean, b[k].P_lv_max, b[k].Q_peak, b[k].forward,
            b[k].reverse, b[k].net, b[k].regurgitant_fraction);
  if (fclose(f)) return ibv_fail(err, IBV_EIO, "%s: write failed", path);
  return IBV_OK;
}

int ibv_beats_write_detail_tsv(const char *path, const ibv_beat *b, size_t n, ibv_err *err) {
  FILE *f = fopen(path, "w");
  if (!f) return ibv_fail(err, IBV_EIO, "%s: cannot write: %s", path, strerror(errno));
  fprintf(f, "%s\n", IBV_BEATS_DETAIL_COLUMNS);
  for (size_t k = 0; k < n; k++)
    fprintf(f, "%d\t%d\t%.8f\t%.8f\t%.6f\t%.6f\t%.6f\t%.6f\n", b[k].beat, b[k].partial, b[k].t_open, b[k].t_close,
            b[k].q_threshold, b[k].dp_forward_mmHg, b[k].closing_ml, b[k].leakage_ml);
  if (fclose(f)) return ibv_fail(err, IBV_EIO, "%s: write failed", path);
  return IBV_OK;
}

void ibv_beats_print(FILE *out, const ibv_beat *b, size_t n) {
  fprintf(out, "%4s %8s %8s %7s %7s %7s %7s %8s %8s %8s %8s %6s\n", "beat", "t_start", "t_end", "Pao_min", "Pao_max",
          "Pao_avg", "Plv_max", "Q_peak", "fwd_ml", "rev_ml", "net_ml", "RF");
  fprintf(out, "%4s %8s %8s %7s %7s %7s %7s %8s %8s %8s %8s %6s\n", "", "s", "s", "mmHg", "mmHg", "mmHg", "mmHg",
          "ml/s", "ml", "ml", "ml", "");
  for (size_t k = 0; k < n; k++)
    fprintf(out, "%4d %8.4f %8.4f %7.2f %7.2f %7.2f %7.2f %8.2f %8.3f %8.3f %8.3f %6.3f%s\n", b[k].beat, b[k].t_start,
            b[k].t_end, b[k].P_ao_min, b[k].P_ao_max, b[k].P_ao_mean, b[k].P_lv_max, b[k].Q_peak, b[k].forward,
            b[k].reverse, b[k].net, b[k].regurgitant_fraction, b[k].partial ? "  partial" : "");
  fprintf(out, "\n%4s %8s %8s %8s %10s %10s %10s\n", "beat", "t_open", "t_close", "Q_thr", "dP_fwd", "closing",
          "leakage");
  fprintf(out, "%4s %8s %8s %8s %10s %10s %10s\n", "", "s", "s", "ml/s", "mmHg", "ml", "ml");
  for (size_t k = 0; k < n; k++)
    fprintf(out, "%4d %8.4f %8.4f %8.2f %10.3f %10.4f %10.4f%s\n", b[k].beat, b[k].t_open, b[k].t_close,
            b[k].q_threshold, b[k].dp_forward_mmHg, b[k].closing_ml, b[k].leakage_ml, b[k].partial ? "  partial" : "");
}
