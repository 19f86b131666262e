/* circulation.c -- verification of the circulation model (paper/model.md §S7, §S9).
 *
 * Case windkessel-decay. With no flow the Windkessel relaxes,
 *   C dP/dt = -P/R_d  =>  P(t) = P_0 exp(-t/(R_d C)),
 * and backward Euler must approach this at first order in dt. We integrate
 * one diastole (0.48 s) of the normal, hypo- and hypertensive models with
 * halving dt and fit the observed order. (The three models share the time
 * constant R_d C = 2.15 s by construction, so their relative errors agree.)
 *
 * Case windkessel-sine. With a forcing flow Q(t) = Q_0 sin(w t) the linear
 * ODE has the exact solution
 *   P(t) = P_h e^{-t/tau} + Q_0 R_d (sin(w t) - w tau cos(w t))/(1 + w^2 tau^2),
 * tau = R_d C, with P_h fixed by P(0). The aortic pressure P + R_p Q is
 * checked at first order as well.
 *
 * Case lv-pressure. The ventricular pressure series is recomputed from the
 * Yellin-based control points (linear samples every 5 us, cos^2 smoothing of
 * radius 0.05 s, rectangle-rule coefficients) and compared with the
 * coefficient files recomputed from the authors' scripts
 * (verify/data/lv_pressure_fourier_*.txt): agreement to round-off shows that
 * the recipe, including the one-sample shift of the authors' Matlab
 * convolution, is reproduced exactly. The extremes of p(t) (a_0 + 599 pairs,
 * as the IBAMR reader uses them) are compared with paper/model.md §S9. */
#include <math.h>
#include <stdio.h>

#include "cardio/circulation.h"
#include "harness.h"

static double decay_error(ibv_load load, double dt, double t_end) {
  ibv_rcr w;
  ibv_rcr_preset(&w, load);
  double P0 = w.P_wk;
  int steps = (int)lround(t_end / dt);
  for (int i = 0; i < steps; i++) ibv_rcr_step(&w, 0, dt);
  double exact = P0 * exp(-steps * dt / (w.R_d * w.C));
  return fabs(w.P_wk - exact) / P0;
}

static int decay_case(void) {
  const char *cs = "windkessel-decay", *names[3] = {"normal", "hypo", "hyper"};
  ibv_load loads[3] = {IBV_LOAD_NORMAL, IBV_LOAD_HYPO, IBV_LOAD_HYPER};
  FILE *tab = vh_table_open(cs, "load dt rel_error observed_order wall_s");
  int ok = 1;
  printf("\n  %-7s %-10s %-12s %s\n", "load", "dt", "rel error", "order");
  for (int l = 0; l < 3; l++) {
    double t0 = vh_now(), dts[5], errs[5];
    for (int q = 0; q < 5; q++) {
      dts[q] = 1e-3 / (1 << q);
      double t_run = vh_now();
      errs[q] = decay_error(loads[l], dts[q], 0.48);
      if (l == 0) vh_error_time(cs, 1 / dts[q], errs[q], vh_now() - t_run);
      double order = q ? vh_order(errs[q - 1], dts[q - 1], errs[q], dts[q]) : NAN;
      printf("  %-7s %-10.3e %-12.4e %.3f\n", names[l], dts[q], errs[q], order);
      if (tab) fprintf(tab, "%d %.6e %.6e %.4f %.4f\n", l, dts[q], errs[q], order, vh_now() - t0);
    }
    if (tab) fprintf(tab, "\n\n");
    double slope = vh_loglog_slope(dts, errs, 5);
    char q[64];
    snprintf(q, sizeof q, "order_%s", names[l]);
    ok &= vh_check(cs, q, slope, "1 +- 0.05", fabs(slope - 1) <= 0.05, vh_now() - t0);
    snprintf(q, sizeof q, "rel_error_dt1.25e-4_%s", names[l]);
    ok &= vh_check(cs, q, errs[3], "<= 1e-4", errs[3] <= 1e-4, vh_now() - t0);
  }
  if (tab) fclose(tab);
  return ok;
}

