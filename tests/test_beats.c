/* test_beats.c -- the per-beat analysis on synthetic traces with known answers.
 *
 * The analysis integrates the piecewise-linear curve through the rows
 * exactly (beats.h), so a piecewise-linear trace has an exact answer, checked
 * to rounding; a smooth trace differs from the sampled curve by the trapezoid
 * error, and the tolerances below are that error's bound, not a guess. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cardio/beats.h"
#include "check_main.h"

/* A trace of n rows in memory (the test owns the arrays). */
static ibv_trace make_trace(size_t n) {
  ibv_trace tr;
  memset(&tr, 0, sizeof tr);
  tr.n = n;
  tr.t = calloc(n, sizeof(double));
  tr.P_ao = calloc(n, sizeof(double));
  tr.Q = calloc(n, sizeof(double));
  tr.P_wk = calloc(n, sizeof(double));
  tr.P_lv = calloc(n, sizeof(double));
  return tr;
}

/* Q = A sin(w t), P_ao = 100 + 20 cos(w t), P_lv = P_ao + 5, w = 2 pi / T,
 * three beats, m rows per beat at t_j = (j/m) T (so rows fall exactly on the
 * beat boundaries the analysis computes as k T).
 * Exact: forward = reverse = A T / pi per beat. The trapezoid over each half
 * period with M = m/2 panels is A h cot(pi / m) (the sum of sin(j pi / M),
 * j = 1 .. M-1, is cot(pi / (2M))); its relative error against A T / pi is
 * pi^2 h^2 / (3 T^2) to leading order (Euler-Maclaurin: h^2/12 [f']). The
 * pressure is a trigonometric polynomial of degree 1 < m: the trapezoid mean
 * over a period is exact, and the extremes fall on rows. */
START_TEST(sine_three_beats) {
  const double T = 0.8, A = 400, w = 2 * IBV_PI / T;
  const size_t m = 800;
  ibv_trace tr = make_trace(3 * m + 1);
  for (size_t j = 0; j < tr.n; j++) {
    double t = ((double)j / (double)m) * T;
    tr.t[j] = t;
    tr.Q[j] = A * sin(w * t);
    tr.P_ao[j] = 100 + 20 * cos(w * t);
    tr.P_wk[j] = tr.P_ao[j];
    tr.P_lv[j] = tr.P_ao[j] + 5;
  }
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_OK);
  ck_assert_uint_eq(n, 3);
  double h = T / (double)m, exact = A * T / IBV_PI, trap = A * h / tan(IBV_PI / (double)m);
  double bound = IBV_PI * IBV_PI * h * h / (3 * T * T) * 1.01; /* leading term + 1% for the next */
  /* the opening and closing crossings of 5% of the peak; linear
     interpolation there errs by about h^2 |Q''| / (8 |Q'|) < w h^2 */
  double t_op = asin(0.05) / w, t_cl = T / 2 - t_op;
  /* closing volume: the reverse flow from T/2 to t_close + 0.1 (Q > 0 before T/2) */
  double closing = A / w * (1 - cos(w * (t_cl + 0.1 - T / 2)));
  for (int k = 0; k < 3; k++) {
    ck_assert_int_eq(b[k].beat, k);
    ck_assert_int_eq(b[k].partial, 0);
    ck_assert_uint_eq(b[k].rows, m + (k == 2));
    ck_assert_double_eq_tol(b[k].t_start, k * T, 1e-12);
    ck_assert_double_eq_tol(b[k].t_end, (k + 1) * T, 1e-12);
    ck_assert_double_eq_tol(b[k].forward / trap, 1, 1e-10);
    ck_assert_double_eq_tol(b[k].reverse / trap, 1, 1e-10);
    ck_assert_msg(fabs(b[k].forward / exact - 1) < bound, "beat %d forward %.12g exact %.12g", k, b[k].forward, exact);
    ck_assert_double_eq_tol(b[k].net, 0, 1e-9 * exact);
    ck_assert_double_eq_tol(b[k].regurgitant_fraction, 1, 1e-9);
    ck_assert_double_eq_tol(b[k].Q_peak, A, 1e-9);
    ck_assert_double_eq_tol(b[k].P_ao_min, 80, 1e-9);
    ck_assert_double_eq_tol(b[k].P_ao_max, 120, 1e-9);
    ck_assert_double_eq_tol(b[k].P_ao_mean, 100, 1e-9);
    ck_assert_double_eq_tol(b[k].P_lv_max, 125, 1e-9);
    ck_assert_double_eq_tol(b[k].q_threshold, 0.05 * A, 1e-9);
    ck_assert_double_eq_tol(b[k].t_open, k * T + t_op, w * h * h);
    ck_assert_double_eq_tol(b[k].t_close, k * T + t_cl, w * h * h);
    ck_assert_double_eq_tol(b[k].dp_forward_mmHg, 5, 1e-9);
    ck_assert_msg(fabs(b[k].closing_ml / closing - 1) < 1e-4, "beat %d closing %.9g exact %.9g", k, b[k].closing_ml,
                  closing); /* the trapezoid error over a window that ends mid-interval: O(h) relative */
    ck_assert_double_eq_tol(b[k].closing_ml + b[k].leakage_ml, b[k].reverse, 1e-12);
  }
  free(b);
  ibv_beats_trace_free(&tr);
}
END_TEST

