/* boxforce.h -- what the FSI box adds to the Navier-Stokes solver of fluid.h: the start-up
 * clamp and the flow straightener (a face force computed from u^n, given to the fluid as
 * its state force), and the flux meter through the valve (paper/model.md §S6, §S8).
 *
 * With eta = 0.25 rho / dt, the force at step t^n -> t^n + dt is
 *   t^n = 0:                nothing;
 *   0 < t^n < clamp_time:   f = -k u^n, k = (1 - t^n / clamp_time) eta, on every face;
 *   t^n >= clamp_time:      f = -w(z) eta (u^n - u_goal) on the faces whose lower-index z
 *                           coordinate z = z_lo + k h lies below z_lo + height, where
 *                           w(z) = (1 + cos(pi (z - z_c) / (height/2))) / 2, z_c = z_lo +
 *                           height/2, and u_goal = (0, 0, Q / A), A the box's cross-section:
 *                           with a meter Q is the last metered flux (ibv_box_measure, 0
 *                           before the first measurement); without one Q is the flux through
 *                           the bottom layer of w-faces, so u_goal is the mean w there.
 * Meter: Q = ibv_fluid_disk_flux(fluid, meter_centre, meter_radius), the flux of w through
 * the disk r < meter_radius in the plane z = meter_centre[2], measured by the caller after
 * each step.
 *
 *   ibv_box box;
 *   ibv_box_init(&box, &bp, fluid, &err);
 *   ibv_fluid_set_state_force(fluid, ibv_box_state_force, &box);
 *   each step: ibv_fluid_step (or ibv_ib_step), then Q = ibv_box_measure(&box, fluid).
 *
 * The box holds no allocations; the fluid borrows it, so it must outlive the fluid's steps. */
#ifndef IBV_BOXFORCE_H
#define IBV_BOXFORCE_H
#include "fluid/fluid.h"

typedef struct ibv_box_params {
  int straightener;           /* 1: the start-up clamp and the bottom flow straightener */
  double straightener_height; /* cm, thickness of the straightener slab above z_lo (0.2) */
  double clamp_time;          /* s, duration of the start-up clamp (0.01) */
  int meter;                  /* 1: the straightener's goal is the metered flux / A */
  double meter_centre[3];     /* cm, (x_c, y_c, z_m) of the meter disk */
  double meter_radius;        /* cm (1.25) */
} ibv_box_params;

typedef struct ibv_box {
  ibv_box_params p;
  double flux; /* last metered flux, cm^3/s (0 before the first measurement) */
} ibv_box;

/* No straightener, no meter; height 0.2 cm, clamp 0.01 s, meter at (0, 0, 0) with radius
 * 1.25 cm (the paper's values) once switched on. */
void ibv_box_params_default(ibv_box_params *p);

/* Check p against the fluid's box (IBV_EINPUT naming the parameter) and start at flux 0. */
int ibv_box_init(ibv_box *b, const ibv_box_params *p, const ibv_fluid *fl, ibv_err *err);

/* The clamp and straightener as a state force of fluid.h (ctx: the ibv_box). */
void ibv_box_state_force(void *ctx, const ibv_fluid *fl, int c, double dt, const double *un, double *rhs);

/* Q through the meter disk now (cm^3/s, +z positive); recorded as the straightener's goal. */
double ibv_box_measure(ibv_box *b, const ibv_fluid *fl);
#endif
