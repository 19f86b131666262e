/* orifice.h -- the geometric orifice area of the valve: the open area inside the free edges,
 * seen along the axis (the opening metric of the FSI results, model.md §S12; the leaflet mesh: §C1, §C8, §C13),
 * and the closed valve's shape: the free edges' slack and the prolapse.
 *
 * Definition. The leaflet mesh of one layer has N columns around the valve (j periodic, the
 * commissures at j = 0, N/3, 2N/3) and K rows from the annulus (k = 0) to the free edge
 * (k = K - 1), vertex (j, k) at index k N + j (frames.h, /mesh/leaflet). Project every vertex
 * on the plane z = 0, (x, y, z) -> (x, y). The free edges of the three leaflets, joined at the
 * commissures, are the closed polygon F = (X(0, K-1), X(1, K-1), ..., X(N-1, K-1)); the
 * annulus is the closed polygon A of row 0. The orifice area is
 *     A_o = s * sum_j (x_j y_{j+1} - x_{j+1} y_j) / 2    over the polygon F,
 * with s = +1 or -1 the sign that makes the same sum over A positive: the integral over the
 * plane of the winding number of F about each point, counted in the annulus's sense. Where F
 * is a simple curve (an open valve) it is the area of the region F bounds: the area inside
 * the annulus not covered by the leaflets' projection, as long as no leaflet's belly reaches
 * inside its own free edge. A closed valve's free edges run from the commissures to the centre
 * and back, so A_o -> 0; where coapting leaflets cross in projection, the crossed lobes have
 * winding number -1 and A_o may be slightly negative (it is reported as it is, not clipped).
 * The annulus area |sum over A| / 2 gives the open fraction A_o / A_annulus.
 *
 * Free-edge slack (the closed valve's shape, in 3-D, not projected). Leaflet l's free edge
 * runs over the columns j = l N/3 ... (l + 1) N/3 (the next commissure, mod N) of row K - 1;
 * its length is L_l = sum |X_{j+1} - X_j| over those pieces. Let c be its vertex nearest the
 * axis (smallest x^2 + y^2; the centre of a closed valve, where the three edges meet). The
 * shortest path from commissure to commissure through c is the two straight pieces
 * C_l = |X_{lN/3} - X_c| + |X_c - X_{(l+1)N/3}|, and the slack is
 *     s_l = L_l / C_l - 1   (>= 0; 0 for a straight, taut edge to the centre).
 * A free edge with more material than the straight path bows or folds: on a closed valve a
 * large slack means edges that do not run straight to the centre (a hole there, or a buckle).
 *
 * Prolapse. The annulus's lowest point z_a = min_j z(j, 0); the leaflets' lowest point z_b,
 * the minimum of z over rows k >= 1. The prolapse depth is z_a - z_b: > 0 when a belly sags
 * below the lowest point of the annulus (the paper's prolapse), < 0 (the distance it stays
 * above) otherwise; the axis z points downstream, from the ventricle to the aorta. */
#ifndef IBV_ORIFICE_H
#define IBV_ORIFICE_H
#include <stddef.h>

#include "base/ibv.h"

/* Signed area of the closed polygon of n points (x, y) = (xy[i * stride], xy[i * stride + 1]),
 * the shoelace sum: positive for counter-clockwise points; 0 for n < 3. */
double ibv_polygon_area(const double *xy, size_t n, size_t stride);

/* The orifice area A_o and the annulus area of one layer's mesh X (N K points (x, y, z),
 * row-major as above), by the definition above, cm^2. IBV_EINPUT for N < 3, K < 2, NULL
 * pointers, a non-finite coordinate or an annulus of zero area. */
int ibv_orifice_area(const double *X, int N, int K, double *orifice, double *annulus, ibv_err *err);

/* The free edges' lengths L_l (cm) and slacks s_l of the three leaflets (definition above), of
 * one layer's mesh X as for ibv_orifice_area. IBV_EINPUT for N not a multiple of 3 or < 6,
 * K < 2, NULL pointers, a non-finite coordinate, or a leaflet whose straight path has zero
 * length. */
int ibv_free_edge_slack(const double *X, int N, int K, double length[3], double slack[3], ibv_err *err);

/* The prolapse depth z_a - z_b (cm; definition above) of one layer's mesh X, and z_a itself
 * into *annulus_z unless that is NULL (the level a figure draws the depth against). IBV_EINPUT
 * for N < 3, K < 2, NULL X or depth, or a non-finite coordinate. */
int ibv_prolapse_depth(const double *X, int N, int K, double *depth, double *annulus_z, ibv_err *err);
#endif
