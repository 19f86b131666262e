/* args.c -- option values of the ibvalve commands (args.h). */
#include "args.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

int arg_int(const char *cmd, const char *opt, const char *s, int *v) {
  char *end;
  errno = 0;
  long x = strtol(s, &end, 10);
  if (errno || *end || end == s || x < -2147483647L || x > 2147483647L) {
    fprintf(stderr, "ibvalve %s: command line: %s '%s': expected an integer\n", cmd, opt, s);
    return 1;
  }
  *v = (int)x;
  return 0;
}

int arg_number(const char *cmd, const char *opt, const char *s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  if (errno || *end || end == s) {
    fprintf(stderr, "ibvalve %s: command line: %s '%s': expected a number\n", cmd, opt, s);
    return 1;
  }
  return 0;
}