/* One trapezoid in which Q changes sign, from -1 to 3 over [0, 1]: the zero
 * is at 1/4, forward = 3 * 3/4 / 2 = 9/8, reverse = 1 * 1/4 / 2 = 1/8, net = 1
 * (the trapezoid of Q). The trapezoid of max(Q, 0) at the rows would give
 * 3/2 and 0. Covering [0, 1] of a 10 s beat, the beat is partial. */
START_TEST(sign_change_split_exact) {
  ibv_trace tr = make_trace(2);
  tr.t[1] = 1;
  tr.Q[0] = -1;
  tr.Q[1] = 3;
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  o.cycle = 10;
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_OK);
  ck_assert_uint_eq(n, 1);
  ck_assert_double_eq_tol(b[0].forward, 9.0 / 8, 1e-15);
  ck_assert_double_eq_tol(b[0].reverse, 1.0 / 8, 1e-15);
  ck_assert_double_eq_tol(b[0].net, 1, 1e-15);
  ck_assert_double_eq_tol(b[0].regurgitant_fraction, 1.0 / 9, 1e-15);
  ck_assert_int_eq(b[0].partial, 1);
  free(b);
  ibv_beats_trace_free(&tr);
}
END_TEST

/* A closed valve at constant pressure: no flow, every pressure statistic 100,
 * no opening, regurgitant fraction 0 by definition (no forward flow). */
START_TEST(constant_pressure) {
  ibv_trace tr = make_trace(1601);
  for (size_t j = 0; j < tr.n; j++) {
    tr.t[j] = ((double)j / 1000.0);
    tr.P_ao[j] = tr.P_wk[j] = tr.P_lv[j] = 100;
  }
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_OK);
  ck_assert_uint_eq(n, 2); /* the last row at 1.6 s opens no empty third beat */
  for (int k = 0; k < 2; k++) {
    ck_assert_int_eq(b[k].partial, 0);
    ck_assert_double_eq_tol(b[k].P_ao_min, 100, 1e-12);
    ck_assert_double_eq_tol(b[k].P_ao_max, 100, 1e-12);
    ck_assert_double_eq_tol(b[k].P_ao_mean, 100, 1e-12);
    ck_assert_double_eq(b[k].forward, 0);
    ck_assert_double_eq(b[k].reverse, 0);
    ck_assert_double_eq(b[k].regurgitant_fraction, 0);
    ck_assert(isnan(b[k].t_open) && isnan(b[k].t_close) && isnan(b[k].dp_forward_mmHg));
    ck_assert_double_eq(b[k].closing_ml, 0);
  }
  free(b);
  ibv_beats_trace_free(&tr);
}
END_TEST

