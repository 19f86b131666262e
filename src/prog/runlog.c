/* runlog.c -- run record, progress lines, beat summaries and the continued trace of
 * `ibvalve fsi` (runlog.h). */
#include "runlog.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cardio/beats.h"

#ifndef IBV_VERSION
#define IBV_VERSION "unknown"
#endif

const char *runlog_version(void) { return IBV_VERSION[0] ? IBV_VERSION : "unknown"; }

static void now_iso(char *buf, size_t n) {
  time_t t = time(NULL);
  struct tm tm;
  if (!localtime_r(&t, &tm) || !strftime(buf, n, "%Y-%m-%dT%H:%M:%S%z", &tm)) snprintf(buf, n, "unknown");
}

/* The whole of a small text file, or NULL. */
static char *slurp(const char *path) {
  FILE *f = path ? fopen(path, "rb") : NULL;
  if (!f) return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  int c;
  while (buf && (c = fgetc(f)) != EOF) {
    if (n + 2 > cap) {
      char *nb = realloc(buf, cap *= 2);
      if (!nb) {
        free(buf);
        buf = NULL;
        break;
      }
      buf = nb;
    }
    buf[n++] = (char)c;
  }
  fclose(f);
  if (buf) buf[n] = 0;
  return buf;
}

/* The command line, arguments quoted where the shell would need it. */
static void append_command(char *dst, size_t cap, int argc, char **argv) {
  size_t n = strlen(dst);
  for (int i = 0; i < argc && n + 4 < cap; i++) {
    const char *a = argv[i];
    int plain = a[0] != 0;
    for (const char *p = a; *p; p++)
      if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+", *p)) plain = 0;
    if (plain)
      n += (size_t)snprintf(dst + n, cap - n, "%s%s", i ? " " : "", a);
    else {
      n += (size_t)snprintf(dst + n, cap - n, "%s'", i ? " " : "");
      for (const char *p = a; *p && n + 6 < cap; p++)
        n += (size_t)snprintf(dst + n, cap - n, *p == '\'' ? "'\\''" : "%c", *p);
      n += (size_t)snprintf(dst + n, cap - n, "'");
    }
    if (n >= cap) n = cap - 1;
  }
}

static int write_record(const runlog *r, const char *end, ibv_err *err) {
  char tmp[640];
  snprintf(tmp, sizeof tmp, "%s.tmp", r->path);
  FILE *f = fopen(tmp, "w");
  if (!f) return ibv_fail(err, IBV_EIO, "%s: %s", tmp, strerror(errno));
  if (r->previous) fputs(r->previous, f);
  fputs(r->segment, f);
  fputs(end, f);
  int bad = ferror(f);
  if (fclose(f) || bad || rename(tmp, r->path)) {
    remove(tmp);
    return ibv_fail(err, IBV_EIO, "%s: cannot write the run record", r->path);
  }
  return IBV_OK;
}

int runlog_begin(runlog *r, const char *prefix, const char *previous_path, int argc, char **argv,
                 const char *description, long step0, ibv_err *err) {
  memset(r, 0, sizeof *r);
  snprintf(r->path, sizeof r->path, "%s_run.txt", prefix);
  r->previous = slurp(previous_path);
  r->number = 1;
  for (const char *p = r->previous; p && (p = strstr(p, "== segment ")); p++) r->number++;
  size_t cap = 16384 + strlen(description);
  r->segment = malloc(cap);
  if (!r->segment) return ibv_fail(err, IBV_ENOMEM, "run record: out of memory");
  now_iso(r->start, sizeof r->start);
  r->wall0 = ibv_wall();
  r->step0 = step0;
  int n = snprintf(r->segment, cap, "%s== segment %d ==\ncommand:   ibvalve ", r->previous ? "\n" : "", r->number);
  r->segment[n] = 0;
  append_command(r->segment, cap - 1024, argc, argv);
  n = (int)strlen(r->segment);
  snprintf(r->segment + n, cap - (size_t)n, "\nversion:   ibvalve %s\n%sstart:     %s\n", runlog_version(), description,
           r->start);
  return write_record(r, "end:       (running)\n", err);
}

