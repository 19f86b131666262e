/* fsi_valve.c -- the model valve closes in fluid and holds the diastolic load.
 *
 * At t = 0 the ventricle is in diastole (p_lv ~ 20 mmHg, falling) while the
 * Windkessel holds the aorta at 120 mmHg, so the drive f_z = (p_lv - p_ao)/H
 * pushes fluid backwards, from the aorta toward the ventricle. Without a
 * valve this is a channel driven by a pressure difference of about
 * 100 mmHg: the reverse flow through the annulus grows to hundreds of ml/s
 * (limited only by viscosity and the start-up clamp of the first 0.01 s).
 * With the valve, the leaflets, released from their open configuration,
 * must swing shut within a few hundredths of a second and then support the
 * pressure difference; the flux through the annulus disk (r = 1.25 cm at
 * z = 0) drops to a small leak.
 *
 * Case valve-closure. The standard valve is designed at N = 48 (whole
 * pipeline: loaded solve, exponential law, open configuration, three-layer
 * structure with partition and scaffold) and run on the coarse box
 * [-2.25, 2.25]^2 x [-4, 5] with nx = 24 (h = 0.1875 cm, half the paper's
 * coarse resolution, as the valve mesh is a quarter of its N = 192) for
 * 0.1 s with dt = 2e-5 s; the same loop without a structure gives the
 * unobstructed flow. We require that
 *   - both runs complete (the blow-up guard, ibstep.h, stops a run whose CFL
 *     passes 1 or whose state is not finite, so "CFL < 1" is not a separate
 *     check: it cannot fail while the run completes; max CFL is printed);
 *   - the regurgitant flux over the last 0.02 s is at most 1% of the
 *     unobstructed one. Why 1% on this grid: a gap of width w left open along
 *     the three coaptation lines (3 R, R = 1.25 cm) is an orifice of area
 *     3 R w, a fraction 3 w / (pi R) of the annulus; at the same pressure
 *     difference the flux scales roughly with the open area, so 1% is a gap
 *     of w = 0.013 cm = 0.07 h: a coaptation failure of even a tenth of a cell
 *     fails (0.05, the bound before, let a third of a cell through).
 *     Measured: 0.0017 (2.07 ml/s against 1251 ml/s) at N = 48, nx = 24;
 *   - the aortic pressure is held with the valve, P_ao(0.1 s) >= 100 mmHg, and
 *     drains without it: the channel's P_ao(0.1 s) <= 20 mmHg, below the
 *     ventricular pressure's start (measured: 113.3 and 4.0 mmHg), so the
 *     valve's bound is one the unobstructed flow misses.
 * SCALE=full doubles the valve and grid resolution (N = 96, nx = 48). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cardio/fsi.h"
#include "harness.h"
#include "ib/structure.h"
#include "valve/h5io.h"
#include "valve/valve.h"

typedef struct run_result {
  double q_tail;   /* mean |Q| over the last 0.02 s, ml/s */
  double p_ao_end; /* mmHg */
  double p_lv_end; /* mmHg */
  double cfl_max;
  double wall;
  int ok;
} run_result;

static run_result run(const ibv_structure *s, int nx, double dt, double t_end, FILE *tab, const char *label) {
  run_result r = {0, 0, 0, 0, 0, 0};
  double t0 = vh_now();
  ibv_fsi_params p;
  ibv_fsi_params_default(&p);
  p.nx = nx;
  p.dt = dt;
  p.threads = 1;
  p.fft_estimate = 1;
  ibv_fsi *f;
  ibv_err e;
  if (ibv_fsi_create(&f, &p, s, &e)) {
    fprintf(stderr, "valve-closure: %s\n", e.msg);
    return r;
  }
  long steps = lround(t_end / dt), tail = lround(0.02 / dt), every = lround(1e-3 / dt);
  ibv_fsi_state st = {0};
  for (long n = 0; n < steps; n++) {
    if (ibv_fsi_step(f, &e)) {
      fprintf(stderr, "valve-closure (%s): %s\n", label, e.msg);
      ibv_fsi_free(f);
      return r;
    }
    ibv_fsi_state_get(f, &st);
    r.cfl_max = vh_max(r.cfl_max, st.cfl);
    if (n >= steps - tail) r.q_tail += fabs(st.Q) / (double)tail;
    if (tab && (n + 1) % every == 0)
      fprintf(tab, "%s %.5f %.6f %.6f %.6f %.4f\n", label, st.t, st.Q, st.P_ao / IBV_MMHG, st.P_lv / IBV_MMHG,
              vh_now() - t0);
  }
  r.p_ao_end = st.P_ao / IBV_MMHG;
  r.p_lv_end = st.P_lv / IBV_MMHG;
  r.wall = vh_now() - t0;
  r.ok = 1;
  ibv_fsi_free(f);
  return r;
}

