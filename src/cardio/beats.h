/* beats.h -- per-beat analysis of a run's pressure and flow trace (_bc.dat).
 *
 * The trace is the file `ibvalve fsi` writes, PREFIX_bc.dat: '#' comment
 * lines, then one line per time step with five numbers
 *     t (s)   P_ao (mmHg)   Q (ml/s, + toward the aorta)   P_wk (mmHg)   P_lv (mmHg)
 * Beat k spans [k T, (k+1) T) with the cycle length T (0.8 s, the paper's 75
 * beats per minute). For each beat this computes what the paper reports per
 * cycle (aortic pressure range, volume per beat) and what a reader of a valve
 * simulation asks next (regurgitation, opening and closing times, the forward
 * pressure difference, closing volume against leakage). It also picks, from the
 * times and flux of a run's frames, the eight frames of a beat that the slice
 * views show (ibv_beats_pick_frames, below).
 *
 * The trace is read as the piecewise-linear curve through its rows, and every
 * quantity is the exact value of that curve:
 *   - integrals (volumes, the mean P_ao) are trapezoids over the rows; an
 *     interval that straddles a beat boundary is split there (values
 *     interpolated), so the beats' volumes add up to the whole trace's;
 *   - forward = int max(Q, 0) dt and reverse = int max(-Q, 0) dt: a trapezoid
 *     in which Q changes sign is split at the zero crossing t_c = t_i +
 *     h Q_i / (Q_i - Q_{i+1}) into two triangles. This is the exact integral of
 *     the piecewise-linear Q. Applying the trapezoid to max(Q, 0) at the rows
 *     instead would count a triangle of the wrong sign into both volumes; both
 *     are second order in h for smooth Q, but the split one has no error at all
 *     for a piecewise-linear Q and keeps forward - reverse equal to the
 *     trapezoid of Q itself;
 *   - minima and maxima are over the rows of the beat and the interpolated
 *     values at its ends (the extremes of the piecewise-linear curve).
 * The error against the smooth Q(t) that the rows sample is that of the
 * trapezoid rule, at most h^2/8 max|Q''| pointwise (h the row spacing): at
 * dt = 2.4e-5 s about 1e-6 ml for the systolic flow (400 ml/s over 0.3 s)
 * and 1e-4 ml for a closing vibration of 50 ml/s at 100 Hz lasting 0.1 s.
 *
 * Valve events, with a threshold q_thr on Q (default 5% of the beat's peak
 * forward flow; absolute if q_threshold_ml_s > 0). The ejection is the
 * stretch of the beat around its largest Q (over the rows) in which Q >= q_thr:
 *   t_open   its start, the upward crossing of Q through q_thr;
 *   t_close  its end, the downward crossing;
 * interpolated linearly between rows, NaN where the ejection runs into the
 * start or end of the trace's part of the beat, or the beat has no Q >= q_thr.
 * The first and last crossings of the beat would be the obvious choice; on a
 * real run those are not the valve's opening and closing: the closing vibration (and
 * the initial closure at t = 0) swings Q through any small threshold at the
 * start of the next beat (the coarse standard run's initial closure swings
 * to 179 ml/s forward at t = 0.018 s), so the crossings around the peak are
 * taken instead. A relative threshold is robust to the size of the
 * run's flow; the ripples of an opening valve stay above 5% of the peak.
 *   dp_forward_mmHg  the time mean of P_lv - P_ao over the ejection [t_open,
 *                    t_close] (NaN without one). As the paper notes, it
 *                    includes the drop across the flow straightener.
 *   closing_ml       reverse flow inside the closing window [c, c + w] after a
 *                    closure c; the closures are every beat's t_close and the
 *                    start of the run, t = 0 (the paper: "the simulation begins
 *                    with diastole, and the aortic valve immediately closes").
 *                    A window that runs past the end of the beat counts into the
 *                    next beat's closing volume: every volume is booked in the
 *                    beat in which it flows, so closing + leakage = reverse.
 *   leakage_ml       reverse - closing_ml: flow through the closed valve.
 * The default window w = 0.1 s covers the closing transient (the "puff" and
 * the vibration that damps out, the paper's Section "The model valve in fluid").
 *
 * A beat that the trace covers only in part (the run starts or ends inside
 * it) is reported with its actual t_start and t_end and partial = 1. A gap of
 * up to 1.5 mean row spacings at either end still counts as covered: a run
 * writes its first row at t = dt, not at 0, and rarely has a row at k T. */
#ifndef IBV_BEATS_H
#define IBV_BEATS_H
#include <stddef.h>
#include <stdio.h>

#include "base/ibv.h"

/* The rows of a _bc.dat file, one array per column. */
typedef struct ibv_trace {
  size_t n;         /* rows */
  double *t;        /* s, strictly increasing */
  double *P_ao;     /* mmHg */
  double *Q;        /* ml/s, + toward the aorta */
  double *P_wk;     /* mmHg */
  double *P_lv;     /* mmHg */
  int dropped_tail; /* 1 if an unterminated last line (a run still writing) was ignored */
} ibv_trace;

typedef struct ibv_beats_opts {
  double cycle;            /* s, beat length T (0.8) */
  double q_threshold_frac; /* threshold as a fraction of the beat's peak Q (0.05) */
  double q_threshold_ml_s; /* > 0: absolute threshold in ml/s instead (0) */
  double closing_window;   /* s, w (0.1); 0 <= w < cycle */
} ibv_beats_opts;

