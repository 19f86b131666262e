/* rcr_design.c -- Windkessel parameters from the paper's recipe (rcr_design.h). */
#include "cardio/rcr_design.h"

#include <math.h>

void ibv_rcr_recipe_preset(ibv_rcr_recipe *r, ibv_load load) {
  double s = load == IBV_LOAD_HYPO ? 0.5 : load == IBV_LOAD_HYPER ? 2.0 : 1.0;
  *r = (ibv_rcr_recipe){6100.0 / 60.0, 120 * s, 80 * s, 0.4, 0.8, 77.0 / 1185.0, 100 * s, 80 * s};
}

int ibv_rcr_derive(const ibv_rcr_recipe *r, ibv_rcr_derived *out, ibv_err *err) {
  if (!(r->Q_mean > 0) || !(r->P_sys > 0) || !(r->P_dia > 0) || !(r->period > 0) || !(r->ratio >= 0) ||
      !(r->f_sys > 0 && r->f_sys < 1) || !(r->P_2 > 0) || !(r->P_1 > r->P_2))
    return ibv_fail(err, IBV_EINPUT,
                    "Windkessel recipe: need Q_mean, pressures, period > 0, 0 < f_sys < 1, ratio >= 0, P_1 > P_2 > 0");
  out->P_mean = r->f_sys * r->P_sys + (1 - r->f_sys) * r->P_dia;
  out->R_total = out->P_mean * IBV_MMHG / r->Q_mean;
  out->R_d = out->R_total / (1 + r->ratio);
  out->R_p = out->R_total - out->R_d;
  out->t_dia = (1 - r->f_sys) * r->period;
  out->C = -out->t_dia / (out->R_d * log(r->P_2 / r->P_1));
  return IBV_OK;
}