/* A trace from 0.3 s to 1.3 s (T = 0.8): beat 0 is [0.3, 0.8), beat 1 is
 * [0.8, 1.3], both partial, with their actual ends. Q = 10 ml/s gives 5 ml in
 * each; P_ao = 50 + 10 t is linear, so the extremes and means are exact:
 * beat 0 53 .. 58 (mean 55.5), beat 1 58 .. 63 (mean 60.5), the value 58 at
 * the boundary interpolated. Rows every 0.01 s do not fall on 0.8 exactly
 * (0.3 + 50 * 0.01 in floating point), which the split at k T absorbs. */
START_TEST(mid_beat_start_and_end) {
  ibv_trace tr = make_trace(101);
  for (size_t j = 0; j < tr.n; j++) {
    tr.t[j] = 0.3 + 0.01 * (double)j;
    tr.Q[j] = 10;
    tr.P_ao[j] = tr.P_lv[j] = 50 + 10 * tr.t[j];
  }
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_OK);
  ck_assert_uint_eq(n, 2);
  ck_assert_int_eq(b[0].partial, 1);
  ck_assert_int_eq(b[1].partial, 1);
  ck_assert_double_eq_tol(b[0].t_start, 0.3, 1e-12);
  ck_assert_double_eq_tol(b[0].t_end, 0.8, 1e-12);
  ck_assert_double_eq_tol(b[1].t_start, 0.8, 1e-12);
  ck_assert_double_eq_tol(b[1].t_end, 1.3, 1e-12);
  ck_assert_double_eq_tol(b[0].forward, 5, 1e-12);
  ck_assert_double_eq_tol(b[1].forward, 5, 1e-12);
  ck_assert_double_eq_tol(b[0].P_ao_min, 53, 1e-12);
  ck_assert_double_eq_tol(b[0].P_ao_max, 58, 1e-12);
  ck_assert_double_eq_tol(b[0].P_ao_mean, 55.5, 1e-12);
  ck_assert_double_eq_tol(b[1].P_ao_min, 58, 1e-12);
  ck_assert_double_eq_tol(b[1].P_ao_max, 63, 1e-12);
  ck_assert_double_eq_tol(b[1].P_ao_mean, 60.5, 1e-12);
  /* the whole trace is forward flow: the ejection runs into both ends */
  ck_assert(isnan(b[0].t_open) && isnan(b[1].t_close));
  free(b);
  ibv_beats_trace_free(&tr);
}
END_TEST

/* A run's trace starts at t = dt, not 0, and ends just short of k T: within
 * 1.5 row spacings the beat still counts as covered. */
START_TEST(run_like_coverage_is_full) {
  const double dt = 2.4e-5;
  size_t n = (size_t)(0.8 / dt); /* 33333 rows, the last at 0.799992 */
  ibv_trace tr = make_trace(n);
  for (size_t j = 0; j < n; j++) tr.t[j] = (double)(j + 1) * dt;
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  ibv_beat *b;
  size_t nb;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &nb, &e), IBV_OK);
  ck_assert_uint_eq(nb, 1);
  ck_assert_int_eq(b[0].partial, 0);
  free(b);
  tr.n = n / 2; /* stopped mid-beat */
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &nb, &e), IBV_OK);
  ck_assert_int_eq(b[0].partial, 1);
  free(b);
  tr.n = n;
  ibv_beats_trace_free(&tr);
}
END_TEST

/* A valve-like piecewise-linear beat, every answer by hand:
 *   t  0     0.1   0.2   0.3   0.4   0.5   0.8
 *   Q  -1    -1    50    50    -10   -1    -1      (ml/s)
 *   dp -50   -50   10    2     -60   -80   -80     (P_lv - P_ao, mmHg)
 * threshold 5 ml/s, closing window 0.1 s. The ejection: the crossings of 5
 * at t_open = 0.1 + 0.1 * 6/51 and t_close = 0.3 + 0.1 * 45/60 = 0.375; the
 * zeros of Q at z1 = 0.1 + 0.1/51, z2 = 0.3 + 0.1 * 50/60. Closing windows:
 * [0, 0.1] (the run's start) and [0.375, 0.475], where Q = -3.25 at 0.475. */
