/* fsi_circulation.c -- verification case "fsi-circulation": the Windkessel coupled to the
 * fluid keeps its discrete identities inside real runs of the empty channel and of the valve.
 *
 * The loop (fsi.h, model.md §S5, §S7). Each step drives the fluid with
 * f_z = (P_lv(t^n) - P_ao^n) / H, measures the flux Q^{n+1} through the annulus disk from
 * u^{n+1}, and advances the RCR Windkessel by backward Euler (circulation.h):
 *     C (P_wk^{n+1} - P_wk^n) / dt = Q^{n+1} - P_wk^{n+1} / R_d,
 *     P_ao^{n+1} = P_wk^{n+1} + R_p Q^{n+1}.
 *
 * What follows, and to what accuracy.
 *  (1) Ohm's law at the outlet, P_ao = P_wk + R_p Q, on every step: it is how P_ao is formed,
 *      so it holds to round-off: |P_ao - P_wk - R_p Q| <= 4 eps |P_ao| (a product and a sum).
 *      It checks that the state a program reads (ibv_fsi_state) is the Windkessel's own and
 *      belongs to the Q that drove it.
 *  (2) Charge balance, summed over the run: multiplying the backward-Euler step by dt and
 *      summing telescopes exactly,
 *          sum_{n=1}^{N} Q^n dt = C (P_wk^N - P_wk^0) + sum_{n=1}^{N} P_wk^n dt / R_d,
 *      the discrete form of  int Q dt = C dP_wk + int P_wk / R_d dt  with the right-endpoint
 *      rule that backward Euler implies. It holds to round-off: each step rounds its three
 *      terms by a few eps, so the residual is at most
 *          8 eps sum_n (C |P_wk^n| + dt |Q^n| + dt |P_wk^n| / R_d)       (asserted).
 *  (3) The same balance with the continuous integrals: the exact solution of the Windkessel
 *      ODE driven by the run's own Q (linear between the steps; the ODE integrated exactly,
 *      P(t_{n+1}) = R_d (Q^{n+1} - tau b) + (P(t_n) - R_d (Q^n - tau b)) e^{-dt/tau},
 *      b = (Q^{n+1} - Q^n)/dt, tau = R_d C) differs from backward Euler's P_wk by O(dt):
 *      backward Euler is first order. Asserted: order 1 +- 0.2 over dt = 4, 2, 1 x 1e-5 s.
 *  (4) The coupled state: the drive uses P_ao from the previous step and P_lv at t^n (both
 *      first-order lags), and the Windkessel is first order, while the fluid is second order;
 *      so P_ao(t_end) and Q(t_end) converge at first order in dt. Asserted: self-convergence
 *      order 1 +- 0.2 from the three runs (the two differences).
 * Runs (CI): the empty channel nx = 24 (h = 0.1875 cm) for 5 ms at dt = 4e-5, 2e-5, 1e-5 s
 * without the start-up clamp and straightener (the reverse flow grows from rest to about
 * -300 ml/s), and the standard valve designed at N = 48 (as verify/fsi_valve.c) on the same
 * grid, with the clamp, for 5 ms at dt = 2e-5 s, for (1) and (2) with a structure in the box.
 * Why the channel runs have no clamp: the clamp's rate is per step (eta = 0.25 rho/dt,
 * boxforce.h), so while it acts the flow is O(dt) by construction (measured with it:
 * Q(5 ms) = -22.8, -11.8, -6.0 ml/s at dt = 4, 2, 1 x 1e-5 s) and converges to no flow; (3)
 * then shows order 2 (the BE error times a Q that is itself O(dt)), not the Windkessel's
 * order. SCALE=full runs 20 ms. Failure: any bound missed, a run that stops.
 *
 * Output: verify/results/fsi-circulation.dat
 *   run dt steps ohm_rel charge_resid charge_bound be_vs_exact_dyn P_ao_end_mmHg Q_end_ml_s wall_s */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cardio/circulation.h"
#include "cardio/fsi.h"
#include "harness.h"
#include "ib/structure.h"
#include "valve/h5io.h"
#include "valve/valve.h"

