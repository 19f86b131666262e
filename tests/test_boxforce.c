/* test_boxforce.c -- the FSI box's forcing and meter (boxforce.h), a state force of fluid.h.
 *
 *  - the start-up clamp and the flow straightener (paper/model.md §S6) act as specified on a uniform
 *    flow, with the goal from the bottom layer (no meter) and from the metered flux;
 *  - the meter is ibv_fluid_disk_flux and records the flux it measured;
 *  - bad box parameters are refused, naming the parameter;
 *  - the fluid calls a state force once per component and pass (twice in the first step). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cardio/boxforce.h"
#include "check_main.h"
#include "fluid/fluid.h"

static ibv_fluid *make_periodic(ibv_grid *g, const int n[3], double h, const double lo[3]) {
  ibv_err err;
  const int per[3] = {1, 1, 1};
  ck_assert_int_eq(ibv_grid_init(g, n, h, lo, per, &err), IBV_OK);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.threads = 1;
  p.mu = 0;
  p.convection = IBV_CONV_NONE;
  ibv_fluid *fl;
  ck_assert_msg(ibv_fluid_create(&fl, g, &p, &err) == IBV_OK, "%s", err.msg);
  return fl;
}

/* On a uniform flow of a periodic box (mu = 0, no convection, so only the forcing acts):
 * at t = 0 nothing; inside the clamp window u -> u (1 - (1 - t/0.01) 0.25) on every face;
 * after it, u and v on the faces of layer k -> u (1 - 0.25 w(z_lo + k h)) (a z-dependent u, v
 * is divergence-free, so the projection leaves it), w(z) the cosine weight of the 0.2 cm slab;
 * w is at its goal and stays. Without a meter the goal is the mean w of the bottom layer;
 * with one it is the last metered flux over the cross-section: with the flux of w = W0 through
 * the whole cross-section recorded, w relaxes towards W0 in the slab instead of staying at 3. */
static void straightener_case(int meter) {
  ibv_grid g;
  ibv_err err;
  const int n[3] = {4, 4, 40};
  const double lo[3] = {0, 0, -4}, h = 0.025;
  ibv_fluid *fl = make_periodic(&g, n, h, lo);
  ibv_box_params bp;
  ibv_box_params_default(&bp);
  bp.straightener = 1;
  bp.meter = meter;
  bp.meter_centre[2] = -3.5; /* inside this box (never measured here) */
  ibv_box box;
  ck_assert_msg(ibv_box_init(&box, &bp, fl, &err) == IBV_OK, "%s", err.msg);
  ibv_fluid_set_state_force(fl, ibv_box_state_force, &box);
  const double dt = 1e-4, U[3] = {1, 2, 3}, W0 = 2.5, A = 0.1 * 0.1;
  const double times[3] = {0, 0.002, 0.02};
  for (int q = 0; q < 3; q++) {
    for (int c = 0; c < 3; c++)
      for (size_t i = 0; i < ibv_grid_size(&g, c); i++) ibv_fluid_velocity(fl, c)[i] = U[c];
    box.flux = W0 * A; /* as if measured: used only with a meter */
    ibv_fluid_set_time(fl, times[q]);
    ck_assert_int_eq(ibv_fluid_step(fl, dt, NULL, &err), IBV_OK);
    double mean_w_change = 0;
    for (int c = 0; c < 3; c++)
      for (int k = 0; k < n[2]; k++) {
        double expect = U[c];
        if (q == 1) expect = U[c] * (1 - (1 - times[q] / 0.01) * 0.25);
        double z = lo[2] + k * h, zc = lo[2] + 0.1;
        double w = fabs(z - zc) < 0.1 ? 0.5 * (1 + cos(IBV_PI * (z - zc) / 0.1)) : 0;
        if (q == 2 && c < 2) expect = U[c] * (1 - 0.25 * w);
        double got = ibv_fluid_velocity(fl, c)[ibv_grid_index(&g, c, 1, 2, k)];
        if (q == 2 && c == 2 && meter) { /* relaxed towards W0, then projected: a uniform
                                          * shift of w keeps it divergence-free only as a
                                          * whole, so test the slab's mean change */
          mean_w_change += got - U[2];
          continue;
        }
        ck_assert_msg(fabs(got - expect) < 1e-12, "meter %d case %d c %d k %d: %.15g vs %.15g", meter, q, c, k, got,
                      expect);
      }
    if (q == 2 && meter) ck_assert_msg(mean_w_change < -1e-3, "w not pulled towards the goal: %g", mean_w_change);
  }
  ibv_fluid_free(fl);
}