START_TEST(valve_like_beat_by_hand) {
  const double t[] = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.8}, q[] = {-1, -1, 50, 50, -10, -1, -1},
               dp[] = {-50, -50, 10, 2, -60, -80, -80};
  ibv_trace tr = make_trace(7);
  for (int j = 0; j < 7; j++) {
    tr.t[j] = t[j];
    tr.Q[j] = q[j];
    tr.P_ao[j] = 100;
    tr.P_lv[j] = 100 + dp[j];
  }
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  o.q_threshold_ml_s = 5;
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_OK);
  ck_assert_uint_eq(n, 1);
  ck_assert_int_eq(b[0].partial, 0);
  double t_open = 0.1 + 0.1 * 6 / 51, t_close = 0.375, z1 = 0.1 + 0.1 / 51, z2 = 0.3 + 0.1 * 50 / 60;
  double forward = 50 * (0.2 - z1) / 2 + 50 * 0.1 + 50 * (z2 - 0.3) / 2;
  double reverse = 0.1 + (z1 - 0.1) / 2 + 10 * (0.4 - z2) / 2 + 11.0 / 2 * 0.1 + 0.3;
  double closing = 0.1 + 10 * (0.4 - z2) / 2 + (10 + 3.25) / 2 * 0.075;
  double dp_open = -50 + 60 * (6.0 / 51), dp_close = 2 - 62 * 0.75;
  double dp_mean = (0.5 * (dp_open + 10) * (0.2 - t_open) + 0.5 * (10 + 2) * 0.1 + 0.5 * (2 + dp_close) * 0.075) /
                   (t_close - t_open);
  ck_assert_double_eq_tol(b[0].t_open, t_open, 1e-14);
  ck_assert_double_eq_tol(b[0].t_close, t_close, 1e-14);
  ck_assert_double_eq_tol(b[0].forward, forward, 1e-13);
  ck_assert_double_eq_tol(b[0].reverse, reverse, 1e-13);
  ck_assert_double_eq_tol(b[0].closing_ml, closing, 1e-13);
  ck_assert_double_eq_tol(b[0].leakage_ml, reverse - closing, 1e-13);
  ck_assert_double_eq_tol(b[0].dp_forward_mmHg, dp_mean, 1e-12);
  ck_assert_double_eq(b[0].Q_peak, 50);
  free(b);
  ibv_beats_trace_free(&tr);
}
END_TEST

/* The closing window of a closure late in beat 0 runs into beat 1: the
 * reverse flow there is booked in beat 1, as closing volume. Q: forward
 * until 0.75 s, then -10 ml/s; threshold 5 (crossed at 0.75 + 0.001 * 5/20),
 * window 0.1 s: beat 1 gets closing = 10 * (t_close + 0.1 - 0.8). */
START_TEST(closing_window_spills_into_next_beat) {
  const double T = 0.8;
  ibv_trace tr = make_trace(1601);
  for (size_t j = 0; j < tr.n; j++) {
    tr.t[j] = (double)j / 1000.0;
    tr.Q[j] = tr.t[j] > 0.4 && tr.t[j] <= 0.75 + 1e-9 ? 10 : -10;
  }
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  o.q_threshold_ml_s = 5;
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_OK);
  ck_assert_uint_eq(n, 2);
  double t_close = 0.75 + 0.001 * 5 / 20;
  ck_assert_double_eq_tol(b[0].t_close, t_close, 1e-12);
  ck_assert_double_eq_tol(b[1].closing_ml, 10 * (t_close + 0.1 - T), 1e-12);
  ck_assert_double_eq_tol(b[1].closing_ml + b[1].leakage_ml, b[1].reverse, 1e-12);
  free(b);
  ibv_beats_trace_free(&tr);
}
END_TEST

