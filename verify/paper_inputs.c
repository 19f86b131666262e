/* paper_inputs.c -- the two sets of constants the paper derives from outside
 * data, recomputed by the paper's own recipes (paper/model.md §C6, §S7).
 *
 * Case lambda-fit. The exponential rates of the collagen law, lambda_c =
 * 57.46 and lambda_r = 22.40 in the paper, come from nonlinear least-squares
 * fits of sigma = A (exp(lambda E) - 1) to May-Newman et al.'s strip-biaxial
 * data of specimen P35 (verify/data/may_newman_2009_P35_digitized.txt, the
 * first point of each curve replaced by (0, 0) as the authors do). We fit
 * them again (src/valve/lambda_fit.h: variable projection, global in lambda)
 * and compare with the constants the code uses (IBV_LAMBDA_*).
 * Failure: a fitted rate more than 1e-4 (relative) from its constant, or a
 * constant whose residual is not within 1e-6 of the fit's minimum.
 *
 * Case windkessel-recipe. R_p, R_d and C of the normal, hypo- and
 * hypertensive loads from the paper's recipe (src/cardio/rcr_design.h:
 * target pressures, weighted mean pressure, R_p/R_d = 77/1185, the
 * capacitance formula with P_1, P_2 and the time in diastole), against the
 * values the simulations use (ibv_rcr_preset, the authors' inputs).
 * Failure: any relative difference above 1e-9.
 *
 * Writes verify/results/lambda-fit.dat (data and fitted curves) and
 * verify/results/paper-inputs.dat (key, value, unit, what) for make paper. */
#include <math.h>
#include <stdio.h>

#include "cardio/rcr_design.h"
#include "harness.h"
#include "valve/constitutive.h"
#include "valve/lambda_fit.h"

#define DATA "verify/data/may_newman_2009_P35_digitized.txt"

static int lambda_case(FILE *num) {
  double t0 = vh_now();
  ibv_stress_curve rad, circ;
  ibv_err e;
  if (ibv_may_newman_read(DATA, &rad, &circ, &e)) {
    fprintf(stderr, "lambda-fit: %s\n", e.msg);
    return vh_check("lambda-fit", "data file read", 0, "readable", 0, vh_now() - t0);
  }
  ibv_exp_fit fit[2];
  const ibv_stress_curve *cv[2] = {&circ, &rad};
  const double constant[2] = {IBV_LAMBDA_CIRC, IBV_LAMBDA_RADIAL};
  const char *dir[2] = {"circ", "radial"};
  int ok = 1;
  for (int d = 0; d < 2; d++)
    if (ibv_exp_fit_rate(cv[d]->E, cv[d]->stress, cv[d]->n, 1, 1, 500, &fit[d], &e)) {
      fprintf(stderr, "lambda-fit: %s\n", e.msg);
      return vh_check("lambda-fit", "fit converged", 0, "converged", 0, vh_now() - t0);
    }
  double wall = vh_now() - t0;
  printf(
      "lambda-fit: sigma = A (exp(lambda E) - 1), May-Newman P35, first point -> (0, 0)\n"
      "  dir      n   A (Pa)       lambda (fit)        lambda (code)       rel. diff   rms (Pa)  R^2\n");
  for (int d = 0; d < 2; d++) {
    double rel = fit[d].lambda / constant[d] - 1;
    double rss_const = ibv_exp_fit_profile(cv[d]->E, cv[d]->stress, cv[d]->n, 1, constant[d], NULL);
    printf("  %-7s %2d  %.6e  %.12f  %.12f  %+.2e  %8.2f  %.5f\n", dir[d], fit[d].n, fit[d].A, fit[d].lambda,
           constant[d], rel, fit[d].rms, fit[d].r2);
    char q[128];
    snprintf(q, sizeof q, "lambda_%s fitted / constant - 1", dir[d]);
    ok &= vh_check("lambda-fit", q, rel, "|x| <= 1e-4", fabs(rel) <= 1e-4, wall);
    snprintf(q, sizeof q, "RSS(constant lambda_%s) / RSS(fit) - 1", dir[d]);
    double excess = rss_const / fit[d].rss - 1;
    ok &= vh_check("lambda-fit", q, excess, "-1e-12 <= x <= 1e-6 (0 but for round-off)", excess >= -1e-12 && excess <= 1e-6,
                   wall);
    fprintf(num, "lambda_%s_fit\t%.12g\t1\tleast-squares rate fitted to May-Newman P35 (%s)\n", dir[d], fit[d].lambda,
            dir[d]);
    fprintf(num, "lambda_%s_fit_A\t%.6e\tPa\tstress scale A of that fit\n", dir[d], fit[d].A);
    fprintf(num, "lambda_%s_fit_rms\t%.6g\tPa\trms residual of that fit (%d points)\n", dir[d], fit[d].rms, fit[d].n);
    fprintf(num, "lambda_%s_fit_r2\t%.6f\t1\tR^2 of that fit\n", dir[d], fit[d].r2);
    fprintf(num, "lambda_%s_const_rms\t%.6g\tPa\trms residual at the code's constant rate\n", dir[d],
            sqrt(rss_const / fit[d].n));
  }
  FILE *t =
      vh_table_open("lambda-fit", "index 0: circ data E stress_Pa; 1: radial data; 2: E fit_circ fit_radial (Pa)");
  if (t) {
    for (int d = 0; d < 2; d++) {
      for (int i = 0; i < cv[d]->n; i++)
        fprintf(t, "%.6f %.6g\n", i == 0 ? 0.0 : cv[d]->E[i], i == 0 ? 0.0 : cv[d]->stress[i]);
      fprintf(t, "\n\n");
    }
    for (int s = 0; s <= 200; s++) {
      double E = 0.65 * s / 200;
      fprintf(t, "%.5f %.6g %.6g\n", E, E <= 0.23 ? fit[0].A * expm1(fit[0].lambda * E) : NAN,
              fit[1].A * expm1(fit[1].lambda * E));
    }
    fclose(t);
  }
  return ok;
}

