/* stiff_stability.c -- verification case "stiff-stability": the time-step limit of
 * the explicit IB step for stiff membranes, and the blow-up guard.
 *
 * Problem. The pressurised circular membrane of membrane-circle (R = 1/4,
 * triply periodic slab, h = 1/32, zero-rest-length linear springs, markers
 * h/2 apart) with tension T = 1, 10, 100, 1000 dyn/cm (three decades), its
 * markers perturbed by random displacements of 1e-3 h so that every mode is
 * present. Fluid rho = 1, mu = 0.1. A run is 150 midpoint steps of size dt.
 *
 * The limit. Let dt_max(T) be the largest dt for which the 150 steps finish
 * without the blow-up guard (ibstep.h: non-finite values or CFL > 1) firing,
 * found by bisection in log dt to 2%. The explicit coupling makes the
 * membrane's grid-scale waves the stiff part: a membrane mode of wavenumber
 * k oscillates at omega^2 = T k^3 / (2 rho) (the inertial, capillary-wave
 * balance), and a second-order explicit step resolves it only while
 * omega dt = O(1). With k = pi/h this gives the estimate
 *     dt_est = sqrt(2 rho h^3 / (pi^3 T))  ~  T^{-1/2},
 * while in the viscous regime (Stokes relaxation rate T k / (4 mu)) the
 * limit would scale like mu h / T. The table lists dt_max, dt_est and their
 * ratio; the checks ask that the fitted slope d log dt_max / d log T lie
 * between -1 and -0.4 (between the viscous and inertial scalings), that the
 * ratio dt_max / dt_est be the same for every T to within 50% (the scaling
 * is right), and that it lie in [1, 30]. Observed: slope -0.50 and a ratio
 * of 15: the estimate's constant is pessimistic because the kernel smooths
 * the grid-scale modes, so the stiffest mode the step sees has k near
 * 0.5/h rather than pi/h ((2 pi)^{3/2} = 15.7).
 * The guard. At 0.8 dt_max a full run must finish with the guard silent and
 * the elastic energy bounded (no growth beyond twice its initial value); at
 * 1.25 dt_max the run must stop with IBV_EBLOWUP and a message naming the
 * step. Any other status is a failure.
 *
 * Output: verify/results/stiff-stability.dat
 *   T dt_max dt_est ratio guard_below guard_above steps_to_blowup wall_s */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ibcase.h"

enum { NSTEPS = 150 };

/* Run NSTEPS steps at dt with tension T. Returns the status of the first
 * failing step (IBV_OK if none); *steps = steps completed, *egrow = the
 * largest E(t)/E(0) seen, msg = the error message. */
static int trial(double T, double dt, int *steps, double *egrow, char *msg) {
  int N = 32;
  double h = 1.0 / N, R = 0.25;
  ibv_grid g;
  int n[3] = {N, N, 4}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  ibv_grid_init(&g, n, h, lo, per, &err);
  ibv_fluid *fl = ibc_fluid(&g, 1.0, 0.1, IBV_CONV_UPWIND3);
  if (!fl) return IBV_EINPUT;
  int nth = (int)ceil(2 * IBV_PI * R / (0.5 * h)), nz = 8;
  double dz = 0.5 * h, L = 2 * R * sin(IBV_PI / nth);
  ibv_structure s;
  ibv_shape_rings(&s, 0.5 + 0.1 * h, 0.5 + 0.3 * h, R, nth, nz, 0.25 * h, dz, T * dz / L, 0.0, &err);
  unsigned seed = 5u;
  for (size_t q = 0; q < 3 * s.n; q++) {
    seed = seed * 1664525u + 1013904223u;
    s.X[q] += 1e-3 * h * ((seed >> 8) / 16777216.0 - 0.5);
  }
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  ibv_ib *ib;
  ibv_ib_create(&ib, fl, &s, &k, &err);
  double E0 = ibv_ib_energy(ib);
  int st = IBV_OK;
  *egrow = 1.0;
  msg[0] = 0;
  for (*steps = 0; *steps < NSTEPS; ++*steps) {
    st = ibv_ib_step(ib, dt, NULL, &err);
    if (st) {
      snprintf(msg, 1024, "%s", err.msg);
      break;
    }
    *egrow = vh_max(*egrow, ibv_ib_energy(ib) / E0);
  }
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  return st;
}

