/* runlog.h -- what a long `ibvalve fsi` run records and shows (the run record and progress;
 * the checkpoints themselves are cardio/checkpoint.h):
 *
 *   PREFIX_run.txt   how the data files were made: for each segment of the run (the first
 *                    start and each --restart) the command line, the program version
 *                    (`git describe --always --dirty` at build time, "unknown" outside
 *                    git), grid, dt, kernel, load, structure file and hash, threads, the
 *                    steps it ran, start and end time (local, ISO 8601), how it ended and
 *                    the steps per second. Rewritten (temporary name, then renamed) at the
 *                    start and at the end of each segment; a restart keeps the segments
 *                    before it.
 *   progress         one line per percent of the run: step, simulated time, P_lv, P_ao, Q,
 *                    CFL, steps per second (this segment), time left.
 *   beat summary     at the end of each beat (the first step at or after (k + 1) T, T the
 *                    cycle length 0.8 s), one line with the columns of `ibvalve analyze`
 *                    (cardio/beats.h) for beat k, computed from PREFIX_bc.dat as it stands.
 *   PREFIX_bc.dat    continued on restart: runlog_bc_continue keeps its comment lines and
 *                    its first `step` rows, so a run interrupted after its last checkpoint
 *                    leaves no duplicates. */
#ifndef IBV_PROG_RUNLOG_H
#define IBV_PROG_RUNLOG_H
#include <stdio.h>

#include "base/ibv.h"
#include "cardio/fsi.h"

/* The program's version string (the Makefile's -DIBV_VERSION, else "unknown"). */
const char *runlog_version(void);

typedef struct runlog {
  char path[600]; /* PREFIX_run.txt */
  char *previous; /* the segments before this one (a restart), or NULL */
  char *segment;  /* this segment's description, without its end */
  char start[64]; /* local start time */
  double wall0;   /* ibv_wall() at the start */
  long step0;     /* step the segment starts from */
  int number;     /* 1 for the first segment */
} runlog;

/* Start the record of a segment: argv[0..argc-1] are the command's arguments after
 * "ibvalve" (argv[0] = "fsi"); previous_path (NULL or a file that may not exist) holds the
 * record of the segments before it; description: the lines about grid, dt, ... */
int runlog_begin(runlog *r, const char *prefix, const char *previous_path, int argc, char **argv,
                 const char *description, long step0, ibv_err *err);

/* Rewrite PREFIX_run.txt with the end of the segment: how it ended, the last step. */
int runlog_end(runlog *r, const char *how, long step, ibv_err *err);
void runlog_free(runlog *r);

/* The progress line of fsi state st (steps_total: the run's last step). */
void runlog_progress(FILE *out, const runlog *r, const ibv_fsi_state *st, long steps_total);

/* The one-line summary of beat k (cycle length cycle) from the trace in bc_path;
 * nothing when the trace cannot be read or has no such beat. */
void runlog_beat_summary(FILE *out, const char *bc_path, int k, double cycle);

/* Copy the comment lines and the first `rows` data rows of src into dst (temporary name,
 * then renamed; src and dst may be the same file). IBV_EINPUT if src cannot be read, holds
 * fewer rows, or its row `rows` is not at time t (written %.8f: it is another run's trace). */
int runlog_bc_continue(const char *src, const char *dst, long rows, double t, ibv_err *err);
#endif
