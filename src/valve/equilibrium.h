/* equilibrium.h -- discrete equilibrium of the pressurised leaflets and its
 * analytic Jacobian (paper eq. (equilbrium_eqn_discrete); model.md §C3, §C4).
 *
 * For every unknown point X = X(j,k) the residual is du^2 times the paper's
 * discrete equation (the code convention of the authors):
 *
 *   F(j,k) = p0 m (A x B) + sum over links to neighbours Y of  g(|Y - X|) (Y - X)/|Y - X|
 *
 * with A = X(j+1,k) - X(j-1,k) and B = X(j,k+1) - X(j,k-1), m = 1/4; on the
 * free edge k = K-1, B = X(j,K-1) - X(j,K-2) and m = 1/2 (one-sided in v).
 * p0 = lf->pressure (negative for a load on the outward normal). g(L) is the
 * link force of the link's law, in dyn:
 *   decreasing tension  g = du alpha L^2 / (L^2 + (a du)^2)     (eq. dec_tension)
 *   exponential         g = kappa (exp(lambda (L/R - 1)) - 1), L >= R, else 0
 *   linear              g = kappa (L/R - 1),                    L >= R, else 0
 *
 * Jacobian: for a link force f = g(L) t, t = D/L, D = Y - X, P = t t^T,
 *   df/dY = g'(L) P + (g/L)(I - P) = -df/dX;
 * pressure: d(A x B)/dX(j+1,k) = -[B]x, d/dX(j-1,k) = +[B]x,
 *           d/dX(j,k+1) = +[A]x,   d/dX(j,k-1) = -[A]x  ([v]x w = v x w),
 * columns of Dirichlet points are dropped. At most 5 nonzero 3x3 blocks per
 * block row; the pattern is fixed for a given mesh and boundary set.
 *
 * Unknown vector: 3 entries (x,y,z) per unknown point, ordered as
 * lf->unknown (k outer, j inner). */
#ifndef IBV_EQUILIBRIUM_H
#define IBV_EQUILIBRIUM_H
#include "valve/leaflet.h"

/* Force g(L) of one link and its derivative dg/dL; du is the mesh spacing. */
void ibv_link_force(const ibv_link *link, double du, double L, double *g, double *dg);

/* Residual F (3 per unknown point) of the current positions lf->X. */
void ibv_equilibrium_residual(const ibv_leaflet *lf, double *F);

/* An upper bound on the number of Jacobian triplets ibv_equilibrium_jacobian
 * writes: 12 blocks of 9 per unknown point (free-edge points and blocks of held
 * neighbours write fewer). */
long ibv_equilibrium_nnz(const ibv_leaflet *lf);

/* Jacobian dF/dx at lf->X as triplets (row, col, value), always written in
 * the same order for a given mesh, so a triplet-to-column map can be reused.
 * Duplicate (row, col) pairs are to be summed. Returns the count written. */
long ibv_equilibrium_jacobian(const ibv_leaflet *lf, int *Ti, int *Tj, double *Tx);

/* Link forces g of every circumferential and radial link (0 where unused). */
void ibv_link_forces(const ibv_leaflet *lf, double *g_circ, double *g_radial);
#endif
