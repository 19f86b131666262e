/* target_penalty.c -- verification case "target-penalty": a loaded structure
 * held by target points, and the penalty's 1/kappa_t convergence.
 *
 * Problem. The leaflet sheet of stiff-stability (a line y = Y0 of a one-cell
 * z-periodic slab, the plane sheet extruded in z; doubly periodic square of
 * side L = 2.25 cm, h = L/24, rho = 1, mu = 0.04, IB_5): 2N markers ds = h/2
 * apart joined by springs of the circumferential collagen law at the design's
 * strain E_c = 0.15 and stiffness per unit depth T_k = 17.5 dyn/cm (the
 * N = 192 design's mean kappa_c / ds, printed by stiff-stability), so it is
 * under the tension T0 = T_k (e^{lambda_c E_c} - 1) ~ 9.7e4 dyn/cm. Only every
 * 8th marker is held, by a target of stiffness kappa_t (the annulus of a
 * leaflet); the spans between bulge under the load. A uniform body force
 * g = dP/L in y (the drive of model.md §S5) loads the sheet with dP = 80 mmHg,
 * switched on smoothly (g s(t/t_r), s = 3x^2 - 2x^3, t_r = 10 ms, then 20 ms
 * held) so the sheet's slow mode, which the fluid barely damps, is hardly
 * rung; d and w are the averages over the hold.
 *
 * Exact answer. In the steady state the fluid is at rest and the spread force
 * balances g and the pressure gradient; integrated over the periodic box the
 * pressure drops out, so the targets carry the whole load: sum_t kappa_t d_t
 * = dP L D (D = h the slab depth). The targets are equally spaced in a
 * periodic line, so each is displaced by
 *     d = dP L D / (n_t kappa_t)      (exactly 1/kappa_t),
 * and the free sheet converges to the pinned one (kappa_t = inf) at first
 * order too: its mid-span deflection w(kappa_t) = w_inf + d + O(d^2)
 * (a rigid shift of the pinned solution by the targets' give).
 *
 * Measured for kappa_t = k0 x 1, 4, 16 (k0 = the scaffold's stiffness per
 * unit area, 3 kappa_t,valve / ds_v^2 = 4.2e8 dyn/cm^3, times the 8 ds D a
 * target holds): the targets' mean y displacement d against the exact value
 * (relative error asserted <= 1e-3: what is left of the transient; 2e-3
 * with a 5 ms hold, 2e-4 with 30 ms), its
 * observed order -dlog d / dlog kappa_t on each pair (asserted 1 +- 0.01),
 * and the mid-span deflection's differences w(k) - w(4k), whose order is
 * asserted 1 +- 0.05 (Richardson: first order in 1/kappa_t). dt is 0.4 of
 * the target's explicit limit 2 / sqrt(kappa_t c^2 / (rho h^2 D)) (a point
 * target's kernel mass, c = sum phi^2), capped at 2e-5 s. Failure: any
 * bound missed, or the guard firing.
 *
 * Output: verify/results/target-penalty.dat
 *   kappa_t dt steps d d_exact rel_err order w_mid w_diff w_order wall_s
 * Figure: figures/target-penalty.gp (paper/make_paper.sh draws it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#include "ib/ibstep.h"
#include "ibcase.h"

#define BOX  2.25
#define NX   24
#define EVRY 8
#define TK   17.5  /* dyn/cm */
#define ST   4.2e8 /* dyn/cm^3 */

typedef struct out {
  double d, w, dt, wall;
  int steps;
} out;

