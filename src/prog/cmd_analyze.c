/* cmd_analyze.c -- `ibvalve analyze`: the per-beat table of a run's _bc.dat.
 *
 * Reads PREFIX_bc.dat (the trace `ibvalve fsi` writes), computes beats.h's
 * per-beat quantities, prints them as two tables with the paper's fine-grid
 * values beside them, and writes
 *   PREFIX_beats.tsv         the per-beat columns (IBV_BEATS_COLUMNS);
 *   PREFIX_beats_detail.tsv  opening and closing times, threshold, forward
 *                            pressure difference, closing volume and leakage.
 * Bad input (an unreadable or malformed file, bad options) exits with 2 and
 * writes nothing; a file that cannot be written exits with 1. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cardio/beats.h"
#include "commands.h"

/* The paper's fine-grid values after the first cardiac cycle (convergence
 * appendix of the seed text): "the fine resolution has aortic minimum and
 * maximum pressures of 75-79 and 119-121 mmHg, respectively. The total flow
 * per cycle ranges from 70.7 to 75.5 ml." */
static const double PAPER_PAO_MIN[2] = {75, 79}, PAPER_PAO_MAX[2] = {119, 121}, PAPER_NET[2] = {70.7, 75.5};

static void usage_analyze(FILE *out) {
  fprintf(out,
          "usage: ibvalve analyze PREFIX_bc.dat [options]\n"
          "\n"
          "Per-beat analysis of a run's pressure and flow trace (the _bc.dat of `ibvalve fsi`).\n"
          "Beat k spans [k T, (k+1) T). Volumes are exact integrals of the piecewise-linear\n"
          "trace (trapezoids split at beat boundaries and at zero crossings of Q):\n"
          "forward = int max(Q,0) dt, reverse = int max(-Q,0) dt, net = forward - reverse,\n"
          "regurgitant fraction = reverse / forward (0 without forward flow). A beat the trace\n"
          "covers only in part is marked partial, with its actual t_start and t_end.\n"
          "Valve events: t_open / t_close are the upward / downward crossings of Q through the\n"
          "threshold (default 5%% of the beat's peak Q) around the largest Q (not the first and\n"
          "last crossings); dP_fwd is the mean P_lv - P_ao over [t_open, t_close] (the beat's\n"
          "edges where a crossing is missing); 'closing' is the reverse flow within the closing window after a\n"
          "closure (a beat's t_close, or t = 0), 'leakage' the rest of the reverse flow.\n"
          "\n"
          "  --cycle T            cycle length, s (default 0.8)\n"
          "  --out FILE           the table file (default: PREFIX_beats.tsv for PREFIX_bc.dat,\n"
          "                       else FILE.beats.tsv); the events go to FILE with .tsv\n"
          "                       replaced by _detail.tsv\n"
          "  --q-threshold Q      absolute opening/closing threshold, ml/s (default: 5%% of peak)\n"
          "  --closing-window W   s after a closure counted as closing volume (default 0.1)\n"
          "  --paper              compare every beat with the paper's values, beat 0 and\n"
          "                       partial beats included (without it: the full beats k >= 1)\n"
          "  -q, --quiet          no tables, only the files\n"
          "  -h, --help           this text\n"
          "\n"
          "The paper's values (fine grid, after the first beat; standard valve, normal load):\n"
          "P_ao min 75-79 mmHg, max 119-121 mmHg, 70.7-75.5 ml per beat (compared with net_ml).\n"
          "They are printed below the tables for every full beat k >= 1, as in or out of range;\n"
          "the comparison means something only for the paper's case.\n"
          "\n"
          "Exit status: 0 done, 1 the output could not be written, 2 bad input (nothing written).\n");
}

static int number(const char *opt, const char *s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  if (errno || *end || end == s || !isfinite(*v)) {
    fprintf(stderr, "ibvalve analyze: command line: %s '%s': expected a number\n", opt, s);
    return 1;
  }
  return 0;
}

static const char *in_range(double x, const double r[2]) { return x >= r[0] && x <= r[1] ? "in " : "OUT"; }

