/* boxforce.c -- start-up clamp, flow straightener and flux meter of the FSI box (boxforce.h). */
#include "cardio/boxforce.h"

#include <math.h>
#include <string.h>

void ibv_box_params_default(ibv_box_params *p) {
  memset(p, 0, sizeof *p);
  p->straightener = 0;
  p->straightener_height = 0.2;
  p->clamp_time = 0.01;
  p->meter = 0;
  p->meter_radius = 1.25;
}

int ibv_box_init(ibv_box *b, const ibv_box_params *p, const ibv_fluid *fl, ibv_err *err) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  if (p->straightener && !(p->straightener_height > 0))
    return ibv_fail(err, IBV_EINPUT, "box: straightener_height = %g, expected > 0", p->straightener_height);
  if (p->straightener && !(p->clamp_time >= 0))
    return ibv_fail(err, IBV_EINPUT, "box: clamp_time = %g, expected >= 0", p->clamp_time);
  if (p->meter) {
    double zm = p->meter_centre[2], top = g->lo[2] + g->n[2] * g->h;
    if (!(p->meter_radius > 0))
      return ibv_fail(err, IBV_EINPUT, "box: meter_radius = %g, expected > 0", p->meter_radius);
    if (!(zm >= g->lo[2]) || !(zm <= top))
      return ibv_fail(err, IBV_EINPUT, "box: meter plane z = %g, expected inside the box [%g, %g]", zm, g->lo[2], top);
  }
  b->p = *p;
  b->flux = 0;
  return IBV_OK;
}

/* rhs_c += dt/rho * (the start-up clamp or the straightener, from u^n). */
void ibv_box_state_force(void *ctx, const ibv_fluid *fl, int c, double dt, const double *u, double *rhs) {
  const ibv_box *b = ctx;
  const ibv_grid *g = ibv_fluid_grid(fl);
  const double t = ibv_fluid_time(fl);
  const double rho = ibv_fluid_density(fl), s = dt / rho;
  int cnt[3];
  for (int a = 0; a < 3; a++) cnt[a] = ibv_grid_count(g, c, a);
  const int wall_c = !g->periodic[c], nc = g->n[c];
  if (!b->p.straightener || t <= 0) return;
  const double eta = 0.25 * rho / dt;
  if (t < b->p.clamp_time) { /* start-up clamp, whole domain */
    const double kk = (1 - t / b->p.clamp_time) * eta;
    const size_t size = ibv_grid_size(g, c);
#pragma omp parallel for num_threads(ibv_fluid_threads(fl))
    for (size_t id = 0; id < size; id++) rhs[id] -= s * kk * u[id];
    return;
  }
  /* straightener on the faces whose lower-index z coordinate is below z_lo + height */
  const double H2 = 0.5 * b->p.straightener_height, zc = g->lo[2] + H2;
  const double area = g->n[0] * g->h * g->n[1] * g->h;
  double goal = 0;
  if (c == 2 && b->p.meter) {
    goal = b->flux / area;
  } else if (c == 2) { /* no meter: the mean w of the layer k = 0 (every z-plane carries the same
                        * flux when z is periodic) */
    double sum = 0;
    for (int j = 0; j < g->n[1]; j++)
      for (int i = 0; i < g->n[0]; i++) sum += u[ibv_grid_index(g, 2, i, j, 0)];
    goal = sum * g->h * g->h / area;
  }
  for (int k = 0; k < cnt[2]; k++) {
    double z = g->lo[2] + k * g->h;
    if (!(z < g->lo[2] + b->p.straightener_height)) break;
    if (fabs(z - zc) >= H2) continue;
    double w = 0.5 * (1 + cos(IBV_PI * (z - zc) / H2));
    for (int j = 0; j < cnt[1]; j++)
      for (int i = 0; i < cnt[0]; i++) {
        int ic = c == 0 ? i : c == 1 ? j : k;
        if (wall_c && (ic == 0 || ic == nc)) continue;
        size_t id = ibv_grid_index(g, c, i, j, k);
        rhs[id] -= s * w * eta * (u[id] - goal);
      }
  }
}

double ibv_box_measure(ibv_box *b, const ibv_fluid *fl) {
  b->flux = ibv_fluid_disk_flux(fl, b->p.meter_centre, b->p.meter_radius);
  return b->flux;
}