static int run(double mult, out *o) {
  double t0 = vh_now(), h = BOX / NX, ds = 0.5 * h, D = h, y0 = 0.5 * BOX + 0.3 * h;
  int nm = 2 * NX, nv = nm + 1, nt = nm / EVRY + 1;
  ibv_grid g;
  int n[3] = {NX, NX, 1}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0};
  ibv_err err;
  if (ibv_grid_init(&g, n, h, lo, per, &err)) return 1;
  ibv_fluid *fl = ibc_fluid(&g, 1.0, 0.04, IBV_CONV_UPWIND3);
  if (!fl) return 1;
  ibv_structure s;
  if (ibv_structure_alloc(&s, (size_t)nv, (size_t)nm, (size_t)nt, &err)) return 1;
  s.lambda_circ = IBV_LAMBDA_CIRC;
  s.lambda_radial = IBV_LAMBDA_RADIAL;
  /* marker nm is marker 0's image one period on (see stiff_stability.c): each
   * of the two carries half of the target at that place */
  double kt = mult * ST * EVRY * ds * D;
  for (int m = 0; m < nv; m++) {
    s.X[3 * m] = (m + 0.25) * ds;
    s.X[3 * m + 1] = y0;
    s.X[3 * m + 2] = 0.5 * h;
  }
  for (int q = 0; q < nt; q++) {
    int m = q * EVRY;
    s.tindex[q] = m;
    s.tkappa[q] = (m == 0 || m == nm) ? 0.5 * kt : kt;
    for (int d = 0; d < 3; d++) s.tX[3 * q + d] = s.X[3 * m + d];
  }
  for (int e = 0; e < nm; e++) {
    s.ends[2 * e] = e;
    s.ends[2 * e + 1] = e + 1;
    s.law[e] = IBV_SPRING_EXP_CIRC;
    s.rest[e] = ds / 1.15;
    s.kappa[e] = TK * D;
  }
  ibv_ib *ib = ibc_ib(fl, &s, "IB_5");
  if (!ib) return 1;
  double c = 0.392548, dtlim = 2 / sqrt(kt * c * c / (h * h * D));
  o->dt = fmin(0.4 * dtlim, 2e-5);
  double tr = 0.010, tend = 0.030, dP = 80 * IBV_MMHG;
  o->steps = (int)ceil(tend / o->dt);
  o->dt = tend / o->steps;
  /* d and w are averaged over the hold [t_r, t_end]: what is left of the slow
   * mode's oscillation averages out */
  const double *X = ibv_ib_positions(ib);
  double ad = 0, aw = 0;
  long na = 0;
  for (int t = 0; t < o->steps; t++) {
    double x = fmin(((t + 0.5) * o->dt) / tr, 1.0), body[3] = {0, dP / BOX * x * x * (3 - 2 * x), 0};
    if (ibv_ib_step(ib, o->dt, body, &err)) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
    if ((t + 1) * o->dt < tr) continue;
    double sd = 0, sw = 0;
    for (int q = 0; q < nt; q++) sd += s.tkappa[q] * (X[3 * s.tindex[q] + 1] - s.tX[3 * q + 1]);
    for (int q = 0; q < nt - 1; q++) sw += X[3 * (q * EVRY + EVRY / 2) + 1] - y0;
    ad += sd / (kt * (nt - 1)); /* the kappa_t-weighted mean: nt - 1 whole targets */
    aw += sw / (nt - 1);
    na++;
  }
  o->d = ad / na;
  o->w = aw / na;
  ibv_ib_free(ib);
  ibv_structure_free(&s);
  ibv_fluid_free(fl);
  o->wall = vh_now() - t0;
  return 0;
}

int main(void) {
  ibc_threads();
  const char *cs = "target-penalty";
  double mult[3] = {1, 4, 16}, h = BOX / NX, dP = 80 * IBV_MMHG;
  int nt = 2 * NX / EVRY, ok = 1;
  out o[3];
  FILE *tab = vh_table_open(cs, "kappa_t dt steps d d_exact rel_err order w_mid w_diff w_order wall_s");
  printf("%11s %10s %6s %12s %12s %10s %7s %12s %12s %7s %6s\n", "kappa_t", "dt", "steps", "d", "d_exact", "rel_err",
         "order", "w_mid", "w_diff", "w_ord", "wall");
  for (int q = 0; q < 3; q++) {
    if (run(mult[q], &o[q])) return 1;
    double kt = mult[q] * ST * EVRY * 0.5 * h * h, dex = dP * BOX * h / (nt * kt), rel = fabs(o[q].d / dex - 1);
    double ord = q ? log(o[q - 1].d / o[q].d) / log(4.0) : NAN;
    double wd = q ? o[q - 1].w - o[q].w : NAN;
    double word = q >= 2 ? log((o[q - 2].w - o[q - 1].w) / wd) / log(4.0) : NAN;
    printf("%11.4e %10.3e %6d %12.5e %12.5e %10.3e %7.4f %12.5e %12.5e %7.4f %6.2f\n", kt, o[q].dt, o[q].steps, o[q].d,
           dex, rel, ord, o[q].w, wd, word, o[q].wall);
    if (tab)
      fprintf(tab, "%.6e %.4e %d %.8e %.8e %.4e %.5f %.8e %.8e %.5f %.3f\n", kt, o[q].dt, o[q].steps, o[q].d, dex, rel,
              ord, o[q].w, wd, word, o[q].wall);
    vh_error_time(cs, kt, rel, o[q].wall);
    char name[96];
    snprintf(name, sizeof name, "kappa_t=%.3g: target displacement rel err vs dP L D/(n_t kappa_t)", kt);
    ok &= vh_check(cs, name, rel, "<= 1e-3", rel <= 1e-3, o[q].wall);
    if (q) {
      snprintf(name, sizeof name, "kappa_t x4 -> %.3g: order of d in 1/kappa_t", kt);
      ok &= vh_check(cs, name, ord, "1 +- 0.01", fabs(ord - 1) <= 0.01, o[q].wall);
    }
    if (q >= 2) {
      snprintf(name, sizeof name, "kappa_t -> %.3g: order of mid-span deflection differences", kt);
      ok &= vh_check(cs, name, word, "1 +- 0.05", fabs(word - 1) <= 0.05, o[q].wall);
    }
  }
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
