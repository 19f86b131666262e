/* harness.h -- the verification harness shared by every program in verify/.
 *
 * A verification *case* (e.g. "design-loaded") produces
 *   verify/results/<case>.dat   a table: a '#' header line naming the columns
 *                               (resolution, h or N, error, observed order,
 *                               wall seconds, ...), then one row per run;
 *   one line per checked quantity appended to verify/results/summary.tsv:
 *       case  quantity  measured  bound  PASS|FAIL|INFO  wall_s
 * `make verify` fails when any summary line says FAIL. Benchmarks append
 *       name  value  unit  reference  ratio
 * to verify/results/bench.tsv.
 *
 * The results directory is $IBV_RESULTS (default verify/results). The scale
 * is $SCALE: "ci" (default, fits the CI budget) or "full" (paper scale). */
#ifndef IBV_HARNESS_H
#define IBV_HARNESS_H
#include <stdio.h>

/* Seconds on a monotonic clock. */
double vh_now(void);

/* 1 when SCALE=full, else 0. */
int vh_full_scale(void);

/* Open verify/results/<case_name>.dat for writing and write "# <columns>".
 * Returns NULL (after printing why) if the file cannot be created. */
FILE *vh_table_open(const char *case_name, const char *columns);

/* Record one checked quantity. `bound` is text such as "<= 1e-4" or
 * "2 +- 0.1"; `pass` is the program's own verdict. Prints the line too.
 * A bound that starts with "reported" records a value without asserting
 * anything: its status is INFO, not PASS.
 * A measured value that is not finite (NaN, +-inf) is a FAIL whatever `pass`
 * and `bound` say, INFO lines included: a comparison with NaN is false both
 * ways, so a verdict written as !(e > tol) would otherwise pass it.
 * Returns the recorded verdict (0 for FAIL) so a caller can write
 * ok &= vh_check(...). */
int vh_check(const char *case_name, const char *quantity, double measured, const char *bound, int pass, double wall_s);

/* Record one (resolution, error, wall time) point of a convergence study in
 * verify/results/error_time.tsv ("case resolution error wall_s"), from which
 * `make paper` draws error against run time for every case. */
void vh_error_time(const char *case_name, double resolution, double error, double wall_s);

/* Record one benchmark row (reference 0 means none; ratio = value/reference). */
void vh_bench(const char *name, double value, const char *unit, double reference);

/* Maximum and minimum that propagate NaN: vh_max(e, NAN) is NaN, where
 * fmax(e, NAN) is e (C11 F.10.9.2), which would count a NaN error as zero.
 * Every running norm and monitored extreme in verify/ uses these. */
static inline double vh_max(double a, double b) { return (a != a || a > b) ? a : b; }
static inline double vh_min(double a, double b) { return (a != a || a < b) ? a : b; }

/* Observed order from errors e1 at spacing h1 and e2 at h2. */
double vh_order(double e1, double h1, double e2, double h2);

/* Least-squares slope of log(y) against log(x) over n points. */
double vh_loglog_slope(const double *x, const double *y, int n);
#endif