int main(void) {
  ibv_keep_freed_memory();
  const char *cs = "valve-closure";
  int full = vh_full_scale(), N = full ? 96 : 48, nx = full ? 48 : 24;
  double dt = full ? 1e-5 : 2e-5, t_end = 0.1;
  double t0 = vh_now();
  FILE *tab = vh_table_open(cs, "run t_s Q_ml_s P_ao_mmHg P_lv_mmHg wall_s"); /* creates the results folder */
  /* the valve, designed and exported as ibvalve design does */
  ibv_valve_params vp;
  ibv_valve_params_default(&vp);
  vp.loaded.N = N;
  ibv_valve v;
  ibv_err e;
  char path[1024];
  const char *dir = getenv("IBV_RESULTS");
  snprintf(path, sizeof path, "%s/valve-closure-N%d.h5", dir && *dir ? dir : "verify/results", N);
  ibv_structure s;
  if (ibv_valve_design(&v, &vp, &e) || ibv_h5_write_valve(path, &v, &e) || ibv_structure_read(path, &s, &e)) {
    fprintf(stderr, "valve-closure: %s\n", e.msg);
    return 1;
  }
  ibv_valve_free(&v);
  printf("\n  valve N = %d: %zu markers, %zu springs, %zu targets; grid %dx%dx%d, dt %g, %g s\n", N, s.n, s.ns, s.nt,
         nx, nx, 2 * nx, dt, t_end);
  run_result with = run(&s, nx, dt, t_end, tab, "valve");
  if (tab) fprintf(tab, "\n\n");
  run_result without = run(NULL, nx, dt, t_end, tab, "channel");
  if (tab) fclose(tab);
  ibv_structure_free(&s);
  printf("  %-8s %-16s %-10s %-10s %-8s %s\n", "run", "mean|Q| last 20ms", "P_ao end", "P_lv end", "max CFL", "wall s");
  printf("  %-8s %-16.3f %-10.2f %-10.2f %-8.4f %.1f\n", "valve", with.q_tail, with.p_ao_end, with.p_lv_end,
         with.cfl_max, with.wall);
  printf("  %-8s %-16.3f %-10.2f %-10.2f %-8.4f %.1f\n", "channel", without.q_tail, without.p_ao_end, without.p_lv_end,
         without.cfl_max, without.wall);
  int ok = vh_check(cs, "runs_completed", with.ok && without.ok, "= 1", with.ok && without.ok, vh_now() - t0);
  if (!ok) return 1;
  double ratio = with.q_tail / without.q_tail;
  vh_check(cs, "max_cfl_valve", with.cfl_max, "reported (the guard stops CFL > 1)", 1, with.wall);
  ok &= vh_check(cs, "regurgitation_ratio_last_20ms", ratio, "<= 0.01 (gap 0.07 h)", ratio <= 0.01,
                 with.wall + without.wall);
  ok &= vh_check(cs, "P_ao_end_mmHg_valve", with.p_ao_end, ">= 100", with.p_ao_end >= 100, with.wall);
  ok &=
      vh_check(cs, "P_ao_end_mmHg_channel (drained)", without.p_ao_end, "<= 20", without.p_ao_end <= 20, without.wall);
  vh_error_time(cs, nx, ratio, with.wall);
  return ok ? 0 : 1;
}