START_TEST(test_straightener_and_clamp) { straightener_case(0); }
END_TEST

START_TEST(test_straightener_goal_from_meter) { straightener_case(1); }
END_TEST

START_TEST(test_meter) {
  ibv_grid g;
  ibv_err err;
  const int n[3] = {36, 36, 8}, per[3] = {0, 0, 1};
  const double lo[3] = {-2.25, -2.25, -4};
  ck_assert_int_eq(ibv_grid_init(&g, n, 0.125, lo, per, &err), IBV_OK);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.convection = IBV_CONV_NONE;
  ibv_fluid *fl;
  ck_assert_int_eq(ibv_fluid_create(&fl, &g, &p, &err), IBV_OK);
  double *w = ibv_fluid_velocity(fl, 2);
  for (size_t i = 0; i < ibv_grid_size(&g, 2); i++) w[i] = 1 + 0.01 * (double)(i % 17);
  ibv_box_params bp;
  ibv_box_params_default(&bp);
  bp.meter = 1;
  bp.meter_centre[0] = 0.1;
  bp.meter_centre[1] = -0.2;
  bp.meter_centre[2] = -3.3;
  ibv_box box;
  ck_assert_int_eq(ibv_box_init(&box, &bp, fl, &err), IBV_OK);
  ck_assert(box.flux == 0);
  double q = ibv_box_measure(&box, fl);
  ck_assert(q == ibv_fluid_disk_flux(fl, bp.meter_centre, 1.25));
  ck_assert(box.flux == q);
  ck_assert(q > 1.0 * IBV_PI * 1.25 * 1.25 && q < 1.17 * IBV_PI * 1.25 * 1.25);
  /* bad parameters: each refused with its name in the message */
  bp.meter_centre[2] = 10;
  ck_assert_int_eq(ibv_box_init(&box, &bp, fl, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "meter plane") != NULL, "%s", err.msg);
  bp.meter_centre[2] = 0;
  bp.meter_radius = 0;
  ck_assert_int_eq(ibv_box_init(&box, &bp, fl, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "meter_radius") != NULL, "%s", err.msg);
  ibv_box_params_default(&bp);
  bp.straightener = 1;
  bp.straightener_height = -1;
  ck_assert_int_eq(ibv_box_init(&box, &bp, fl, &err), IBV_EINPUT);
  ck_assert_msg(strstr(err.msg, "straightener_height") != NULL, "%s", err.msg);
  ibv_fluid_free(fl);
}
END_TEST

/* A state force that only counts its calls per component. */
typedef struct counter {
  int calls[3];
} counter;

static void count_calls(void *ctx, const ibv_fluid *fl, int c, double dt, const double *un, double *rhs) {
  (void)fl, (void)dt, (void)un, (void)rhs;
  ((counter *)ctx)->calls[c]++;
}

START_TEST(test_state_force_calls) {
  ibv_grid g;
  ibv_err err;
  const int n[3] = {4, 4, 4};
  const double lo[3] = {0, 0, 0};
  ibv_fluid *fl = make_periodic(&g, n, 0.25, lo);
  ibv_fluid_free(fl);
  ibv_fluid_params p;
  ibv_fluid_params_default(&p);
  p.fft_estimate = 1;
  p.threads = 1;
  ck_assert_int_eq(ibv_fluid_create(&fl, &g, &p, &err), IBV_OK); /* with convection */
  counter k = {{0, 0, 0}};
  ibv_fluid_set_state_force(fl, count_calls, &k);
  ck_assert_int_eq(ibv_fluid_step(fl, 1e-3, NULL, &err), IBV_OK);
  for (int c = 0; c < 3; c++) ck_assert_int_eq(k.calls[c], 2); /* predictor and corrector */
  ck_assert_int_eq(ibv_fluid_step(fl, 1e-3, NULL, &err), IBV_OK);
  for (int c = 0; c < 3; c++) ck_assert_int_eq(k.calls[c], 3);
  ibv_fluid_set_state_force(fl, NULL, NULL);
  ck_assert_int_eq(ibv_fluid_step(fl, 1e-3, NULL, &err), IBV_OK);
  for (int c = 0; c < 3; c++) ck_assert_int_eq(k.calls[c], 3);
  ibv_fluid_free(fl);
}
END_TEST

static Suite *boxforce_suite(void) {
  Suite *s = suite_create("boxforce");
  TCase *tc = tcase_create("properties");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_straightener_and_clamp);
  tcase_add_test(tc, test_straightener_goal_from_meter);
  tcase_add_test(tc, test_meter);
  tcase_add_test(tc, test_state_force_calls);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(boxforce_suite)