static int sine_case(void) {
  const char *cs = "windkessel-sine";
  double Q0 = 300, omega = 2 * IBV_PI / 0.8, t_end = 1.6;
  FILE *tab = vh_table_open(cs, "dt max_rel_error_P_ao observed_order wall_s");
  double t0 = vh_now(), dts[5], errs[5];
  printf("\n  %-10s %-12s %s\n", "dt", "max rel err", "order");
  for (int q = 0; q < 5; q++) {
    ibv_rcr w;
    ibv_rcr_preset(&w, IBV_LOAD_NORMAL);
    double tau = w.R_d * w.C, P0 = w.P_wk, amp = Q0 * w.R_d / (1 + omega * omega * tau * tau);
    double Ph = P0 + amp * omega * tau; /* P(0) = P0 */
    double dt = dts[q] = 1e-3 / (1 << q), err = 0;
    int steps = (int)lround(t_end / dt);
    for (int i = 1; i <= steps; i++) {
      double t = i * dt, Q = Q0 * sin(omega * t);
      ibv_rcr_step(&w, Q, dt);
      double P = Ph * exp(-t / tau) + amp * (sin(omega * t) - omega * tau * cos(omega * t));
      err = vh_max(err, fabs(w.P_ao - (P + w.R_p * Q)) / P0);
    }
    errs[q] = err;
    double order = q ? vh_order(errs[q - 1], dts[q - 1], errs[q], dts[q]) : NAN;
    printf("  %-10.3e %-12.4e %.3f\n", dt, err, order);
    if (tab) fprintf(tab, "%.6e %.6e %.4f %.4f\n", dt, err, order, vh_now() - t0);
  }
  if (tab) fclose(tab);
  double slope = vh_loglog_slope(dts, errs, 5);
  return vh_check(cs, "order_P_ao", slope, "1 +- 0.05", fabs(slope - 1) <= 0.05, vh_now() - t0);
}

static int lv_case(void) {
  const char *cs = "lv-pressure";
  const char *files[3] = {"verify/data/lv_pressure_fourier_normal.txt",
                          "verify/data/lv_pressure_fourier_hypotensive.txt",
                          "verify/data/lv_pressure_fourier_hypertensive.txt"};
  const char *names[3] = {"normal", "hypo", "hyper"};
  ibv_load loads[3] = {IBV_LOAD_NORMAL, IBV_LOAD_HYPO, IBV_LOAD_HYPER};
  const double ref_max[3] = {127.74, 63.88, 255.47};
  int ok = 1;
  FILE *tab = vh_table_open(cs, "t_s p_normal_mmHg p_hypo_mmHg p_hyper_mmHg");
  ibv_fourier series[3];
  printf("\n");
  for (int l = 0; l < 3; l++) {
    double t0 = vh_now();
    ibv_fourier ref;
    ibv_err e;
    if (ibv_fourier_read(&ref, files[l], &e) ||
        ibv_fourier_lv_pressure(&series[l], loads[l], IBV_LV_FOURIER_TERMS, -1, &e)) {
      fprintf(stderr, "lv-pressure: %s\n", e.msg);
      return 0;
    }
    double diff = fabs(series[l].a0 - ref.a0);
    for (int n = 0; n < IBV_LV_FOURIER_TERMS; n++)
      diff = vh_max(diff, vh_max(fabs(series[l].a[n] - ref.a[n]), fabs(series[l].b[n] - ref.b[n])));
    double pmax = -1e9, tmax = 0;
    for (int i = 0; i < 8000; i++) {
      double t = i * 1e-4, p = ibv_fourier_eval(&series[l], t, IBV_LV_FOURIER_USED);
      if (p > pmax) {
        pmax = p;
        tmax = t;
      }
    }
    char q[64], bound[64];
    snprintf(q, sizeof q, "max_coeff_diff_%s_mmHg", names[l]);
    ok &= vh_check(cs, q, diff, "<= 1e-10", diff <= 1e-10, vh_now() - t0);
    snprintf(q, sizeof q, "p_max_%s_mmHg", names[l]);
    snprintf(bound, sizeof bound, "%.2f +- 0.01", ref_max[l]);
    ok &= vh_check(cs, q, pmax, bound, fabs(pmax - ref_max[l]) <= 0.01, vh_now() - t0);
    if (l == 0) {
      ok &= vh_check(cs, "a0_normal_mmHg", series[0].a0, "38.2875 +- 5e-5", fabs(series[0].a0 - 38.2875) <= 5e-5,
                     vh_now() - t0);
      ok &= vh_check(cs, "t_of_max_normal_s", tmax, "0.716 +- 0.001", fabs(tmax - 0.716) <= 0.001, vh_now() - t0);
    }
    ibv_fourier_free(&ref);
  }
  for (int i = 0; tab && i <= 800; i++) {
    double t = i * 1e-3;
    fprintf(tab, "%.3f %.6f %.6f %.6f\n", t, ibv_fourier_eval(&series[0], t, IBV_LV_FOURIER_USED),
            ibv_fourier_eval(&series[1], t, IBV_LV_FOURIER_USED), ibv_fourier_eval(&series[2], t, IBV_LV_FOURIER_USED));
  }
  if (tab) fclose(tab);
  for (int l = 0; l < 3; l++) ibv_fourier_free(&series[l]);
  return ok;
}

int main(void) {
  int ok = decay_case();
  ok &= sine_case();
  ok &= lv_case();
  return ok ? 0 : 1;
}