/* One beat. Pressures mmHg, flows ml/s, volumes ml, times s. */
typedef struct ibv_beat {
  int beat;              /* k: spans [k T, (k+1) T) */
  int partial;           /* 1: the trace covers only part of the beat */
  size_t rows;           /* rows with t in the beat */
  double t_start, t_end; /* the part the trace covers */
  double P_ao_min, P_ao_max, P_ao_mean, P_lv_max;
  double Q_peak;                 /* max Q (ml/s) */
  double forward, reverse, net;  /* ml: int max(Q,0), int max(-Q,0), forward - reverse */
  double regurgitant_fraction;   /* reverse / forward, 0 when forward = 0 */
  double q_threshold;            /* ml/s, the threshold used for t_open, t_close */
  double t_open, t_close;        /* s, NaN if none */
  double dp_forward_mmHg;        /* mean P_lv - P_ao over [t_open, t_close], NaN if never open */
  double closing_ml, leakage_ml; /* reverse = closing + leakage */
} ibv_beat;

/* The columns of PREFIX_beats.tsv, tab-separated, in order (the per-beat analysis of README.md, "Analysing a run"). */
#define IBV_BEATS_COLUMNS                                                                          \
  "beat\tt_start\tt_end\tP_ao_min_mmHg\tP_ao_max_mmHg\tP_ao_mean_mmHg\tP_lv_max_mmHg\tQ_peak_ml_s" \
  "\tforward_ml\treverse_ml\tnet_ml\tregurgitant_fraction"
/* The columns of PREFIX_beats_detail.tsv: the valve events of each beat. */
#define IBV_BEATS_DETAIL_COLUMNS \
  "beat\tpartial\tt_open\tt_close\tq_threshold_ml_s\tdp_forward_mmHg\tclosing_ml\tleakage_ml"

/* ---- primary routines ---- */

/* Defaults: cycle 0.8 s, threshold 5% of peak, closing window 0.1 s. */
void ibv_beats_defaults(ibv_beats_opts *o);

/* Read a _bc.dat file. Skips blank and '#' lines; every other line must hold
 * five finite numbers with t strictly increasing, else IBV_EINPUT with
 * "PATH:LINE: ..."; fewer than two rows is IBV_EINPUT too. A last line
 * without its newline (a run appending to the file) is ignored and
 * tr->dropped_tail set. An unopenable file is IBV_EINPUT. On failure *tr is
 * empty (nothing to free). */
int ibv_beats_read(ibv_trace *tr, const char *path, ibv_err *err);

/* Free the arrays of a trace (a zeroed trace is fine). */
void ibv_beats_trace_free(ibv_trace *tr);

/* The beats of a trace: *beats (malloc'd, the caller frees) holds *n_beats
 * entries, the beats from the one holding t[0] to the one holding t[n-1]
 * (a last row exactly at a boundary k T opens no empty beat). IBV_EINPUT for
 * bad options or a trace that is not increasing, IBV_ENOMEM. */
int ibv_beats_compute(const ibv_trace *tr, const ibv_beats_opts *o, ibv_beat **beats, size_t *n_beats, ibv_err *err);

/* ---- the eight frames of a beat (the slice views of ibvalve frames) ---- */

/* How ibv_beats_pick_frames picked. */
enum {
  IBV_PICK_FLOW = 0,       /* from the flow, the last frame "just closed" */
  IBV_PICK_EVEN = 1,       /* the valve does not open in the beat: eight evenly spaced frames */
  IBV_PICK_UNFINISHED = 2  /* from the flow, but the closing back-flow (or the closed valve's
                              ringing) still has |Q| >= the threshold at the beat's last frame:
                              the last frame is the end of the beat, not a closed valve */
};

/* The eight frames of beat [t0, t1) that the slice views show, picked from the frames' times t
 * (s, increasing) and flux Q (ml/s), n frames in all. With Q_pk the largest Q in the beat, at
 * frame i_pk, and the threshold q = 0.05 Q_pk: t_open the first frame of the run of Q > q around
 * i_pk, t_close the first frame after it with Q <= q, and the closing back-flow's minimum the
 * smallest Q within 0.15 s after t_close (in the beat); then
 *   pick[0] closed        (t_b + t_open) / 2, t_b the beat's first frame
 *   pick[1] unloading     t_open - (t_open - t_b) / 8
 *   pick[2] opening       t_open
 *   pick[3] just open     (t_open + t_peak) / 2
 *   pick[4] peak flow     t_peak
 *   pick[5] decelerating  (t_peak + t_close) / 2
 *   pick[6] closing       t_close
 *   pick[7] just closed   the first frame after the back-flow's minimum with |Q| < q (the
 *                         beat's last frame if none: IBV_PICK_UNFINISHED)
 * each the nearest frame, made increasing. If Q_pk <= 0 or the peak is the beat's first or last
 * frame, eight evenly spaced frames of the beat (IBV_PICK_EVEN). Returns the IBV_PICK_ value, or
 * -1 if no frame lies in the beat. */
int ibv_beats_pick_frames(const double *t, const double *Q, long n, double t0, double t1, int pick[8]);

/* ---- output ---- */

/* Write PREFIX_beats.tsv: the header line IBV_BEATS_COLUMNS, then one row per
 * beat (numbers with %.6g or more digits). IBV_EIO if it cannot be written. */
int ibv_beats_write_tsv(const char *path, const ibv_beat *b, size_t n, ibv_err *err);

/* Write the detail file: IBV_BEATS_DETAIL_COLUMNS, NaN written as "nan". */
int ibv_beats_write_detail_tsv(const char *path, const ibv_beat *b, size_t n, ibv_err *err);

/* Print the two human-readable tables (volumes and pressures; valve events). */
void ibv_beats_print(FILE *out, const ibv_beat *b, size_t n);
#endif
