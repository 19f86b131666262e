/* constitutive.h -- the reference configuration and the collagen-like
 * constitutive law of the leaflets, and the tangent-modulus estimate
 * (paper, "Setting the constitutive law" and "The constitutive law";
 * model.md §C6, §C12, §C14).
 *
 * The loaded configuration (loaded.h) gives every used link a length L and a
 * link force f = du S(L) (circumferential) or du T(L) (radial), in dyn. The
 * paper prescribes the strain E of every link in the loaded state, E_c = 0.15
 * circumferentially and E_r = 0.54 radially, which fixes the rest length
 *
 *     R = L / (1 + E),
 *
 * and then picks the stiffness of each link so that the new law gives the same
 * force at that strain:
 *
 *     exponential (paper):   tau(E) = kappa (exp(lambda E) - 1),  E >= 0;  0 for E < 0,
 *                            kappa  = f / (exp(lambda E) - 1)
 *     linear, no compression tau(E) = kappa E,  E >= 0;  0 for E < 0,
 *                            kappa  = f / E
 *
 * with E = L/R - 1 the current strain, lambda_c = 57.456509400487398 and
 * lambda_r = 22.397200094241359 (fits to May-Newman's data). kappa is a force
 * (dyn): there is no further scaling by du. Because every link force is
 * unchanged, the loaded configuration is still an equilibrium of the new law
 * at the design pressure, up to round-off (checked in verify/design_constitutive).
 *
 * Tangent moduli (model.md §C12: the authors' later estimator, which gives the
 * paper's 1.43e8 / 5.75e6 dyn/cm^2): at every grid point (j,k), Dirichlet
 * points included,
 *
 *     sigma_c(j,k) = mean over the two circumferential links at (j,k) of
 *                    (dtau/dE) / (l_c h),  l_c = sum over the radial neighbours
 *                    (j,k+-1) that exist of |X(j,k) - X(j,k+-1)| / 2,
 *     sigma_r(j,k) = the same with the radial links and
 *                    l_r = sum over (j+-1,k) of |X(j,k) - X(j+-1,k)| / 2,
 *
 * h = 0.044 cm the leaflet thickness. A link between two Dirichlet points has
 * no law: it adds 0 to the sum but counts in the mean (as in that estimator, where it
 * is a skipped NaN). The reported moduli are the means over the grid points
 * where sigma != 0. dtau/dE = kappa lambda exp(lambda E) (exponential) or
 * kappa (linear). */
#ifndef IBV_CONSTITUTIVE_H
#define IBV_CONSTITUTIVE_H
#include "ib/structure.h"
#include "valve/leaflet.h"
#include "valve/loaded.h"

/* The standard rates lambda_c, lambda_r are IBV_LAMBDA_CIRC and
 * IBV_LAMBDA_RADIAL (ib/structure.h): the rates of the exponential springs
 * the valve's links become in the immersed structure. */

/* The constitutive law of a design: the paper's law or one of its variants
 * (model.md §C14). The links of the leaflet mesh then carry IBV_LINK_EXP or
 * IBV_LINK_LINEAR (leaflet.h). */
typedef struct ibv_constitutive_params {
  int linear;           /* 0: exponential law (paper), 1: linear law with no compression */
  double strain_circ;   /* E_c prescribed in the loaded configuration (0.15) */
  double strain_radial; /* E_r (0.54); the open configuration's stretch is 1 + E_r */
  double lambda_circ;   /* exponential rate lambda_c (57.456509400487398) */
  double lambda_radial; /* exponential rate lambda_r (22.397200094241359) */
  double thickness;     /* leaflet thickness h, cm, of the modulus estimate (0.044) */
} ibv_constitutive_params;

/* The paper's standard law. */
void ibv_constitutive_params_default(ibv_constitutive_params *lp);

/* The named variants of the paper (model.md §C14): "standard", "linear",
 * "half_rate" (lambda / 2), "double_rate" (lambda * 2), "low_strain"
 * (0.10 / 0.36) and "high_strain" (0.20 / 0.72). Unknown name: IBV_EINPUT
 * with the list of names. */
int ibv_constitutive_variant(ibv_constitutive_params *lp, const char *name, ibv_err *err);

/* The variant names, NULL-terminated. */
extern const char *const ibv_constitutive_variant_names[];

/* Positive strains, rates and thickness. */
int ibv_constitutive_params_check(const ibv_constitutive_params *lp, ibv_err *err);

/* Tension tau and dtau/dE of an exponential or linear link at strain E
 * (0 for E < 0 or any other law). */
double ibv_collagen_tension(const ibv_link *link, double E, double *dtau_dE);

/* The reference configuration: ref becomes a copy of loaded (same positions,
 * boundary sets and pressure) in which every used link has the law of lp with
 * R = L/(1 + E) and kappa = f/(exp(lambda E) - 1) (or f/E). */
int ibv_reference_from_loaded(ibv_leaflet *ref, const ibv_leaflet *loaded, const ibv_constitutive_params *lp,
                              ibv_err *err);

/* min/max/mean of kappa over the used circumferential (radial = 0) or radial links. */
ibv_stats ibv_kappa_stats(const ibv_leaflet *ref, int radial);

/* Reference (unstrained) free-edge length of leaflet 0 (sum of R along the
 * free edge, commissure to commissure) and height (sum of R along leaflet 0's
 * centre column), cm. row_below = 1 sums the circumferential rest lengths of
 * the row below the free edge instead: the authors' code's quirk (model.md §C13). */
double ibv_reference_free_edge(const ibv_leaflet *ref, int row_below);
double ibv_reference_height(const ibv_leaflet *ref);

typedef struct ibv_moduli {
  double circ_mean, radial_mean; /* dyn/cm^2, over points with sigma != 0 */
  double ratio;                  /* circ_mean / radial_mean */
  long circ_count, radial_count; /* points with sigma != 0 */
} ibv_moduli;

/* Tangent moduli of ref at its current positions (model.md §C12).
 * sigma_c, sigma_r (N*K each, may be NULL) receive the per-point values. */
int ibv_tangent_moduli(const ibv_leaflet *ref, double thickness, double *sigma_c, double *sigma_r, ibv_moduli *out,
                       ibv_err *err);
#endif
