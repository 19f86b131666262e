/* stiff_stability.c -- verification case "stiff-stability": the largest stable
 * time step of the explicit IB step in the valve's stiffness regime, and the
 * blow-up guard on both sides of it.
 *
 * Problem. A sheet of the valve's leaflet links and of scaffold targets,
 * loaded by the valve's pressures. The sheet is the line y = Y0 (off the grid
 * lines) of a z-periodic slab of one cell (ibstep.h's 2-D convention: every
 * marker stands for the depth D = h), i.e. a plane sheet extruded in z, in the
 * doubly periodic square of side 2.25 cm (the valve box's half-width, §S1),
 * with rho = 1, mu = 0.04 (§S1), kernel IB_5 (§S4), upwind3 convection.
 * Markers ds = h/2 apart along x, joined by springs of the circumferential
 * collagen law (law 2, model.md §C6/§C15): rest length ds/(1 + E_c) so the
 * sheet sits at the design's strain E_c = 0.15, rate lambda_c, and
 * stiffness per unit depth T_k = kappa_c / ds_v, the mean kappa_c of the
 * N = 192 design (run here: ibv_valve_design) over its link spacing
 * ds_v = 2 pi r / N (the three layers of kappa/3 add up to kappa). Every
 * marker is also a target at its initial position with the scaffold's
 * stiffness per unit area s_t = layers kappa_t / ds_v^2, kappa_t = t_b (8/N)
 * (192/N)/layers (§C15). A uniform body force g = dP/L_y in y makes the
 * sheet carry the pressure difference dP (the drive of §S5); dP = 120 mmHg
 * for the sweeps, 80 and 120 mmHg for the guard checks. Markers start
 * displaced by random 1e-3 h so that every mode is present.
 *
 * The estimate. Linearise about the loaded state. A marker carries, through
 * the kernel, the fluid mass per unit area rho h / c (c = sum_j phi^2 =
 * 0.392548 for IB_5: the self-interaction J S of a dense sheet is c/h). The
 * stiffest mode the grid carries is the transverse wave of wavenumber
 * q = pi/h, whose restoring force per unit area is (T0 q^2 + s_t) X with T0
 * the sheet's tension T_k (e^{lambda_c E_c} - 1) (~9.7e4 dyn/cm): the
 * tension, not the tangent stiffness K = T_k lambda_c e^{lambda_c E_c}
 * (~5.6e6 dyn/cm, model.md §C12), acts on transverse waves. The in-plane
 * (compression) waves that K drives are not what binds: the kernel filter and
 * the projection take them out at the grid scale (an estimate with K in place
 * of T0 gives a limit about sqrt(lambda_c) = 7.6 times smaller than the links
 * allow: a first version of this page used it and measured ratios growing
 * from 2.1 to 5.6 as h fell, i.e. the targets' limit, not the links'). So
 *     omega^2 = c (T0 pi^2 / h^2 + s_t) / (rho h),
 * and the midpoint IB step is, for an undamped oscillator x'' = -omega^2 x,
 *     [x, v] <- [[1 - a/2, dt (1 - a/4)], [-dt omega^2, 1 - a/2]] [x, v],
 * a = (omega dt)^2: determinant 1, trace 2 - a, so it is neutral (|mu| = 1)
 * for a < 4 and unstable beyond:
 *     dt_est = 2 / omega = 2 sqrt(rho h / (c (T0 pi^2/h^2 + s_t))).
 * With the links dominant dt_max ~ h^{3/2} T0^{-1/2}; with targets alone
 * dt_max ~ (rho h / (c s_t))^{1/2}. (The viscous limit mu h / T0 is 2e-8 s
 * here: the regime is inertial, sqrt(rho h T0) >> mu.) For the valve at the
 * paper's h = 0.046875 cm, a 3-D sheet carries the tension T_c along one
 * direction and T_r along the other; its stiffest grid mode is the diagonal
 * one, q = (pi/h, pi/h), with restoring force (T_c + T_r) pi^2/h^2 per unit
 * area (each tension acts on the curvature along its own direction), and its
 * stiffest links have the largest kappa_c and kappa_r. The estimate for that
 * sheet is compared with the paper's "dt = 5e-6 s is the largest value that
 * we found to be stable" (model.md §S10). (An earlier version counted the
 * tension twice, 2 (T_c + T_r) pi^2/h^2, as if each direction carried the
 * sum, and found the estimate within a factor 2 of 5e-6 s; with the tension
 * counted once it is not, below.)
 *
 * Measured. dt_max: the largest dt for which N_b steps (500 CI, 10000
 * full) finish with the guard (ibstep.h: non-finite, CFL > 1) silent, by
 * bisection in log dt to 3% from [dt_est/4, 4 dt_est] (both ends checked).
 * Swept against h (h = 0.1875, 0.09375, 0.046875 cm; 0.0234 at full) at the
 * design's tension, and against stiffness (links x 4, x 16, and targets
 * alone) at h = 0.09375. Asserted: dt_max/dt_est in [0.7, 1.4] for every
 * run and the max/min spread of that ratio <= 1.4 (the constant is the
 * estimate's, not fitted); the log-log slope of dt_max against dt_est over
 * all runs 1 +- 0.15 (the exponents in h and stiffness are the estimate's);
 * the paper's 5e-6 s at most the measured sheet limit at h = 0.046875 (the
 * valve has the sheet's links and more, so it cannot be more stable); and
 * the paper's 5e-6 s at most the 3-D stiffest-link estimate (the paper ran
 * stably at 5e-6 s, so a limit below it would mean the estimate is wrong).
 * Observed (2 loaded cores): ratios 1.02-1.11 (0.94 at x16, 0.98 targets
 * alone), slope 1.006, sheet dt_max 2.6e-5 s at h = 0.046875 (5e-6 is 0.19
 * of it), 3-D stiffest-link estimate 1.26e-5 s: the paper's 5e-6 s is 0.40 of
 * it. So the paper's "largest stable" step lies a factor 2.5 below the
 * linear limit of the stiffest links; what this estimate leaves out (the
 * curved, layered leaflet and its free edge, the nonlinear closing) or how
 * finely the paper searched (its next step up is not reported) would account
 * for that, and this program does not decide which.
 *
 * The guard, independently of the bisection. At every point of the sweeps:
 *  - at 0.5 dt_max, a run of 4 N_b steps at 80 and at 120 mmHg must finish
 *    with the guard silent and the elastic energy below a derived bound. By
 *    the energy identity of the IB equations, E_el + E_kin = E_el(0) + dP A
 *    dbar - dissipation, with A = L_x D the sheet's area and dbar the mean y
 *    displacement of the markers (the flux through the sheet: the body
 *    force's work is g L_y A dbar). The links' energy at fixed period is
 *    smallest for the straight uniform line (E_flat, convex law in tension),
 *    the targets' is >= s_t A dbar^2 / 2, so with eps0 = E_el(0) - E_flat,
 *    d_eq = dP/s_t:  dbar <= d_eq + sqrt(d_eq^2 + 2 f eps0/(s_t A)) and
 *        E_el(t) - E_flat <= B - E_flat = f eps0 + dP A dbar_max,
 *    where f = 1/(1 - (dt/dt_max)^2) = 4/3 is the midpoint rule's excess of
 *    the discrete invariant (omega^2 x^2 / (1 - a/4) + v^2) over the energy
 *    at a = 4 (dt/dt_max)^2. Failure: the guard fires or E_el > B. (The
 *    sudden load nearly reaches the bound: the sheet's uniform mode moves
 *    the whole fluid column and is barely damped; observed 0.75-0.98.)
 *  - at 2 dt_max, the same long run must be stopped by the guard
 *    (IBV_EBLOWUP, a message naming the step). Failure: it finishes, or
 *    stops with another status.
 * The table also lists the steps the run at the bisection's unstable end
 * (within 3% above dt_max) lasted: 15-45 steps with links, 200 for the
 * targets alone; the runs at 0.5 dt_max show no slow growth over 4 N_b
 * steps (the bound holds to the end). The instability is the fast one of
 * the estimate, not a slow drift.
 *
 * Output: verify/results/stiff-stability.dat
 *   sweep h T0 s_t dt_max dt_est ratio steps_hi guard_half guard_double E_rise_over_bound wall_s
 * Figure: figures/stiff-stability.gp (paper/make_paper.sh draws it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "ib/forces.h"
#include "ib/ibstep.h"
#include "ibcase.h"
#include "valve/valve.h"

#define BOX      2.25 /* cm, the valve box's half-width */
#define RHO      1.0
#define MU       0.04
#define E_CIRC   0.15
#define DT_PAPER 5e-6 /* s, model.md §S10 */