typedef struct result {
  double ohm_rel;      /* max |P_ao - P_wk - R_p Q| / |P_ao| */
  double charge_resid; /* |sum Q dt - C dP_wk - sum P_wk dt / R_d|, ml */
  double charge_bound; /* the round-off bound of (2), ml */
  double charge;       /* sum |Q| dt, ml */
  double be_err;       /* max_n |P_wk^n - P_exact(t_n)|, dyn/cm^2 */
  double p_ao, q;      /* at t_end: mmHg, ml/s */
  double wall;
  long steps;
} result;

static int run(const ibv_structure *s, int nx, double dt, double t_end, int straightener, result *r) {
  double t0 = vh_now();
  ibv_fsi_params p;
  ibv_fsi_params_default(&p);
  p.nx = nx;
  p.dt = dt;
  p.threads = 1;
  p.fft_estimate = 1;
  p.straightener = straightener;
  ibv_fsi *f;
  ibv_err e;
  if (ibv_fsi_create(&f, &p, s, &e)) {
    fprintf(stderr, "fsi-circulation: %s\n", e.msg);
    return 1;
  }
  ibv_rcr w; /* the parameters the loop uses */
  ibv_rcr_preset(&w, p.load);
  const double Rp = w.R_p, Rd = w.R_d, C = w.C, tau = Rd * C, E = exp(-dt / tau);
  ibv_fsi_state st;
  ibv_fsi_state_get(f, &st);
  double P0 = st.P_wk, Pex = st.P_wk, Qprev = st.Q, sQ = 0, sP = 0, sabs = 0, bound = 0;
  r->ohm_rel = 0;
  r->be_err = 0;
  r->steps = lround(t_end / dt);
  for (long n = 0; n < r->steps; n++) {
    if (ibv_fsi_step(f, &e)) {
      fprintf(stderr, "fsi-circulation: %s\n", e.msg);
      ibv_fsi_free(f);
      return 1;
    }
    ibv_fsi_state_get(f, &st);
    r->ohm_rel = vh_max(r->ohm_rel, fabs(st.P_ao - st.P_wk - Rp * st.Q) / fabs(st.P_ao));
    sQ += st.Q * dt;
    sP += st.P_wk * dt / Rd;
    sabs += fabs(st.Q) * dt;
    bound += 8 * DBL_EPSILON * (C * fabs(st.P_wk) + dt * fabs(st.Q) + dt * fabs(st.P_wk) / Rd);
    double b = (st.Q - Qprev) / dt;
    Pex = Rd * (st.Q - tau * b) + (Pex - Rd * (Qprev - tau * b)) * E;
    r->be_err = vh_max(r->be_err, fabs(st.P_wk - Pex));
    Qprev = st.Q;
  }
  r->charge_resid = fabs(sQ - C * (st.P_wk - P0) - sP);
  r->charge_bound = bound;
  r->charge = sabs;
  r->p_ao = st.P_ao / IBV_MMHG;
  r->q = st.Q;
  ibv_fsi_free(f);
  r->wall = vh_now() - t0;
  return 0;
}

static void row(FILE *tab, const char *label, double dt, const result *r) {
  printf("  %-8s %8.1e %6ld %10.2e %10.2e %10.2e %11.4e %10.4f %11.4f %7.2f\n", label, dt, r->steps, r->ohm_rel,
         r->charge_resid, r->charge_bound, r->be_err, r->p_ao, r->q, r->wall);
  if (tab)
    fprintf(tab, "%s %.3e %ld %.4e %.4e %.4e %.6e %.8f %.8f %.3f\n", label, dt, r->steps, r->ohm_rel, r->charge_resid,
            r->charge_bound, r->be_err, r->p_ao, r->q, r->wall);
}

