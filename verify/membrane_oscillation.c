/* membrane_oscillation.c -- verification case "membrane-oscillation": a coupled
 * fluid-structure problem with an analytic answer. A circular elastic membrane,
 * perturbed in mode n, oscillates in viscous fluid; its frequency and decay rate
 * are compared with the linear theory derived below.
 *
 * Problem. A closed curve (shapes.h, ibv_shape_curve) of radius R = 1/4 centred in
 * the periodic box [0,1]^2, run as a one-cell-thick slab (ibstep.h: one layer of
 * markers, depth D = h). The membrane has uniform tension T0 = 1 dyn/cm at the
 * circle and rest length zero, so each spring's tension is proportional to its
 * length: per unit Lagrangian angle theta the force is the linear
 *     F(theta) = k X_theta_theta,   k = T0 / R   (dyn per radian, per unit depth).
 * Fluid rho = 1 g/cm^3, mu = 0.02 poise (below), at rest. At t = 0 the markers are moved to
 *     X = c + (R + eps cos n theta) e_r + eps B sin n theta e_theta,  B = -1/n,
 * (n = 3, eps = 0.02 R), and released.
 *
 * Linear theory (derived here). Unsteady Stokes flow e^{s t} in the plane, the
 * membrane moving with the fluid (no slip). With the stream function
 * psi = phi(r) sin n theta (u_r = psi_theta / r, u_theta = -psi_r),
 *     inside   phi = alpha r^n + beta I_n(q r),
 *     outside  phi = gamma r^-n + delta K_n(q r),    q^2 = s rho / mu, Re q > 0.
 * The harmonic parts are potential flows (pressure p = -rho s Phi, Phi the potential:
 * p_in = -rho s alpha r^n cos n theta, p_out = rho s gamma r^-n cos n theta); the
 * Bessel parts satisfy (Lap - q^2) u = 0, i.e. rho s u = mu Lap u, and carry no
 * pressure. With radial displacement a = A cos n theta and tangential b = B sin n theta:
 *   (1,2) u_r continuous and = s a:       phi_in(R) = phi_out(R) = s A R / n;
 *   (3,4) u_theta continuous and = s b:   phi_in'(R) = phi_out'(R) = -s B.
 * Force balance across the membrane, per unit theta, linearised about the circle
 * (the base pressure jump T0/R acts on the tilted normal n |X_theta| =
 * (R + a + b') e_r - (a' - b) e_theta; the force is k X_theta_theta with
 * (a e_r + b e_theta)'' = (a'' - a - 2b') e_r + (b'' - b + 2a') e_theta):
 *     [sigma] e_r = -(T0/R^2) [ (a'' - b') e_r + (b'' + a') e_theta ],
 * [.] = outside - inside. Since u and grad u . e_r's normal part are continuous,
 * [sigma_rr] = -[p] and [sigma_r theta] = -mu [phi''] sin n theta, so
 *   (5) -rho s (gamma R^-n + alpha R^n) = (T0/R^2) (n^2 A + n B),
 *   (6) -mu (phi_out''(R) - phi_in''(R)) = (T0/R^2) (n^2 B + n A).
 * (A translation, n = 1 with B = -A, costs nothing: n^2 A + n B = 0, as it must.)
 * Six homogeneous equations in (alpha, beta, gamma, delta, A, B): s is a root of
 * their determinant. Inviscid limit (mu -> 0: B = -A/n, no shear):
 *     s^2 = -omega_0^2,   omega_0^2 = T0 n (n^2 - 1) / (2 rho R^3),
 * the classical result; the viscous correction is O(mu^{1/2}) (a boundary layer of
 * width (2 nu / omega)^{1/2}). The root is found by the secant method from i omega_0;
 * the Bessel ratios come from the backward recurrence (I_n) and the integral
 * K_n(z) = int_0^inf e^{-z cosh t} cosh(n t) dt (K_n), both to round-off.
 * Checked here (the solver itself): the root's distance from i omega_0 falls like
 * mu^{1/2} between mu = 1e-4 and 4e-4 (observed order 0.5 +- 0.05).
 *
 * What differs between the simulation and the theory, and how large it is:
 *  - the IB method: the membrane's effective radius is R + O(h) (the kernel's smeared
 *    interface) and its velocity field is smoothed over the kernel support; a first-order
 *    error in h is expected (Peskin 2002). Bound: the error an effective-radius shift of
 *    one meshwidth gives, |d omega/dR| h and |d sigma/dR| h, computed from the theory;
 *  - the periodic box: the outer potential flow of mode n (psi ~ r^-n) has images whose
 *    regular part at the centre couples back to mode n through the lattice sum
 *    G_2n = sum' m^-2n (complex m = i + j I); for the square lattice G_2n = 0 unless 2n is
 *    a multiple of 4, so for n = 3 the leading image effect vanishes (next terms couple
 *    to modes 1 and 5, O((R/1)^8) ~ 2e-5);
 *  - amplitude eps = 0.02 R: nonlinear effects O(eps^2 / R^2) ~ 4e-4;
 *  - the polygon: the discrete X_theta_theta of M markers has mode factor
 *    (2 - 2 cos(n dtheta))/dtheta^2 instead of n^2, O((n dtheta)^2), second order;
 *  - time: the explicit midpoint IB step and the fluid's CN/AB2 are second order in dt.
 *
 * Parameters: mu = 0.02 poise makes the mode underdamped but not weakly (theory:
 * omega = 24.107 rad/s against omega_0 = 27.713, sigma = 4.154 /s, period 0.2606 s; the
 * boundary layer (2 nu/omega)^{1/2} = 0.041 cm is 1.3 h at h = 1/32).
 *
 * Measured. The mode amplitude a(t) = (2/M) sum_i (|X_i - c| - Rbar) cos(n theta_i)
 * (theta_i the marker's label, c the markers' centroid, Rbar the mean radius), sampled
 * every 4e-3 s (the same instants for every dt); from one period to three (the start from
 * rest also excites non-oscillatory viscous modes, which decay faster) a least-squares fit
 * of the two-term recurrence a_{k+1} = c1 a_k + c2 a_{k-1} gives z = e^{s dt_sample} from
 * z^2 - c1 z - c2 = 0 (exact for one damped sinusoid): omega = arg z / dt_sample,
 * sigma = -log|z| / dt_sample. Also the enclosed area's change per period (the IB membrane
 * leaks, O(h)).
 * Sweeps, for IB_4 and IB_5: h = 1/32, 1/64, 1/128 at dt = 0.032 h, and dt = 4, 2, 1 x 1e-3
 * at h = 1/32 (self-convergence: the difference from dt = 2.5e-4 on that grid).
 * Measured (2 loaded cores): omega errors 12.1%, 3.8%, 1.2% (IB_4) and 11.6%, 3.6%, 1.2%
 * (IB_5), order 1.65 -- better than the first order the IB argument guarantees; sigma errors
 * 13.6%, 7.7%, 3.0% (order ~1.1); area drift per period -2.4e-4 .. -6.5e-5 (order 0.95);
 * omega in dt: 6.8e-3, 1.7e-3, 4.0e-4 rad/s (order 2.0).
 * Asserted: on the finest grid |omega - omega_th| <= |d omega/dR| h and
 * |sigma - sigma_th| <= |d sigma/dR| h (a one-meshwidth effective-radius shift; 1.10 rad/s
 * and 0.23 /s at h = 1/128); the least-squares orders in h of the omega and sigma errors
 * >= 0.9 (first order, minus a margin); the self-convergence order in dt of omega >= 1.7
 * (second order); the area drift per period on the finest grid <= 2e-3 and its order in
 * h >= 0.7. SCALE=full adds h = 1/256. Failure: any of these missed, a run that stops
 * (blow-up guard) or an amplitude that no longer oscillates.
 *
 * Output: verify/results/membrane-oscillation.dat
 *   kernel N h dt omega omega_th rel_err_omega sigma sigma_th rel_err_sigma
 *   area_drift_per_period wall_s */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "ib/forces.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ibcase.h"

