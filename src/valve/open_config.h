/* open_config.h -- the zero-pressure open configuration of the valve
 * (paper, "Summary of construction"; model.md §C7).
 *
 * The reference configuration (constitutive.h) knows the rest length R of
 * every link but not where the unloaded leaflets sit. The paper finds an open
 * configuration by an equilibrium solve at zero pressure with the collagen law
 * and with the free edge held:
 *
 *   1. Re-lay every radial fibre of leaflet m (first column j0 = m N_each) as a
 *      straight ray: with the commissure tips Cp = X(j0, K-1), Cn = X(j0 + N_each, K-1)
 *      of the loaded configuration, for the interior columns j = j0 + i,
 *      i = 1 .. N_each-1, and rows k = 1 .. K-1,
 *         q = (1 - i/N_each) Cp + (i/N_each) Cn     (a point on the chord Cp-Cn)
 *         t = (q - X(j,0)) / |q - X(j,0)|
 *         X(j,k) = X(j,0) + (1 + E_r) (R_v(j,0) + ... + R_v(j,k-1)) t,
 *      so every radial link sits at strain E_r, its loaded strain.
 *   2. Make the free-edge row k = K-1 Dirichlet (at its new positions).
 *   3. Newton-solve F = 0 (equilibrium.h) at p0 = 0 with the collagen law; the
 *      free edge pulls the leaflet open against the radial pre-stretch.
 *   4. For the structure (valve_structure.h) the free edge is released again: only the
 *      annulus and commissure columns stay Dirichlet. There is no re-solve
 *      (the paper writes the held equilibrium as the FSI initial condition). */
#ifndef IBV_OPEN_CONFIG_H
#define IBV_OPEN_CONFIG_H
#include "valve/leaflet.h"
#include "valve/newton.h"

/* open = copy of ref (same links) re-laid by steps 1-2 with stretch = 1 + E_r,
 * at pressure 0. The annulus and commissure columns keep their positions. */
int ibv_open_layout(ibv_leaflet *open, const ibv_leaflet *ref, double stretch, ibv_err *err);

/* Steps 1-3: layout, then Newton (opts o, history in rep). */
int ibv_open_configuration(ibv_leaflet *open, const ibv_leaflet *ref, double stretch, const ibv_newton_opts *o,
                           ibv_newton_report *rep, ibv_err *err);

/* Step 4: the free edge becomes free again except the commissure tips. */
void ibv_open_release_free_edge(ibv_leaflet *open);
#endif
