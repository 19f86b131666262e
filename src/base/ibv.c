/* ibv.c -- the error record and the clock of ibv.h. */
#include "base/ibv.h"

#include <malloc.h>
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
  int ok = mallopt(M_MMAP_MAX, 0);                /* large blocks from the heap too ... */
  ok = mallopt(M_TRIM_THRESHOLD, 1 << 30) && ok;  /* ... and keep up to 1 GiB of it freed */
  return ok;
}

double ibv_wall(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