/* ---- the linear theory ---- */

typedef struct theory {
  int n;
  double R, T0, rho, mu;
} theory;

/* I_n(z) / I_{n-1}(z) by the backward recurrence r_k = 1 / (2k/z + r_{k+1}) (I is the
 * minimal solution of the recurrence, so the backward sweep is stable), n >= 1. */
static double complex ratio_I(int n, double complex z) {
  int K = n + (int)cabs(z) + 60;
  double complex r = 0;
  for (int k = K; k >= n; k--) r = 1.0 / (2.0 * k / z + r);
  return r;
}

/* e^z K_m(z) for m = n-1, n by the trapezoid rule on the integral above (the integrand
 * decays like e^{-Re z t^2/2}; the rule is spectrally accurate), Re z > 0. */
static void scaled_K(int n, double complex z, double complex *km1, double complex *kn) {
  double tmax = acosh(1.0 + 60.0 / creal(z));
  int M = 4000;
  double dtq = tmax / M;
  double complex a = 0, b = 0;
  for (int j = 0; j <= M; j++) {
    double t = j * dtq, w = (j == 0 || j == M) ? 0.5 : 1.0;
    double complex e = cexp(-z * (cosh(t) - 1.0));
    a += w * e * cosh((n - 1) * t);
    b += w * e * cosh(n * t);
  }
  *km1 = a * dtq;
  *kn = b * dtq;
}

