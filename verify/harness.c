/* harness.c -- see harness.h. */
#include "harness.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

double vh_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int vh_full_scale(void) {
  const char *s = getenv("SCALE");
  return s && strcmp(s, "full") == 0;
}

static const char *results_dir(void) {
  const char *d = getenv("IBV_RESULTS");
  d = (d && *d) ? d : "verify/results";
  if (mkdir(d, 0777) != 0 && errno != EEXIST) fprintf(stderr, "harness: cannot create %s: %s\n", d, strerror(errno));
  return d;
}

FILE *vh_table_open(const char *case_name, const char *columns) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s.dat", results_dir(), case_name);
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "harness: cannot write %s: %s\n", path, strerror(errno));
    return NULL;
  }
  fprintf(f, "# %s\n", columns);
  return f;
}

static FILE *append(const char *name) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", results_dir(), name);
  FILE *f = fopen(path, "a");
  if (!f) fprintf(stderr, "harness: cannot append to %s: %s\n", path, strerror(errno));
  return f;
}

int vh_check(const char *case_name, const char *quantity, double measured, const char *bound, int pass, double wall_s) {
  /* a value recorded without a bound is information, not a passed check */
  int info = strncmp(bound, "reported", 8) == 0 || strncmp(bound, "(reported", 9) == 0;
  if (!isfinite(measured)) info = 0, pass = 0; /* a non-finite value is never information */
  const char *status = info ? "INFO" : pass ? "PASS" : "FAIL";
  printf("  [%s] %-12s %-34s %-13.6g %-18s %.3fs\n", status, case_name, quantity, measured, bound, wall_s);
  FILE *f = append("summary.tsv");
  if (f) {
    fprintf(f, "%s\t%s\t%.9g\t%s\t%s\t%.3f\n", case_name, quantity, measured, bound, status, wall_s);
    fclose(f);
  }
  return pass;
}

void vh_bench(const char *name, double value, const char *unit, double reference) {
  double ratio = reference != 0 ? value / reference : 0;
  printf("  bench %-40s %12.6g %-10s ref %-10.4g ratio %.3f\n", name, value, unit, reference, ratio);
  FILE *f = append("bench.tsv");
  if (f) {
    fprintf(f, "%s\t%.6g\t%s\t%.6g\t%.4f\n", name, value, unit, reference, ratio);
    fclose(f);
  }
}

void vh_error_time(const char *case_name, double resolution, double error, double wall_s) {
  FILE *f = append("error_time.tsv");
  if (f) {
    fprintf(f, "%s\t%.9g\t%.9g\t%.6f\n", case_name, resolution, error, wall_s);
    fclose(f);
  }
}

double vh_order(double e1, double h1, double e2, double h2) { return log(e1 / e2) / log(h1 / h2); }

double vh_loglog_slope(const double *x, const double *y, int n) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; i++) {
    double lx = log(x[i]), ly = log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}