static void print_paper(FILE *out, const ibv_beat *b, size_t n, int all) {
  int any = 0;
  for (size_t k = 0; k < n; k++) {
    if (!all && (b[k].beat < 1 || b[k].partial)) continue;
    if (!any)
      fprintf(out,
              "\npaper, fine grid after the first beat: P_ao min %g-%g, max %g-%g mmHg, %g-%g ml per beat\n"
              "%4s %18s %18s %18s\n",
              PAPER_PAO_MIN[0], PAPER_PAO_MIN[1], PAPER_PAO_MAX[0], PAPER_PAO_MAX[1], PAPER_NET[0], PAPER_NET[1],
              "beat", "P_ao_min (mmHg)", "P_ao_max (mmHg)", "net (ml)");
    any = 1;
    fprintf(out, "%4d %10.2f %s    %10.2f %s    %10.3f %s%s\n", b[k].beat, b[k].P_ao_min,
            in_range(b[k].P_ao_min, PAPER_PAO_MIN), b[k].P_ao_max, in_range(b[k].P_ao_max, PAPER_PAO_MAX), b[k].net,
            in_range(b[k].net, PAPER_NET),
            b[k].partial    ? "  (partial beat)"
            : b[k].beat < 1 ? "  (first beat)"
                            : "");
  }
  if (!any && !all)
    fprintf(out,
            "\npaper, fine grid after the first beat: P_ao min %g-%g, max %g-%g mmHg, %g-%g ml per beat\n"
            "(no full beat k >= 1 in this trace yet; --paper compares the beats there are)\n",
            PAPER_PAO_MIN[0], PAPER_PAO_MIN[1], PAPER_PAO_MAX[0], PAPER_PAO_MAX[1], PAPER_NET[0], PAPER_NET[1]);
}

int cmd_analyze(int argc, char **argv) {
  const char *path = NULL, *opt_out = NULL;
  int paper = 0, quiet = 0;
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *val = i + 1 < argc ? argv[i + 1] : NULL;
    int takes =
        !strcmp(a, "--cycle") || !strcmp(a, "--out") || !strcmp(a, "--q-threshold") || !strcmp(a, "--closing-window");
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage_analyze(stdout);
      return 0;
    }
    if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      quiet = 1;
      continue;
    }
    if (!strcmp(a, "--paper")) {
      paper = 1;
      continue;
    }
    if (takes && !val) {
      fprintf(stderr, "ibvalve analyze: command line: %s needs a value (see ibvalve analyze --help)\n", a);
      return 2;
    }
    if (takes) i++;
    if (!strcmp(a, "--out"))
      opt_out = val;
    else if (!strcmp(a, "--cycle")) {
      if (number(a, val, &o.cycle)) return 2;
    } else if (!strcmp(a, "--q-threshold")) {
      if (number(a, val, &o.q_threshold_ml_s)) return 2;
    } else if (!strcmp(a, "--closing-window")) {
      if (number(a, val, &o.closing_window)) return 2;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "ibvalve analyze: command line: unknown option '%s' (see ibvalve analyze --help)\n", a);
      return 2;
    } else if (!path)
      path = a;
    else {
      fprintf(stderr, "ibvalve analyze: command line: more than one trace ('%s', '%s')\n", path, a);
      return 2;
    }
  }
  if (!path) {
    fprintf(stderr, "ibvalve analyze: command line: no trace given (usage: ibvalve analyze PREFIX_bc.dat)\n");
    return 2;
  }
  /* output names */
  char out[1024], detail[1100];
  size_t len = strlen(path);
  const char *suffix = "_bc.dat";
  size_t sl = strlen(suffix);
  if (opt_out)
    snprintf(out, sizeof out, "%s", opt_out);
  else if (len > sl && !strcmp(path + len - sl, suffix))
    snprintf(out, sizeof out, "%.*s_beats.tsv", (int)(len - sl), path);
  else
    snprintf(out, sizeof out, "%s.beats.tsv", path);
  size_t ol = strlen(out);
  if (ol > 4 && !strcmp(out + ol - 4, ".tsv"))
    snprintf(detail, sizeof detail, "%.*s_detail.tsv", (int)(ol - 4), out);
  else
    snprintf(detail, sizeof detail, "%s_detail.tsv", out);

  ibv_trace tr;
  ibv_err err;
  int rc = ibv_beats_read(&tr, path, &err);
  if (rc) {
    fprintf(stderr, "ibvalve analyze: %s\n", err.msg);
    return rc == IBV_EINPUT ? 2 : 1;
  }
  ibv_beat *b;
  size_t n;
  if ((rc = ibv_beats_compute(&tr, &o, &b, &n, &err))) {
    fprintf(stderr, "ibvalve analyze: %s\n", err.msg);
    ibv_beats_trace_free(&tr);
    return rc == IBV_EINPUT ? 2 : 1;
  }
  if (!quiet) {
    printf("%s: %zu rows, t = %.6f .. %.6f s, cycle %g s, %zu beat%s%s\n", path, tr.n, tr.t[0], tr.t[tr.n - 1], o.cycle,
           n, n == 1 ? "" : "s",
           tr.dropped_tail ? " (an unterminated last line, a run still writing, was ignored)" : "");
    ibv_beats_print(stdout, b, n);
    print_paper(stdout, b, n, paper);
  }
  rc = ibv_beats_write_tsv(out, b, n, &err);
  if (!rc) rc = ibv_beats_write_detail_tsv(detail, b, n, &err);
  if (rc)
    fprintf(stderr, "ibvalve analyze: %s\n", err.msg);
  else if (!quiet)
    printf("\nwrote %s and %s\n", out, detail);
  free(b);
  ibv_beats_trace_free(&tr);
  return rc ? 1 : 0;
}
