/* ibv.c -- the error record, the clock and the norms of ibv.h. */
#include "base/ibv.h"

#include <malloc.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <time.h>

int ibv_fail(ibv_err *err, int code, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
  }
  return code;
}

int ibv_keep_freed_memory(void) {
  int ok = mallopt(M_MMAP_MAX, 0);               /* large blocks from the heap too ... */
  ok = mallopt(M_TRIM_THRESHOLD, 1 << 30) && ok; /* ... and keep up to 1 GiB of it freed */
  return ok;
}

double ibv_wall(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double ibv_norm2(const double *v, long n) {
  double s = 0;
  for (long i = 0; i < n; i++) s += v[i] * v[i];
  return sqrt(s);
}

double ibv_dist3(const double *a, const double *b) {
  double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}