static int windkessel_case(FILE *num) {
  double t0 = vh_now();
  const ibv_load loads[3] = {IBV_LOAD_NORMAL, IBV_LOAD_HYPO, IBV_LOAD_HYPER};
  const char *name[3] = {"normal", "hypotensive", "hypertensive"};
  int ok = 1;
  printf("windkessel-recipe: R_p, R_d (dyn s cm^-5), C (cm^5/dyn) from the recipe, and the values run\n");
  for (int l = 0; l < 3; l++) {
    ibv_rcr_recipe r;
    ibv_rcr_derived d;
    ibv_rcr w;
    ibv_err e;
    ibv_rcr_recipe_preset(&r, loads[l]);
    if (ibv_rcr_derive(&r, &d, &e)) {
      fprintf(stderr, "windkessel-recipe: %s\n", e.msg);
      return vh_check("windkessel-recipe", name[l], 0, "derivable", 0, vh_now() - t0);
    }
    ibv_rcr_preset(&w, loads[l]);
    double rel = vh_max(fabs(d.R_p / w.R_p - 1), vh_max(fabs(d.R_d / w.R_d - 1), fabs(d.C / w.C - 1)));
    printf("  %-12s P_mean %6.1f mmHg  R_p %.10g (%.10g)  R_d %.10g (%.10g)  C %.12g (%.12g)\n", name[l], d.P_mean,
           d.R_p, w.R_p, d.R_d, w.R_d, d.C, w.C);
    char q[128];
    snprintf(q, sizeof q, "%s: max rel. diff of R_p, R_d, C to the code", name[l]);
    ok &= vh_check("windkessel-recipe", q, rel, "<= 1e-9", rel <= 1e-9, vh_now() - t0);
    fprintf(num, "rcr_%s_P_mean\t%.6g\tmmHg\tmean target pressure (%s)\n", name[l], d.P_mean, name[l]);
    fprintf(num, "rcr_%s_R_p\t%.10g\tdyn s cm^-5\tproximal resistance from the recipe\n", name[l], d.R_p);
    fprintf(num, "rcr_%s_R_d\t%.10g\tdyn s cm^-5\tdistal resistance from the recipe\n", name[l], d.R_d);
    fprintf(num, "rcr_%s_C\t%.10g\tcm^5/dyn\tcapacitance from the recipe\n", name[l], d.C);
    fprintf(num, "rcr_%s_R_p_code\t%.10g\tdyn s cm^-5\tR_p the simulations use (circulation.c)\n", name[l], w.R_p);
    fprintf(num, "rcr_%s_R_d_code\t%.10g\tdyn s cm^-5\tR_d the simulations use\n", name[l], w.R_d);
    fprintf(num, "rcr_%s_C_code\t%.10g\tcm^5/dyn\tC the simulations use\n", name[l], w.C);
    r.ratio = 0.064; /* the paper's rounded ratio */
    if (!ibv_rcr_derive(&r, &d, &e))
      fprintf(num, "rcr_%s_R_p_ratio0064\t%.10g\tdyn s cm^-5\tR_p with the paper's printed ratio 0.064\n", name[l],
              d.R_p);
  }
  return ok;
}

int main(void) {
  FILE *num = vh_table_open("paper-inputs", "key\tvalue\tunit\twhat");
  if (!num) return 1;
  int ok = lambda_case(num);
  ok &= windkessel_case(num);
  fclose(num);
  return ok ? 0 : 1;
}