/* Determinant of the 6 x 6 system (1)-(6) of the header, with the scaled unknowns
 * alpha R^n, beta I_n(qR), gamma R^-n, delta K_n(qR), A, B. */
static double complex dispersion(const theory *th, double complex s) {
  int n = th->n;
  double R = th->R, k = th->T0 / (R * R), mu = th->mu, rho = th->rho;
  double complex q = csqrt(s * rho / mu), z = q * R;
  /* I_n'/I_n = I_{n-1}/I_n - n/z;  K_n'/K_n = -K_{n-1}/K_n - n/z;  X''/X = 1 + n^2/z^2 - (X'/X)/z */
  double complex dI = 1.0 / ratio_I(n, z) - n / z;
  double complex km1, kn;
  scaled_K(n, z, &km1, &kn);
  double complex dK = -km1 / kn - n / z;
  double complex d2I = 1.0 + (double)(n * n) / (z * z) - dI / z;
  double complex d2K = 1.0 + (double)(n * n) / (z * z) - dK / z;
  double complex M[6][6] = {
      {1, 1, 0, 0, -s * R / n, 0},
      {0, 0, 1, 1, -s * R / n, 0},
      {n / R, q * dI, 0, 0, 0, s},
      {0, 0, -n / R, q * dK, 0, s},
      {-rho * s, 0, -rho * s, 0, -k * n * n, -k * n},
      {mu * n * (n - 1) / (R * R), mu * q * q * d2I, -mu * n * (n + 1) / (R * R), -mu * q * q * d2K, -k * n,
       -k * n * n},
  };
  /* Gaussian elimination with partial pivoting */
  double complex det = 1;
  for (int c = 0; c < 6; c++) {
    int p = c;
    for (int r = c + 1; r < 6; r++)
      if (cabs(M[r][c]) > cabs(M[p][c])) p = r;
    if (p != c) {
      for (int j = 0; j < 6; j++) {
        double complex t = M[c][j];
        M[c][j] = M[p][j];
        M[p][j] = t;
      }
      det = -det;
    }
    det *= M[c][c];
    if (M[c][c] == 0) return 0;
    for (int r = c + 1; r < 6; r++) {
      double complex f = M[r][c] / M[c][c];
      for (int j = c; j < 6; j++) M[r][j] -= f * M[c][j];
    }
  }
  return det;
}

static double omega0(const theory *th) {
  int n = th->n;
  return sqrt(th->T0 * n * (n * n - 1.0) / (2.0 * th->rho * th->R * th->R * th->R));
}

/* The oscillatory root s = -sigma + i omega near i omega_0 (secant iteration); 1 if it fails. */
static int theory_root(const theory *th, double complex *root) {
  double w0 = omega0(th);
  double complex s0 = I * w0 * (1 - 1e-3) - 1e-3 * w0, s1 = I * w0 - 1e-2 * w0;
  double complex f0 = dispersion(th, s0), f1 = dispersion(th, s1);
  for (int it = 0; it < 100; it++) {
    if (f1 == f0) break;
    double complex s2 = s1 - f1 * (s1 - s0) / (f1 - f0);
    s0 = s1;
    f0 = f1;
    s1 = s2;
    f1 = dispersion(th, s1);
    if (cabs(s1 - s0) < 1e-13 * cabs(s1)) {
      *root = s1;
      return !(isfinite(creal(s1)) && isfinite(cimag(s1)));
    }
  }
  fprintf(stderr, "membrane-oscillation: the dispersion relation's root did not converge\n");
  return 1;
}

