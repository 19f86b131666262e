/* lambda_fit.h -- the exponential rates lambda_c, lambda_r of the collagen law
 * fitted to May-Newman et al.'s strip-biaxial data (paper, "Setting the
 * constitutive law"; model.md §C6).
 *
 * The paper fits sigma(E) = A (exp(lambda E) - 1) to the stress-strain points
 * of specimen P35 (May-Newman et al. 2009, Fig. 4) by nonlinear least
 * squares (Matlab's fit), separately for the circumferential and the radial
 * curve, and uses the rates lambda_c = 57.46, lambda_r = 22.40; the authors'
 * fitting script first replaces the first point of each curve by
 * (E, sigma) = (0, 0) (model.md §C6). The data are
 * verify/data/may_newman_2009_P35_digitized.txt (stretch, stress in Pa; E =
 * stretch - 1).
 *
 * ibvalve's fit minimises the same sum of squares
 *
 *     RSS(A, lambda) = sum_i (sigma_i - A (exp(lambda E_i) - 1))^2
 *
 * by variable projection: for fixed lambda the best A is linear least squares,
 * A(lambda) = sum sigma_i phi_i / sum phi_i^2 with phi_i = exp(lambda E_i) - 1,
 * and RSS(A(lambda), lambda) is minimised over lambda by a grid scan
 * followed by golden-section refinement to a relative bracket of 1e-12. This
 * finds the global minimum over the scanned range; it does not depend on a
 * starting guess, as an iterative fit does. A minimum at either end of the
 * range is refused (IBV_ESOLVE, the fit still written to *out): the true
 * minimum may lie outside it. */
#ifndef IBV_LAMBDA_FIT_H
#define IBV_LAMBDA_FIT_H
#include "base/ibv.h"

/* One direction of the digitised data: n points, E = stretch - 1, stress in
 * Pa, as read from the file (the first point not yet replaced). */
typedef struct ibv_stress_curve {
  int n;
  double E[64], stress[64];
} ibv_stress_curve;

/* Read the radial and circumferential curves of the data file (sections
 * "# --- radial ---" and "# --- circumferential ---", two numbers a line). */
int ibv_may_newman_read(const char *path, ibv_stress_curve *radial, ibv_stress_curve *circ, ibv_err *err);

typedef struct ibv_exp_fit {
  double A;      /* stress scale, units of the stresses (Pa) */
  double lambda; /* exponential rate (dimensionless) */
  double rss;    /* residual sum of squares at the minimum, Pa^2 */
  double rms;    /* sqrt(rss / n), Pa */
  double r2;     /* 1 - rss / sum (sigma - mean sigma)^2 */
  int n;         /* points fitted */
} ibv_exp_fit;

/* Fit sigma = A (exp(lambda E) - 1) to the n points (E_i, s_i), lambda in
 * [lambda_lo, lambda_hi] (> 0). zero_first = 1 replaces the first point by
 * (0, 0) as the paper's fit does. */
int ibv_exp_fit_rate(const double *E, const double *s, int n, int zero_first, double lambda_lo, double lambda_hi,
                     ibv_exp_fit *out, ibv_err *err);

/* RSS of the best A at a given lambda (the profile the fit minimises), with
 * that A in *A (may be NULL). Same zero_first convention. */
double ibv_exp_fit_profile(const double *E, const double *s, int n, int zero_first, double lambda, double *A);
#endif