START_TEST(bad_options) {
  ibv_trace tr = make_trace(2);
  tr.t[1] = 1;
  ibv_beats_opts o;
  ibv_beat *b;
  size_t n;
  ibv_err e;
  ibv_beats_defaults(&o);
  o.cycle = 0;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_EINPUT);
  ibv_beats_defaults(&o);
  o.closing_window = 0.8;
  ck_assert_int_eq(ibv_beats_compute(&tr, &o, &b, &n, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "closing window") != NULL, "%s", e.msg);
  ibv_beats_trace_free(&tr);
}
END_TEST

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  ck_assert_ptr_nonnull(f);
  fputs(text, f);
  fclose(f);
}

/* Reading: comments and blank lines are skipped; a malformed line, a time
 * that does not increase, extra fields, too few rows and a missing file are
 * IBV_EINPUT naming file and line; an unterminated last line is dropped. */
START_TEST(read_trace_and_errors) {
  char path[1024];
  snprintf(path, sizeof path, "%s/beats_bc.dat", ibv_test_tmpdir());
  ibv_trace tr;
  ibv_err e;
  write_file(path,
             "# ibvalve fsi: t_s P_ao_mmHg Q_ml_s P_wk_mmHg P_lv_mmHg\n"
             "0.1 120 1 119 20\n\n0.2 121 2 119 21\n0.3 122 -3 118 22\n0.4 12");
  ck_assert_int_eq(ibv_beats_read(&tr, path, &e), IBV_OK);
  ck_assert_uint_eq(tr.n, 3);
  ck_assert_int_eq(tr.dropped_tail, 1);
  ck_assert_double_eq(tr.Q[2], -3);
  ck_assert_double_eq(tr.P_lv[1], 21);
  ibv_beats_trace_free(&tr);

  write_file(path, "# header\n0.1 120 1 119 20\n0.2 121 2 119 21\n\n0.3 122 x 118 22\n");
  ck_assert_int_eq(ibv_beats_read(&tr, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "beats_bc.dat:5: expected five finite numbers") != NULL, "%s", e.msg);
  ck_assert_ptr_null(tr.t);

  write_file(path, "0.1 120 1 119 20\n0.2 121 2 119 21\n0.2 122 3 118 22\n");
  ck_assert_int_eq(ibv_beats_read(&tr, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, ":3: t = 0.2 does not increase") != NULL, "%s", e.msg);

  write_file(path, "0.1 120 1 119 20 7\n0.2 121 2 119 21\n");
  ck_assert_int_eq(ibv_beats_read(&tr, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, ":1:") != NULL && strstr(e.msg, "more text") != NULL, "%s", e.msg);

  write_file(path, "0.1 120 1 119 nan\n0.2 121 2 119 21\n");
  ck_assert_int_eq(ibv_beats_read(&tr, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, ":1:") != NULL, "%s", e.msg);

  write_file(path, "# only one row\n0.1 120 1 119 20\n");
  ck_assert_int_eq(ibv_beats_read(&tr, path, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "at least two") != NULL, "%s", e.msg);

  ck_assert_int_eq(ibv_beats_read(&tr, "no/such/file_bc.dat", &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "no/such/file_bc.dat: cannot open") != NULL, "%s", e.msg);
  remove(path);
}
END_TEST

/* The table file: the header is exactly the columns, one row of 12
 * tab-separated fields per beat. */
START_TEST(tsv_columns) {
  char path[1024];
  snprintf(path, sizeof path, "%s/beats_beats.tsv", ibv_test_tmpdir());
  ibv_beat b[2];
  memset(b, 0, sizeof b);
  b[1].beat = 1;
  b[0].t_open = NAN;
  ibv_err e;
  ck_assert_int_eq(ibv_beats_write_tsv(path, b, 2, &e), IBV_OK);
  FILE *f = fopen(path, "r");
  char line[1024];
  ck_assert_ptr_nonnull(fgets(line, sizeof line, f));
  ck_assert_str_eq(line,
                   "beat\tt_start\tt_end\tP_ao_min_mmHg\tP_ao_max_mmHg\tP_ao_mean_mmHg\tP_lv_max_mmHg\t"
                   "Q_peak_ml_s\tforward_ml\treverse_ml\tnet_ml\tregurgitant_fraction\n");
  int rows = 0;
  while (fgets(line, sizeof line, f)) {
    int tabs = 0;
    for (char *s = line; *s; s++) tabs += *s == '\t';
    ck_assert_int_eq(tabs, 11);
    rows++;
  }
  fclose(f);
  ck_assert_int_eq(rows, 2);
  remove(path);
  ck_assert_int_eq(ibv_beats_write_tsv("no/such/dir/x.tsv", b, 2, &e), IBV_EIO);
}
END_TEST