typedef struct sheet_params {
  double h;   /* grid spacing, cm */
  double Tk;  /* link stiffness per unit depth, dyn/cm (0: no links) */
  double st;  /* target stiffness per unit area, dyn/cm^3 */
  double dP;  /* load, dyn/cm^2 */
  int steps;  /* run length */
  int energy; /* 1: record the energy bound quantities */
} sheet_params;

typedef struct trial_out {
  int status, steps;
  double Emax, B, Eflat;
  char msg[1024];
} trial_out;

/* One run of p->steps steps at dt. */
static int trial(const sheet_params *p, double dt, trial_out *o) {
  /* 2N markers over the period plus marker 2N, the image of marker 0 one
   * period on (forces.h takes plain differences, no periodic images): the
   * two sit at the same place modulo the period, so they are interpolated the
   * same velocity and move together, and their forces spread at the same
   * place add up to the periodic line's. Each carries half a target. */
  int N = (int)lround(BOX / p->h), nm = 2 * N, nv = nm + 1;
  double h = p->h, ds = 0.5 * h, D = h, y0 = 0.5 * BOX + 0.3 * h;
  ibv_grid g;
  int n[3] = {N, N, 1}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  o->status = IBV_EINPUT;
  o->steps = 0;
  o->msg[0] = 0;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, RHO, MU, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  int nsp = p->Tk > 0 ? nm : 0;
  ibv_structure s;
  if (ibv_structure_alloc(&s, (size_t)nv, (size_t)nsp, (size_t)nv, &err)) return 1;
  s.lambda_circ = IBV_LAMBDA_CIRC;
  s.lambda_radial = IBV_LAMBDA_RADIAL;
  for (int m = 0; m < nv; m++) {
    s.X[3 * m] = (m + 0.25) * ds;
    s.X[3 * m + 1] = y0;
    s.X[3 * m + 2] = 0.5 * h;
    s.tindex[m] = m;
    s.tkappa[m] = p->st * ds * D * ((m == 0 || m == nm) ? 0.5 : 1.0);
    for (int d = 0; d < 3; d++) s.tX[3 * m + d] = s.X[3 * m + d];
  }
  for (int e = 0; e < nsp; e++) {
    s.ends[2 * e] = e;
    s.ends[2 * e + 1] = e + 1;
    s.law[e] = IBV_SPRING_EXP_CIRC;
    s.rest[e] = ds / (1 + E_CIRC);
    s.kappa[e] = p->Tk * D;
  }
  double Eflat = 0, *F = malloc(3 * (size_t)nv * sizeof(double));
  if (!F || ibv_structure_forces(&s, s.X, IBV_FORCE_ALL, F, &Eflat, &err)) return 1;
  free(F);
  unsigned seed = 7u;
  for (int m = 0; m < nm; m++)
    for (int d = 0; d < 2; d++) {
      seed = seed * 1664525u + 1013904223u;
      s.X[3 * m + d] += 1e-3 * h * ((seed >> 8) / 16777216.0 - 0.5);
    }
  for (int d = 0; d < 2; d++) s.X[3 * nm + d] = s.X[d] + (d == 0 ? BOX : 0.0);
  ibv_kernel k;
  ibv_kernel_from_name("IB_5", &k, NULL);
  ibv_ib *ib;
  if (ibv_ib_create(&ib, fl, &s, &k, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  double E0 = ibv_ib_energy(ib), eps0 = E0 - Eflat, A = BOX * D, f = 4.0 / 3.0;
  double deq = p->dP / p->st;
  double dbar_max = deq + sqrt(deq * deq + 2 * f * eps0 / (p->st * A));
  o->B = Eflat + f * eps0 + p->dP * A * dbar_max;
  o->Eflat = Eflat;
  o->Emax = E0;
  double body[3] = {0, p->dP / BOX, 0};
  o->status = IBV_OK;
  for (o->steps = 0; o->steps < p->steps; o->steps++) {
    int st = ibv_ib_step(ib, dt, body, &err);
    if (st) {
      o->status = st;
      snprintf(o->msg, sizeof o->msg, "%s", err.msg);
      break;
    }
    if (p->energy) o->Emax = vh_max(o->Emax, ibv_ib_energy(ib));
  }
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  return 0;
}

/* The largest dt in [lo, hi] for which p->steps steps finish with the guard
 * silent, by bisection in log dt to a factor 1.03; *steps_hi = the steps the
 * run at the unstable end lasted. Returns 0 when the bracket fails. */
static double bisect(const char *cs, const sheet_params *p, double lo, double hi, int *steps_hi, int *ok) {
  trial_out o;
  sheet_params q = *p;
  q.energy = 0;
  if (trial(&q, lo, &o)) return 0;
  *ok &= vh_check(cs, "bracket low end dt_est/4 stable", o.status, "0", o.status == IBV_OK, 0);
  if (trial(&q, hi, &o)) return 0;
  *ok &= vh_check(cs, "bracket high end 4 dt_est blows up", o.status, "6 (IBV_EBLOWUP)", o.status == IBV_EBLOWUP, 0);
  *steps_hi = o.steps;
  while (hi / lo > 1.03) {
    double mid = sqrt(lo * hi);
    if (trial(&q, mid, &o)) return 0;
    if (o.status == IBV_OK)
      lo = mid;
    else if (o.status == IBV_EBLOWUP) {
      hi = mid;
      *steps_hi = o.steps;
    } else {
      printf("unexpected status %d: %s\n", o.status, o.msg);
      *ok = 0;
      return 0;
    }
  }
  return lo;
}

/* dt_est = 2/omega, omega^2 = c (T_sum pi^2/h^2 + s_t) / (rho h), T_sum the
 * sum of the tensions along the in-plane directions the stiffest grid mode
 * bends (a line sheet: T0; a 3-D sheet's diagonal mode: T_c + T_r). */
static double estimate(double h, double T_sum, double st, double c) {
  return 2.0 / sqrt(c * (T_sum * IBV_PI * IBV_PI / (h * h) + st) / (RHO * h));
}

int main(void) {
  ibc_threads();
  const char *cs = "stiff-stability";
  int full = vh_full_scale(), ok = 1;
  int nb = full ? 10000 : 500;
  double t0 = vh_now();

  /* the design's link stiffness and the scaffold's target stiffness */
  ibv_valve_params vp;
  ibv_valve_params_default(&vp);
  vp.loaded.N = 192;
  vp.with_structure = 0;
  ibv_valve v;
  ibv_err err;
  if (ibv_valve_design(&v, &vp, &err)) {
    fprintf(stderr, "design: %s\n", err.msg);
    return 1;
  }
  double dsv = 2 * IBV_PI * vp.loaded.radius / vp.loaded.N, tb = ibv_tension_base(&vp.loaded);
  double kcm = v.kappa_circ.mean, kcx = v.kappa_circ.max, krm = v.kappa_radial.mean, krx = v.kappa_radial.max;
  ibv_valve_free(&v);
  double Tk = kcm / dsv, eg = exp(IBV_LAMBDA_CIRC * E_CIRC);
  double K = Tk * IBV_LAMBDA_CIRC * eg, T0 = Tk * (eg - 1);
  double egr = exp(IBV_LAMBDA_RADIAL * 0.54);
  double T0max = kcx / dsv * (eg - 1), T0r = krm / dsv * (egr - 1), T0rmax = krx / dsv * (egr - 1);
  double st = tb * (8.0 / vp.loaded.N) * (192.0 / vp.loaded.N) / (dsv * dsv);
  ibv_kernel kk;
  ibv_kernel_from_name("IB_5", &kk, NULL);
  double c = ibv_kernel_get_info(&kk).sumsq;
  printf(
      "design N = 192 (%.2f s): kappa_c mean %.5g max %.5g dyn, ds %.5g cm -> T_k %.5g dyn/cm;\n"
      "  tension T0 = T_k (e^{lambda_c E_c} - 1) = %.5g dyn/cm (stiffest link %.5g; radial mean %.5g, max %.5g),\n"
      "  tangent stiffness K = %.5g dyn/cm; scaffold s_t = %.5g dyn/cm^3; sum phi^2 = %.6f\n",
      vh_now() - t0, kcm, kcx, dsv, Tk, T0, T0max, T0r, T0rmax, K, st, c);

  FILE *tab = vh_table_open(cs,
                            "sweep h T0 s_t dt_max dt_est ratio steps_hi guard_half guard_double E_rise_over_bound "
                            "wall_s");
  printf("\n%-6s %9s %10s %10s %10s %10s %6s %6s %5s %5s %9s %6s\n", "sweep", "h", "T0", "s_t", "dt_max", "dt_est",
         "ratio", "st_hi", "half", "dbl", "Erise/B", "wall");
  /* sweep 0: h at the design's tension; sweep 1: link stiffness x 4, x 16 and
   * targets alone at h = 0.09375 (x 1 is sweep 0's run) */
  double hs[4] = {0.1875, 0.09375, 0.046875, 0.0234375};
  int nh = full ? 4 : 3;
  double mult[3] = {4, 16, 0};
  double dm[8], de[8], rmin = 1e300, rmax = 0, dt_paper_h = NAN;
  int nr = 0;
  for (int sw = 0; sw < 2; sw++)
    for (int q = 0; q < (sw == 0 ? nh : 3); q++) {
      double tw = vh_now(), m = sw == 0 ? 1 : mult[q];
      sheet_params p = {sw == 0 ? hs[q] : hs[1], m * Tk, st, 120 * IBV_MMHG, nb, 0};
      double est = estimate(p.h, m * T0, st, c);
      int steps_hi = 0;
      double dtmax = bisect(cs, &p, est / 4, est * 4, &steps_hi, &ok);
      if (!(dtmax > 0)) {
        printf("bisection failed\n");
        return 1;
      }
      /* the guard, on runs 4x longer than the bisection's, at both loads */
      trial_out half, dbl;
      sheet_params pl = p;
      pl.steps = 4 * nb;
      pl.energy = 1;
      int gh = 1;
      double rise = 0;
      char name[160];
      for (int l = 0; l < 2; l++) {
        pl.dP = (l ? 120 : 80) * IBV_MMHG;
        if (trial(&pl, 0.5 * dtmax, &half)) return 1;
        snprintf(name, sizeof name, "h=%g x%g dP=%d mmHg: 0.5 dt_max, %d steps: guard silent", p.h, m, l ? 120 : 80,
                 pl.steps);
        gh &= vh_check(cs, name, half.status, "0", half.status == IBV_OK, 0);
        double r = (half.Emax - half.Eflat) / (half.B - half.Eflat);
        snprintf(name, sizeof name, "h=%g x%g dP=%d mmHg: max (E_el - E_flat) / (B - E_flat)", p.h, m, l ? 120 : 80);
        gh &= vh_check(cs, name, r, "<= 1 (derived bound)", r <= 1, 0);
        rise = vh_max(rise, r);
      }
      ok &= gh;
      pl.energy = 0;
      pl.dP = 120 * IBV_MMHG;
      if (trial(&pl, 2 * dtmax, &dbl)) return 1;
      int named = strstr(dbl.msg, "step") != NULL;
      double wall = vh_now() - tw;
      snprintf(name, sizeof name, "h=%g x%g: 2 dt_max, %d steps: guard fires", p.h, m, pl.steps);
      ok &= vh_check(cs, name, dbl.status, "6 (IBV_EBLOWUP), names the step", dbl.status == IBV_EBLOWUP && named, wall);
      double ratio = dtmax / est;
      printf("%-6s %9.6f %10.4g %10.4g %10.4e %10.4e %6.3f %6d %5d %5d %9.3f %6.2f\n", sw == 0 ? "h" : "stiff", p.h,
             m * T0, st, dtmax, est, ratio, steps_hi, gh ? 0 : 1, dbl.status, rise, wall);
      if (dbl.status == IBV_EBLOWUP) printf("        guard at 2 dt_max: %.160s\n", dbl.msg);
      if (tab)
        fprintf(tab, "%s %.8g %.6g %.6g %.6e %.6e %.4f %d %d %d %.4f %.3f\n", sw == 0 ? "h" : "stiffness", p.h, m * T0,
                st, dtmax, est, ratio, steps_hi, gh ? 0 : 1, dbl.status, rise, wall);
      vh_error_time(cs, p.h, ratio, wall);
      snprintf(name, sizeof name, "h=%g links x%g: dt_max/dt_est", p.h, m);
      ok &= vh_check(cs, name, ratio, "in [0.7, 1.4]", ratio >= 0.7 && ratio <= 1.4, wall);
      rmin = vh_min(rmin, ratio);
      rmax = vh_max(rmax, ratio);
      dm[nr] = dtmax;
      de[nr++] = est;
      if (sw == 0 && fabs(p.h - 0.046875) < 1e-9) dt_paper_h = dtmax;
    }
  double sl = vh_loglog_slope(de, dm, nr);
  ok &= vh_check(cs, "slope dlog dt_max / dlog dt_est over h and stiffness", sl, "1 +- 0.15", fabs(sl - 1) <= 0.15, 0);
  ok &= vh_check(cs, "ratio dt_max/dt_est spread max/min", rmax / rmin, "<= 1.4", rmax / rmin <= 1.4, 0);
  /* the paper's valve at h = 0.046875: a 3-D sheet's diagonal mode bends
   * both tensions, T_c + T_r, of its stiffest links */
  double e3 = estimate(0.046875, T0max + T0rmax, st, c);
  ok &= vh_check(cs, "paper's 5e-6 s / sheet dt_max at h = 0.046875", DT_PAPER / dt_paper_h,
                 "<= 1 (the valve is no more stable than its mean sheet)", DT_PAPER / dt_paper_h <= 1, 0);
  ok &= vh_check(cs, "paper's 5e-6 s / dt_est 3-D sheet, stiffest links, h = 0.046875", DT_PAPER / e3,
                 "<= 1 (the paper ran stably at 5e-6 s)", DT_PAPER / e3 <= 1, 0);
  vh_check(cs, "dt_est 3-D sheet, mean links (circ + radial), h = 0.046875, s", estimate(0.046875, T0 + T0r, st, c),
           "reported", 1, 0);
  printf("total %.1f s\n", vh_now() - t0);
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