/* ---- the simulation ---- */

#define SAMPLE_DT 4e-3 /* s, the amplitude's sampling interval (65 samples a period) */

typedef struct result {
  double omega, sigma, drift_per_period, wall;
} result;

static double mode_amplitude(const double *X, int M, int n) {
  double cx = 0, cy = 0;
  for (int i = 0; i < M; i++) cx += X[3 * i] / M, cy += X[3 * i + 1] / M;
  double rbar = 0;
  for (int i = 0; i < M; i++) rbar += hypot(X[3 * i] - cx, X[3 * i + 1] - cy) / M;
  double a = 0;
  for (int i = 0; i < M; i++)
    a += 2.0 / M * (hypot(X[3 * i] - cx, X[3 * i + 1] - cy) - rbar) * cos(n * 2 * IBV_PI * i / M);
  return a;
}

/* Least-squares two-term recurrence over samples y[k0..k1): z = e^{s dt}. */
static int fit_recurrence(const double *y, long k0, long k1, double dt, double *omega, double *sigma) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (long k = k0 + 1; k + 1 < k1; k++) {
    a11 += y[k] * y[k];
    a12 += y[k] * y[k - 1];
    a22 += y[k - 1] * y[k - 1];
    b1 += y[k + 1] * y[k];
    b2 += y[k + 1] * y[k - 1];
  }
  double det = a11 * a22 - a12 * a12;
  if (!(fabs(det) > 0)) return 1;
  double c1 = (b1 * a22 - b2 * a12) / det, c2 = (a11 * b2 - a12 * b1) / det;
  double disc = c1 * c1 + 4 * c2;
  if (disc >= 0) return 1; /* no oscillation */
  double complex z = 0.5 * (c1 + I * sqrt(-disc));
  *omega = carg(z) / dt;
  *sigma = -log(cabs(z)) / dt;
  return 0;
}