/* The frame picker of the slice views on a hand-made beat of 80 frames, 10 ms apart (frame i at
 * t = i / 100 s): no flow to 0.5 s, a forward half-sine of 300 ml/s over 0.5-0.7 s (peak at
 * frame 60), a closing back-flow half-sine of -200 ml/s over 0.70-0.74 s (minimum at frame 72),
 * then none. The threshold is 5% of 300 = 15 ml/s, so by hand: opening = frame 51 (Q = 46.9, the
 * first of the run above 15), closing = frame 70 (the first at or below 15), just closed = frame
 * 74 (the first after the minimum with |Q| < 15). */
static double hand_beat_q(int i) {
  if (i >= 50 && i < 70) return 300 * sin(IBV_PI * (i - 50) / 20.0);
  if (i >= 70 && i < 74) return -200 * sin(IBV_PI * (i - 70) / 4.0);
  return 0;
}

START_TEST(pick_frames_by_hand) {
  double t[80], Q[80];
  int pick[8];
  for (int i = 0; i < 80; i++) t[i] = i / 100.0, Q[i] = hand_beat_q(i);
  ck_assert_int_eq(ibv_beats_pick_frames(t, Q, 80, 0, 0.8, pick), IBV_PICK_FLOW);
  ck_assert_int_eq(pick[2], 51); /* opening */
  ck_assert_int_eq(pick[4], 60); /* peak flow */
  ck_assert_int_eq(pick[6], 70); /* closing */
  ck_assert_int_eq(pick[7], 74); /* just closed */
  for (int p = 1; p < 8; p++) ck_assert_int_gt(pick[p], pick[p - 1]);
  /* the beat ends at frame 72, inside the back-flow (Q = -200): the last frame is the beat's end */
  ck_assert_int_eq(ibv_beats_pick_frames(t, Q, 80, 0, 0.725, pick), IBV_PICK_UNFINISHED);
  ck_assert_int_eq(pick[7], 72);
  /* the closed valve ringing at +-20 ml/s (above the threshold) to the end of the beat */
  for (int i = 74; i < 80; i++) Q[i] = i % 2 ? 20 : -20;
  ck_assert_int_eq(ibv_beats_pick_frames(t, Q, 80, 0, 0.8, pick), IBV_PICK_UNFINISHED);
  ck_assert_int_eq(pick[7], 79);
  /* the valve never opens: eight evenly spaced frames, first and last of the beat included */
  for (int i = 0; i < 80; i++) Q[i] = -1;
  ck_assert_int_eq(ibv_beats_pick_frames(t, Q, 80, 0, 0.8, pick), IBV_PICK_EVEN);
  ck_assert_int_eq(pick[0], 0);
  ck_assert_int_eq(pick[7], 79);
  /* no frame in the beat */
  ck_assert_int_eq(ibv_beats_pick_frames(t, Q, 80, 1.6, 2.4, pick), -1);
}
END_TEST

static Suite *beats_suite(void) {
  Suite *s = suite_create("beats");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, sine_three_beats);
  tcase_add_test(tc, sign_change_split_exact);
  tcase_add_test(tc, constant_pressure);
  tcase_add_test(tc, mid_beat_start_and_end);
  tcase_add_test(tc, run_like_coverage_is_full);
  tcase_add_test(tc, valve_like_beat_by_hand);
  tcase_add_test(tc, closing_window_spills_into_next_beat);
  tcase_add_test(tc, bad_options);
  tcase_add_test(tc, read_trace_and_errors);
  tcase_add_test(tc, tsv_columns);
  tcase_add_test(tc, pick_frames_by_hand);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(beats_suite)
