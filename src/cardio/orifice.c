/* orifice.c -- the geometric orifice area (definition in orifice.h). */
#include "cardio/orifice.h"

#include <math.h>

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
  for (size_t i = 0; i < 3 * (size_t)N * (size_t)K; i++)
    if (!isfinite(X[i]))
      return ibv_fail(err, IBV_EINPUT, "orifice: coordinate %zu of vertex %zu is not finite", i % 3, i / 3);
  double a = ibv_polygon_area(X, (size_t)N, 3);
  double f = ibv_polygon_area(X + 3 * (size_t)N * (size_t)(K - 1), (size_t)N, 3);
  if (!(fabs(a) > 0)) return ibv_fail(err, IBV_EINPUT, "orifice: the annulus (row 0) has zero projected area");
  *annulus = fabs(a);
  *orifice = a > 0 ? f : -f;
  return IBV_OK;
}