int main(void) {
  ibc_threads();
  const char *cs = "stiff-stability";
  const double Ts[4] = {1, 10, 100, 1000}, h = 1.0 / 32, rho = 1.0;
  FILE *tab = vh_table_open(cs, "T dt_max dt_est ratio guard_below guard_above steps_to_blowup wall_s");
  int ok = 1;
  double lt[4], ld[4], rmin = 1e300, rmax = 0;
  char msg[1024];
  printf("%7s %11s %11s %7s %7s %7s %6s %7s\n", "T", "dt_max", "dt_est", "ratio", "below", "above", "steps", "wall_s");
  for (int q = 0; q < 4; q++) {
    double t0 = vh_now(), T = Ts[q];
    double est = sqrt(2 * rho * h * h * h / (IBV_PI * IBV_PI * IBV_PI * T));
    double lo = est / 30, hi = est * 30, eg;
    int steps, st;
    /* the bracket must hold: stable at lo, guarded blow-up at hi */
    st = trial(T, lo, &steps, &eg, msg);
    ok &= vh_check(cs, "bracket low end stable", st, "0", st == IBV_OK, 0);
    st = trial(T, hi, &steps, &eg, msg);
    ok &= vh_check(cs, "bracket high end blows up", st, "6 (IBV_EBLOWUP)", st == IBV_EBLOWUP, 0);
    while (hi / lo > 1.02) {
      double mid = sqrt(lo * hi);
      st = trial(T, mid, &steps, &eg, msg);
      if (st == IBV_OK)
        lo = mid;
      else if (st == IBV_EBLOWUP)
        hi = mid;
      else {
        printf("unexpected status %d: %s\n", st, msg);
        return 1;
      }
    }
    double dtmax = lo;
    int stb = trial(T, 0.8 * dtmax, &steps, &eg, msg);
    double egb = eg;
    int sta = trial(T, 1.25 * dtmax, &steps, &eg, msg);
    int named = strstr(msg, "step") != NULL;
    double wall = vh_now() - t0;
    lt[q] = log(T);
    ld[q] = log(dtmax);
    printf("%7.0f %11.4e %11.4e %7.3f %7d %7d %6d %7.2f\n", T, dtmax, est, dtmax / est, stb, sta, steps, wall);
    if (sta == IBV_EBLOWUP) printf("        guard: %s\n", msg);
    if (tab) fprintf(tab, "%g %.6e %.6e %.4f %d %d %d %.3f\n", T, dtmax, est, dtmax / est, stb, sta, steps, wall);
    char name[96];
    snprintf(name, sizeof name, "T=%g dt_max/dt_est", T);
    ok &= vh_check(cs, name, dtmax / est, "in [1, 30]", dtmax / est >= 1 && dtmax / est <= 30, wall);
    rmin = vh_min(rmin, dtmax / est);
    rmax = vh_max(rmax, dtmax / est);
    snprintf(name, sizeof name, "T=%g guard silent at 0.8 dt_max", T);
    ok &= vh_check(cs, name, stb, "0, energy <= 2 E0", stb == IBV_OK && egb <= 2.0, wall);
    snprintf(name, sizeof name, "T=%g guard fires at 1.25 dt_max", T);
    ok &= vh_check(cs, name, sta, "6 (IBV_EBLOWUP), names step", sta == IBV_EBLOWUP && named, wall);
  }
  /* fitted slope of log dt_max against log T */
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int q = 0; q < 4; q++) {
    sx += lt[q];
    sy += ld[q];
    sxx += lt[q] * lt[q];
    sxy += lt[q] * ld[q];
  }
  double slope = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  ok &= vh_check(cs, "slope dlog dt_max / dlog T", slope, "in [-1, -0.4]", slope >= -1 && slope <= -0.4, 0);
  ok &= vh_check(cs, "ratio spread max/min over T", rmax / rmin, "<= 1.5", rmax / rmin <= 1.5, 0);
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