int runlog_end(runlog *r, const char *how, long step, ibv_err *err) {
  char end[512], when[64];
  now_iso(when, sizeof when);
  double el = ibv_wall() - r->wall0;
  long done = step - r->step0;
  snprintf(end, sizeof end, "end:       %s, %s at step %ld\nsteps:     %ld in %.1f s, %.2f steps per second\n", when,
           how, step, done, el, el > 0 ? (double)done / el : 0.0);
  return write_record(r, end, err);
}

void runlog_free(runlog *r) {
  free(r->previous);
  free(r->segment);
  memset(r, 0, sizeof *r);
}

void runlog_progress(FILE *out, const runlog *r, const ibv_fsi_state *st, long steps_total) {
  double el = ibv_wall() - r->wall0;
  long done = st->step - r->step0;
  double rate = el > 0 ? (double)done / el : 0;
  double left = rate > 0 ? (double)(steps_total - st->step) / rate : 0;
  fprintf(out,
          "  step %7ld/%ld  t %.5f s  P_lv %7.2f  P_ao %7.2f mmHg  Q %8.2f ml/s  CFL %.3g  %.1f steps/s  %.0f s "
          "left\n",
          st->step, steps_total, st->t, st->P_lv / IBV_MMHG, st->P_ao / IBV_MMHG, st->Q, st->cfl, rate, left);
}

void runlog_beat_summary(FILE *out, const char *bc_path, int k, double cycle) {
  ibv_trace tr;
  ibv_err err;
  if (ibv_beats_read(&tr, bc_path, &err)) return;
  ibv_beats_opts o;
  ibv_beats_defaults(&o);
  o.cycle = cycle;
  ibv_beat *b = NULL;
  size_t nb = 0;
  if (!ibv_beats_compute(&tr, &o, &b, &nb, &err))
    for (size_t q = 0; q < nb; q++)
      if (b[q].beat == k)
        fprintf(out,
                "  beat %d  t_start %.4f  t_end %.4f  P_ao_min %.2f  P_ao_max %.2f  P_ao_mean %.2f  P_lv_max %.2f "
                "mmHg  Q_peak %.2f ml/s  forward %.3f  reverse %.3f  net %.3f ml  regurgitant_fraction %.4f%s\n",
                b[q].beat, b[q].t_start, b[q].t_end, b[q].P_ao_min, b[q].P_ao_max, b[q].P_ao_mean, b[q].P_lv_max,
                b[q].Q_peak, b[q].forward, b[q].reverse, b[q].net, b[q].regurgitant_fraction,
                b[q].partial ? "  (partial)" : "");
  free(b);
  ibv_beats_trace_free(&tr);
}

int runlog_bc_continue(const char *src, const char *dst, long rows, double t, ibv_err *err) {
  FILE *in = fopen(src, "r");
  if (!in) return ibv_fail(err, IBV_EINPUT, "%s: cannot open the trace to continue (%s)", src, strerror(errno));
  char tmp[640];
  snprintf(tmp, sizeof tmp, "%s.tmp", dst);
  FILE *out = fopen(tmp, "w");
  if (!out) {
    fclose(in);
    return ibv_fail(err, IBV_EIO, "%s: %s", tmp, strerror(errno));
  }
  char *line = NULL, last[64] = "", want[64];
  size_t cap = 0;
  long kept = 0;
  ssize_t len;
  while ((len = getline(&line, &cap, in)) > 0) {
    if (line[len - 1] != '\n') break; /* an unfinished last line */
    const char *p = line + strspn(line, " \t");
    if (*p != '#' && *p != '\n') {
      if (kept == rows) break;
      kept++;
      snprintf(last, sizeof last, "%.*s", (int)strcspn(p, " \t\n"), p);
    }
    fputs(line, out);
  }
  free(line);
  fclose(in);
  int bad = ferror(out);
  bad |= fclose(out) != 0;
  snprintf(want, sizeof want, "%.8f", t);
  int rc = IBV_OK;
  if (kept < rows)
    rc = ibv_fail(err, IBV_EINPUT, "%s holds %ld steps, the checkpoint is at step %ld: not this run's trace", src, kept,
                  rows);
  else if (rows > 0 && strcmp(last, want))
    rc = ibv_fail(err, IBV_EINPUT, "%s: row %ld is at t = %s, the checkpoint at t = %s: not this run's trace", src,
                  rows, last, want);
  else if (bad || rename(tmp, dst))
    rc = ibv_fail(err, IBV_EIO, "%s: cannot write the continued trace", dst);
  if (rc) remove(tmp);
  return rc;
}
