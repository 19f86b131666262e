/* rcr_design.h -- the Windkessel parameters from the paper's recipe
 * (paper, "Fluid-structure interaction", eq. capacitance_formula, and the
 * hypo-/hypertensive sections; model.md §S7).
 *
 * For a load with systolic and diastolic target pressures P_sys, P_dia
 * (mmHg), held for the fractions f_sys, 1 - f_sys of the beat T:
 *
 *     P_mean  = f_sys P_sys + (1 - f_sys) P_dia
 *     R_total = P_mean / Q_mean
 *     R_d     = R_total / (1 + r),   R_p = R_total - R_d,   r = R_p / R_d
 *     C       = -t / (R_d ln(P_2 / P_1)),   t = (1 - f_sys) T
 *
 * with P_1 the early-diastolic and P_2 the end-diastolic pressure (the exact
 * solution of C dP/dt = -P/R_d over the diastole with no flow). The paper
 * prints C = -t/(R_d log(P_1/P_2)) with P_1 = 100 > P_2 = 80, which is
 * negative; the value it gives (0.0018) is the magnitude, as here. The
 * authors' script uses r = 77/1185 (= 0.06498); the paper rounds it to 0.064. */
#ifndef IBV_RCR_DESIGN_H
#define IBV_RCR_DESIGN_H
#include "cardio/circulation.h"

typedef struct ibv_rcr_recipe {
  double Q_mean;       /* mean flow, ml/s (6100/60) */
  double P_sys, P_dia; /* target pressures, mmHg (120, 80) */
  double f_sys;        /* systolic fraction of the beat (0.4) */
  double period;       /* beat, s (0.8) */
  double ratio;        /* R_p / R_d (77/1185) */
  double P_1, P_2;     /* early- and end-diastolic pressures of C, mmHg (100, 80) */
} ibv_rcr_recipe;

/* The recipe of a load: normal (above), hypotensive (all pressures x 0.5),
 * hypertensive (x 2). */
void ibv_rcr_recipe_preset(ibv_rcr_recipe *r, ibv_load load);

typedef struct ibv_rcr_derived {
  double P_mean;            /* mmHg */
  double R_total, R_p, R_d; /* dyn s cm^-5 */
  double C;                 /* cm^5 dyn^-1 */
  double t_dia;             /* s */
} ibv_rcr_derived;

/* Apply the recipe; IBV_EINPUT for non-positive flows, pressures or times,
 * or P_1 <= P_2. */
int ibv_rcr_derive(const ibv_rcr_recipe *r, ibv_rcr_derived *out, ibv_err *err);
#endif