static int run(const char *kname, int N, double dt, const theory *th, double t_end, double period, result *r) {
  double t0 = vh_now(), h = 1.0 / N;
  ibv_grid g;
  int nn[3] = {N, N, 1}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  if (ibv_grid_init(&g, nn, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, th->rho, th->mu, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  /* markers h/2 apart; a generic centre, off the grid lines */
  int M = 4 * (int)ceil(2 * IBV_PI * th->R / (0.5 * h) / 4);
  ibv_curve_params cp = {{0.5 + 0.1 * h, 0.5 + 0.3 * h, 0.5 * h}, th->R, th->R, M, h, th->T0, 0, 1};
  ibv_structure s;
  if (ibv_shape_curve(&s, &cp, &err)) {
    fprintf(stderr, "membrane-oscillation: %s\n", err.msg);
    return 1;
  }
  double eps = 0.02 * th->R, B = -1.0 / th->n;
  for (int i = 0; i < M; i++) {
    double th_i = 2 * IBV_PI * i / M, ca = cos(th_i), sa = sin(th_i);
    double rr = th->R + eps * cos(th->n * th_i), tt = eps * B * sin(th->n * th_i);
    s.X[3 * i] = cp.centre[0] + rr * ca - tt * sa;
    s.X[3 * i + 1] = cp.centre[1] + rr * sa + tt * ca;
  }
  ibv_ib *ib = ibc_ib(fl, &s, kname);
  if (!ib) return 1;
  /* samples every SAMPLE_DT seconds, the same instants for every dt of the sweeps, so the
   * fit's own bias (from the faster non-oscillatory modes) is the same in every run */
  long steps = lround(t_end / dt), stride = lround(SAMPLE_DT / dt), ns = steps / stride + 1;
  if (fabs(stride * dt - SAMPLE_DT) > 1e-9 * SAMPLE_DT) {
    fprintf(stderr, "membrane-oscillation: dt = %g does not divide the sampling interval %g\n", dt, SAMPLE_DT);
    return 1;
  }
  double *y = malloc((size_t)ns * sizeof *y);
  const double *X = ibv_ib_positions(ib);
  double A0 = ibv_shape_ring_area(X, M, 0);
  y[0] = mode_amplitude(X, M, th->n);
  for (long k = 0; k < steps; k++) {
    if (ibv_ib_step(ib, dt, NULL, &err)) {
      fprintf(stderr, "membrane-oscillation (%s, N = %d, dt = %g): %s\n", kname, N, dt, err.msg);
      free(y);
      return 1;
    }
    if ((k + 1) % stride == 0) y[(k + 1) / stride] = mode_amplitude(X, M, th->n);
  }
  double A1 = ibv_shape_ring_area(X, M, 0);
  r->drift_per_period = (A1 - A0) / A0 / (t_end / period);
  int bad = fit_recurrence(y, lround(period / SAMPLE_DT), ns, SAMPLE_DT, &r->omega, &r->sigma);
  if (getenv("IBV_MO_TRACE"))
    for (long k = 0; k < ns; k++) printf("trace %g %.8e\n", k * SAMPLE_DT, y[k]);
  free(y);
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  r->wall = vh_now() - t0;
  if (bad) fprintf(stderr, "membrane-oscillation (%s, N = %d): the amplitude does not oscillate\n", kname, N);
  return bad;
}

int main(void) {
  ibc_threads();
  const char *cs = "membrane-oscillation";
  int full = vh_full_scale();
  theory th = {3, 0.25, 1.0, 1.0, 0.02};
  double tw = vh_now();
  /* the solver's own check: inviscid limit, viscous correction ~ mu^{1/2} */
  double complex sa, sb, s;
  theory ta = th, tb = th;
  ta.mu = 1e-4;
  tb.mu = 4e-4;
  if (theory_root(&ta, &sa) || theory_root(&tb, &sb) || theory_root(&th, &s)) return 1;
  double w0 = omega0(&th);
  double oa = log(cabs(sb - I * w0) / cabs(sa - I * w0)) / log(4.0);
  int ok = vh_check(cs, "theory: |s - i omega_0| order in mu (inviscid limit)", oa, "0.5 +- 0.05",
                    fabs(oa - 0.5) <= 0.05, vh_now() - tw);
  double om_th = cimag(s), sg_th = -creal(s), period = 2 * IBV_PI / om_th;
  /* sensitivity to the radius (the IB's effective-radius shift), centred difference */
  theory tp = th, tm = th;
  double dR = 1e-4;
  tp.R += dR;
  tm.R -= dR;
  double complex sp, sm;
  if (theory_root(&tp, &sp) || theory_root(&tm, &sm)) return 1;
  double dom_dR = fabs(cimag(sp - sm) / (2 * dR)), dsg_dR = fabs(creal(sp - sm) / (2 * dR));
  printf(
      "theory: n = %d, R = %g, T0 = %g, rho = %g, mu = %g\n  omega_0 = %.6f (inviscid), omega = %.6f, sigma = "
      "%.6f /s, period %.5f s\n  |d omega/dR| = %.4f, |d sigma/dR| = %.4f (per cm)\n",
      th.n, th.R, th.T0, th.rho, th.mu, w0, om_th, sg_th, period, dom_dR, dsg_dR);
  vh_check(cs, "theory omega (rad/s)", om_th, "reported", 1, 0);
  vh_check(cs, "theory sigma (1/s)", sg_th, "reported", 1, 0);
  if (getenv("IBV_MO_THEORY_ONLY")) return ok ? 0 : 1;

  FILE *tab = vh_table_open(cs,
                            "kernel N h dt omega omega_th rel_err_omega sigma sigma_th rel_err_sigma "
                            "area_drift_per_period wall_s");
  const char *kernels[2] = {"IB_4", "IB_5"};
  int Ns[4] = {32, 64, 128, 256}, nN = full ? 4 : 3;
  double t_end = 3 * period, dt0 = 0.032;
  printf("%-5s %5s %9s %9s %10s %10s %10s %10s %10s %10s %7s\n", "kern", "N", "h", "dt", "omega", "err_om", "sigma",
         "err_sg", "drift/T", "ord_om", "wall_s");
  for (int kk = 0; kk < 2; kk++) {
    double hs[4], eo[4], es[4], dr[4], wall = 0;
    for (int q = 0; q < nN; q++) {
      result r;
      double h = 1.0 / Ns[q], dt = dt0 * h;
      if (run(kernels[kk], Ns[q], dt, &th, t_end, period, &r)) return 1;
      hs[q] = h;
      eo[q] = fabs(r.omega - om_th);
      es[q] = fabs(r.sigma - sg_th);
      dr[q] = fabs(r.drift_per_period);
      wall += r.wall;
      double ord = q ? vh_order(eo[q - 1], hs[q - 1], eo[q], hs[q]) : NAN;
      printf("%-5s %5d %9.6f %9.2e %10.5f %10.3e %10.5f %10.3e %10.3e %10.2f %7.2f\n", kernels[kk], Ns[q], h, dt,
             r.omega, eo[q] / om_th, r.sigma, es[q] / sg_th, r.drift_per_period, ord, r.wall);
      if (tab)
        fprintf(tab, "%s %d %.8f %.4e %.8f %.8f %.4e %.8f %.8f %.4e %.4e %.3f\n", kernels[kk], Ns[q], h, dt, r.omega,
                om_th, eo[q] / om_th, r.sigma, sg_th, es[q] / sg_th, r.drift_per_period, r.wall);
      vh_error_time(cs, Ns[q], eo[q] / om_th, r.wall);
    }
    int k = nN - 1;
    char q[128];
    snprintf(q, sizeof q, "%s |omega - omega_th| finest (rad/s)", kernels[kk]);
    char b[64];
    snprintf(b, sizeof b, "<= |domega/dR| h = %.4f", dom_dR * hs[k]);
    ok &= vh_check(cs, q, eo[k], b, eo[k] <= dom_dR * hs[k], wall);
    snprintf(q, sizeof q, "%s |sigma - sigma_th| finest (1/s)", kernels[kk]);
    snprintf(b, sizeof b, "<= |dsigma/dR| h = %.4f", dsg_dR * hs[k]);
    ok &= vh_check(cs, q, es[k], b, es[k] <= dsg_dR * hs[k], wall);
    double so = vh_loglog_slope(hs, eo, nN), ss = vh_loglog_slope(hs, es, nN), sd = vh_loglog_slope(hs, dr, nN);
    snprintf(q, sizeof q, "%s omega error order in h", kernels[kk]);
    ok &= vh_check(cs, q, so, ">= 0.9 (first order, IB)", so >= 0.9, wall);
    snprintf(q, sizeof q, "%s sigma error order in h", kernels[kk]);
    ok &= vh_check(cs, q, ss, ">= 0.9 (first order, IB)", ss >= 0.9, wall);
    snprintf(q, sizeof q, "%s area drift per period, finest", kernels[kk]);
    ok &= vh_check(cs, q, dr[k], "<= 2e-3", dr[k] <= 2e-3, wall);
    snprintf(q, sizeof q, "%s area drift order in h", kernels[kk]);
    ok &= vh_check(cs, q, sd, ">= 0.7 (first order)", sd >= 0.7, wall);
    /* time: self-convergence on h = 1/32 against dt = 2.5e-4 */
    result ref, rd[3];
    double dts[3] = {4e-3, 2e-3, 1e-3}, ed[3], wt = 0;
    if (run(kernels[kk], 32, 2.5e-4, &th, t_end, period, &ref)) return 1;
    for (int j = 0; j < 3; j++) {
      if (run(kernels[kk], 32, dts[j], &th, t_end, period, &rd[j])) return 1;
      ed[j] = fabs(rd[j].omega - ref.omega);
      wt += rd[j].wall;
      printf("%-5s %5d %9.6f %9.2e %10.5f %10.3e (vs dt 2.5e-4) %10.5f %7.2f\n", kernels[kk], 32, 1.0 / 32, dts[j],
             rd[j].omega, ed[j], rd[j].sigma, rd[j].wall);
      if (tab)
        fprintf(tab, "# dt-sweep %s %d %.8f %.4e %.8f %.8f %.4e %.8f %.8f %.4e %.4e %.3f\n", kernels[kk], 32, 1.0 / 32,
                dts[j], rd[j].omega, ref.omega, ed[j] / ref.omega, rd[j].sigma, ref.sigma,
                fabs(rd[j].sigma - ref.sigma) / ref.sigma, rd[j].drift_per_period, rd[j].wall);
    }
    double ot = vh_loglog_slope(dts, ed, 3);
    snprintf(q, sizeof q, "%s omega self-convergence order in dt", kernels[kk]);
    ok &= vh_check(cs, q, ot, ">= 1.7 (second order)", ot >= 1.7, wt + ref.wall);
  }
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
