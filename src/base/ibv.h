/* ibv.h -- what every part of libibvalve shares: status codes, the error record,
 * constants, the clock and two vector norms.
 *
 * Every library function that can fail returns an int status (IBV_OK on
 * success) and, on failure, writes a one-line human-readable message into the
 * caller's ibv_err. The library never prints to stderr on its own account and
 * never calls exit(); the programs decide what to do with an error.
 * There is no global mutable state anywhere in the library.
 *
 * Units are CGS throughout: cm, g, s, dyn. Pressures given in mmHg are
 * converted once, with IBV_MMHG. */
#ifndef IBV_H
#define IBV_H
#include <stddef.h>

#define IBV_MMHG 1333.22368 /* dyn/cm^2 per mmHg */
#define IBV_PI   3.14159265358979323846

enum ibv_status {
  IBV_OK = 0,
  IBV_EINPUT = 2, /* bad input: file, key, value (exit status 2 of the programs) */
  IBV_ENOMEM = 3, /* allocation failed */
  IBV_EIO = 4,    /* file could not be read or written */
  IBV_ESOLVE = 5, /* a solver did not converge or a factorization failed */
  IBV_EBLOWUP = 6 /* a simulation stopped being finite or stable */
};

typedef struct ibv_err {
  char msg[1024];
} ibv_err;

/* Format a message into err (which may be NULL) and return code. */
int ibv_fail(ibv_err *err, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Ask the C library to keep freed memory for reuse instead of returning
 * it to the system (glibc mallopt). The sparse factorisations allocate and
 * free a hundred megabytes every Newton iteration; by default each
 * allocation is fresh pages that the kernel must zero, which costs as much
 * as the factorisation itself at N = 384. This changes process-wide
 * allocator settings, so only programs call it (once, at start-up), never
 * the library. Returns 1 if the settings were accepted. */
int ibv_keep_freed_memory(void);

/* Wall-clock seconds on a monotonic clock (for the reports). */
double ibv_wall(void);

/* The 2-norm of v[0..n-1], and the distance between two points of R^3. */
double ibv_norm2(const double *v, long n);
double ibv_dist3(const double *a, const double *b);
#endif
