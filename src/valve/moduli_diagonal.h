/* moduli_diagonal.h -- the second tangent-modulus estimator: the one in the
 * authors' code at the commit of the published model (model.md §C12:
 * estimate_tangent_modulus_aortic_with_reference.m), kept so the paper's
 * side-by-side table can show both (model.md §C12).
 *
 * The paper's 1.43e8 / 5.75e6 dyn/cm^2 follow the estimator of
 * constitutive.h (ibv_tangent_moduli). That estimator differs in two
 * ways, and gives 7.66e7 / 3.51e6 on the same valve (model.md §C12):
 *   - only unknown points (j,k) are visited (Dirichlet points get no value);
 *   - the cross length of the circumferential link to (j+-1,k) is half the
 *     sum of the distances from X(j,k) to the diagonal points (j+-1,k+-1)
 *     that exist (radial link to (j,k+-1): to (j+-1,k+-1)), instead of to
 *     (j,k+-1) (radial: (j+-1,k)).
 * Each point's value is the mean over its links; the means are over the
 * visited points with a value != 0. */
#ifndef IBV_MODULI_DIAGONAL_H
#define IBV_MODULI_DIAGONAL_H
#include "valve/constitutive.h"

int ibv_tangent_moduli_diagonal(const ibv_leaflet *ref, double thickness, ibv_moduli *out, ibv_err *err);
#endif
