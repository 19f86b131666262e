/* static_load.h -- the designed valve, closed, under another pressure: a quasi-static
 * diagnostic of the constitutive law (model.md §C16, on §C3 and §C6; not a step of the paper's
 * construction).
 *
 * The design (valve.h) fixes every link's rest length R and law so that the loaded
 * configuration X* is in equilibrium at the design pressure p* (60 mmHg): the residual of
 * the collagen law at X* is round-off (constitutive.h). Here the same links carry another
 * uniform pressure p on the same side, with the same boundary (the annulus row and the
 * commissure columns held, the free edge free, no contact: the leaflets may pass through
 * each other as in the design solve). The equilibrium
 *
 *   F(X; p) = p0 m (A x B) + sum over links g(|Y - X|) (Y - X)/|Y - X| = 0,  p0 = -p
 *
 * (equilibrium.h's sign convention, model.md §C3: the load p > 0 enters as p0 = -p)
 *
 * is solved by Newton (newton.h) with continuation in p: from X* at p*, in steps of the
 * pressure ratio r <= 1.25, each starting from the last converged positions; a step whose
 * Newton solve fails is retried with half the step in log p (a converged one lets the next
 * grow by 3/2), down to r = 1.002, below which there is taken to be no equilibrium on the
 * way (a sheet without contact may have none: it can fold). What comes out is how far the law
 * lets the closed leaflets move when the diastolic load is not the design load: a law that
 * is stiff below the design strain (the linear law, half the exponential rates) holds
 * shorter leaflets at a low pressure, with less free edge to reach across the centre;
 * a law that is soft above it lets the bellies sag at a high pressure.
 *
 * The shape measures of one static solution (the slack and the prolapse depth of the
 * FSI frames, orifice.h, apply to X too: the mesh layout is the same):
 *   strain_circ, strain_radial   mean of L/R - 1 over the used links of each family
 *   free_edge                    mean over the three leaflets of the free edge's length, cm
 *   centre_reach                 mean over the leaflets of how far the free edge's midpoint
 *                                (column l N_each + N_each/2, row K-1) has passed the axis,
 *                                measured in the plane z = 0 along the direction from the
 *                                leaflet's annulus midpoint to the axis, cm: > 0 past the
 *                                axis (the leaflets overlap there), < 0 a gap at the centre.
 * Units: cm, mmHg at the interface (converted once with IBV_MMHG), dyn inside. */
#ifndef IBV_STATIC_LOAD_H
#define IBV_STATIC_LOAD_H
#include "valve/leaflet.h"
#include "valve/newton.h"

typedef struct ibv_static_shape {
  double strain_circ, strain_radial; /* means over the used links */
  double free_edge;                  /* cm */
  double centre_reach;               /* cm */
} ibv_static_shape;

/* out = a copy of ref (the design's reference leaflet: loaded positions, collagen-law links,
 * its pressure the design's, p* = -ref->pressure / IBV_MMHG > 0) in equilibrium under
 * pressure_mmHg (> 0, <= 1000), by continuation from ref's positions. o: Newton's options for
 * every step; *newton_steps (may be NULL) receives the total Newton iterations. IBV_EINPUT for a
 * pressure out of range or a ref without a load; a Newton failure is IBV_ESOLVE with the
 * pressure it failed at. On failure out holds nothing. */
int ibv_static_load(ibv_leaflet *out, const ibv_leaflet *ref, double pressure_mmHg, const ibv_newton_opts *o,
                    int *newton_steps, ibv_err *err);

/* The shape measures above of a leaflet mesh whose links carry rest lengths (a reference or
 * one of its static solutions). */
void ibv_static_shape_measure(const ibv_leaflet *lf, ibv_static_shape *s);
#endif
