/* orifice.c -- the geometric orifice area, the free-edge slack and the prolapse depth
 * (definitions in orifice.h). */
#include "cardio/orifice.h"

#include <math.h>

static int all_finite(const double *X, size_t n, ibv_err *err, const char *what) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(X[i]))
      return ibv_fail(err, IBV_EINPUT, "%s: coordinate %zu of vertex %zu is not finite", what, i % 3, i / 3);
  return IBV_OK;
}

double ibv_polygon_area(const double *xy, size_t n, size_t stride) {
  if (n < 3) return 0;
  /* about the first point: the same sum, less rounding for a polygon far from the origin */
  double x0 = xy[0], y0 = xy[1], s = 0;
  for (size_t i = 1; i + 1 < n; i++) {
    const double *a = xy + i * stride, *b = xy + (i + 1) * stride;
    s += (a[0] - x0) * (b[1] - y0) - (b[0] - x0) * (a[1] - y0);
  }
  return 0.5 * s;
}

int ibv_orifice_area(const double *X, int N, int K, double *orifice, double *annulus, ibv_err *err) {
  if (!X || !orifice || !annulus) return ibv_fail(err, IBV_EINPUT, "orifice: no positions or no output given");
  if (N < 3 || K < 2)
    return ibv_fail(err, IBV_EINPUT, "orifice: a leaflet mesh of %d columns and %d rows; expected N >= 3, K >= 2", N,
                    K);
  if (all_finite(X, 3 * (size_t)N * (size_t)K, err, "orifice")) return IBV_EINPUT;
  double a = ibv_polygon_area(X, (size_t)N, 3);
  double f = ibv_polygon_area(X + 3 * (size_t)N * (size_t)(K - 1), (size_t)N, 3);
  if (!(fabs(a) > 0)) return ibv_fail(err, IBV_EINPUT, "orifice: the annulus (row 0) has zero projected area");
  *annulus = fabs(a);
  *orifice = a > 0 ? f : -f;
  return IBV_OK;
}

int ibv_free_edge_slack(const double *X, int N, int K, double length[3], double slack[3], ibv_err *err) {
  if (!X || !length || !slack) return ibv_fail(err, IBV_EINPUT, "free edge: no positions or no output given");
  if (N < 6 || N % 3 || K < 2)
    return ibv_fail(err, IBV_EINPUT,
                    "free edge: a leaflet mesh of %d columns and %d rows; expected N >= 6, a multiple of 3, K >= 2", N, K);
  const double *edge = X + 3 * (size_t)N * (size_t)(K - 1); /* row K - 1 */
  for (size_t i = 0; i < 3 * (size_t)N; i++)
    if (!isfinite(edge[i]))
      return ibv_fail(err, IBV_EINPUT, "free edge: coordinate %zu of free-edge vertex %zu is not finite", i % 3, i / 3);
  const int m = N / 3;
  for (int l = 0; l < 3; l++) {
    const double *a = edge + 3 * (size_t)(l * m), *b = edge + 3 * (size_t)(((l + 1) * m) % N);
    double L = 0, r2min = INFINITY;
    int c = l * m + 1;
    for (int j = l * m; j < (l + 1) * m; j++) {
      const double *p = edge + 3 * (size_t)j, *q = edge + 3 * (size_t)((j + 1) % N);
      L += ibv_dist3(p, q);
      double r2 = q[0] * q[0] + q[1] * q[1];
      if (j + 1 < (l + 1) * m && r2 < r2min) r2min = r2, c = j + 1; /* interior vertices only */
    }
    const double *pc = edge + 3 * (size_t)c, C = ibv_dist3(a, pc) + ibv_dist3(pc, b);
    if (!(C > 0)) return ibv_fail(err, IBV_EINPUT, "free edge: leaflet %d's commissures and centre coincide", l);
    length[l] = L;
    slack[l] = L / C - 1;
  }
  return IBV_OK;
}

int ibv_prolapse_depth(const double *X, int N, int K, double *depth, double *annulus_z, ibv_err *err) {
  if (!X || !depth) return ibv_fail(err, IBV_EINPUT, "prolapse: no positions or no output given");
  if (N < 3 || K < 2)
    return ibv_fail(err, IBV_EINPUT, "prolapse: a leaflet mesh of %d columns and %d rows; expected N >= 3, K >= 2", N,
                    K);
  if (all_finite(X, 3 * (size_t)N * (size_t)K, err, "prolapse")) return IBV_EINPUT;
  double za = INFINITY, zb = INFINITY;
  for (size_t i = 0; i < (size_t)N * (size_t)K; i++) {
    double z = X[3 * i + 2];
    if (i < (size_t)N) za = fmin(za, z);
    else zb = fmin(zb, z);
  }
  *depth = za - zb;
  if (annulus_z) *annulus_z = za;
  return IBV_OK;
}
