/* forces.h -- elastic forces and energy of a structure (structure.h).
 *
 * Energy  E(X) = sum_springs e_law(L) + sum_targets (kappa_t/2) |X_target - X|^2,
 * with L = |X_slave - X_master| and, per law (E = L/R - 1),
 *   linear       e = (kappa/2) (L - R)^2,                    tau = kappa (L - R)
 *   exponential  e = kappa [ (R/lambda)(e^{lambda E} - 1) - (L - R) ] for E >= 0,
 *                e = 0 for E < 0,                            tau = de/dL.
 * The force is F = -dE/dX: on the master vertex tau D/|D| with
 * D = X_slave - X_master, the opposite on the slave (model.md §S3), and
 * kappa_t (X_target - X) at a target. Spring forces sum to zero exactly in
 * exact arithmetic. A spring of length 0 exerts no force (its direction is
 * undefined). Units: dyn, erg. (For a 2-D problem on a z-slab a force here is
 * the force per unit depth times the depth a marker stands for: ibstep.h.) */
#ifndef IBV_FORCES_H
#define IBV_FORCES_H
#include <stddef.h>

#include "ib/structure.h"

/* Tension tau(L) (dyn) and stored energy e(L) (erg) of one spring with the
 * exponential rate lambda (ignored by the linear law) ... */
double ibv_spring_tension_rate(int law, double kappa, double rest, double lambda, double L);
double ibv_spring_energy_rate(int law, double kappa, double rest, double lambda, double L);
/* ... and with the standard rates IBV_LAMBDA_CIRC / IBV_LAMBDA_RADIAL.
 * ibv_structure_forces uses the structure's own rates. */
double ibv_spring_tension(int law, double kappa, double rest, double L);
double ibv_spring_energy(int law, double kappa, double rest, double L);

/* F (n x 3, overwritten) = -dE/dX at positions X (n x 3); *energy = E if
 * energy is not NULL. Springs only, targets only, or both (flags). */
enum { IBV_FORCE_SPRINGS = 1, IBV_FORCE_TARGETS = 2, IBV_FORCE_ALL = 3 };
int ibv_structure_forces(const ibv_structure *s, const double *X, int which, double *F, double *energy, ibv_err *err);

/* The spring with the largest |L/R - 1| at X (for diagnostics); -1 if none. A spring of
 * rest length 0 ranks by its length L (cm) instead, and *strain then holds that length. */
long ibv_structure_worst_spring(const ibv_structure *s, const double *X, double *strain);
#endif