/* (1) and (2) for one run */
static int identities(const char *cs, const char *label, const result *r) {
  char q[128];
  int ok = 1;
  snprintf(q, sizeof q, "%s: max |P_ao - P_wk - R_p Q| / P_ao", label);
  ok &= vh_check(cs, q, r->ohm_rel, "<= 4 eps", r->ohm_rel <= 4 * DBL_EPSILON, r->wall);
  snprintf(q, sizeof q, "%s: charge balance residual (ml; sum|Q|dt = %.3g ml)", label, r->charge);
  char b[64];
  snprintf(b, sizeof b, "<= round-off bound %.2e", r->charge_bound);
  ok &= vh_check(cs, q, r->charge_resid, b, r->charge_resid <= r->charge_bound, r->wall);
  return ok;
}

int main(void) {
  ibv_keep_freed_memory();
  const char *cs = "fsi-circulation";
  int full = vh_full_scale(), nx = 24, N = 48;
  double t_end = full ? 0.02 : 0.005;
  FILE *tab = vh_table_open(cs,
                            "run dt steps ohm_rel charge_resid charge_bound be_vs_exact_dyn P_ao_end_mmHg "
                            "Q_end_ml_s wall_s");
  printf("  %-8s %8s %6s %10s %10s %10s %11s %10s %11s %7s\n", "run", "dt", "steps", "ohm_rel", "charge_res", "bound",
         "BE-exact", "P_ao mmHg", "Q ml/s", "wall_s");
  int ok = 1;
  /* the empty channel at three time steps */
  double dts[3] = {4e-5, 2e-5, 1e-5}, be[3], pa[3], qq[3], wall = 0;
  for (int j = 0; j < 3; j++) {
    result r;
    if (run(NULL, nx, dts[j], t_end, 0, &r)) return 1;
    row(tab, "channel", dts[j], &r);
    ok &= identities(cs, "channel", &r);
    be[j] = r.be_err;
    pa[j] = r.p_ao;
    qq[j] = r.q;
    wall += r.wall;
  }
  double obe = vh_loglog_slope(dts, be, 3);
  ok &= vh_check(cs, "channel: order in dt of |P_wk(BE) - P_wk(exact ODE, same Q)|", obe, "1 +- 0.2 (backward Euler)",
                 fabs(obe - 1) <= 0.2, wall);
  double op = log(fabs(pa[0] - pa[1]) / fabs(pa[1] - pa[2])) / log(2.0);
  double oq = log(fabs(qq[0] - qq[1]) / fabs(qq[1] - qq[2])) / log(2.0);
  ok &= vh_check(cs, "channel: self-convergence order in dt of P_ao(t_end)", op, "1 +- 0.2 (first-order lags)",
                 fabs(op - 1) <= 0.2, wall);
  ok &= vh_check(cs, "channel: self-convergence order in dt of Q(t_end)", oq, "1 +- 0.2 (first-order lags)",
                 fabs(oq - 1) <= 0.2, wall);
  vh_error_time(cs, 24, fabs(pa[1] - pa[2]), wall);
  /* the valve, designed and exported as ibvalve design does */
  ibv_valve_params vp;
  ibv_valve_params_default(&vp);
  vp.loaded.N = N;
  ibv_valve v;
  ibv_err e;
  char path[1024];
  const char *dir = getenv("IBV_RESULTS");
  snprintf(path, sizeof path, "%s/fsi-circulation-N%d.h5", dir && *dir ? dir : "verify/results", N);
  ibv_structure s;
  double tv = vh_now();
  if (ibv_valve_design(&v, &vp, &e) || ibv_h5_write_valve(path, &v, &e) || ibv_structure_read(path, &s, &e)) {
    fprintf(stderr, "fsi-circulation: %s\n", e.msg);
    return 1;
  }
  ibv_valve_free(&v);
  printf("  (valve N = %d designed in %.1f s: %zu markers)\n", N, vh_now() - tv, s.n);
  result r;
  if (run(&s, nx, 2e-5, t_end, 1, &r)) return 1;
  ibv_structure_free(&s);
  row(tab, "valve", 2e-5, &r);
  ok &= identities(cs, "valve", &r);
  if (tab) fclose(tab);
  return ok ? 0 : 1;
}
