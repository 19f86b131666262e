/* bench_design.c -- wall time of the loaded solve at N = 384 (single core).
 *
 * Target: under 2 seconds. The best of three runs is reported,
 * split into the phases of the Newton solve, so it is clear where the time
 * goes: Jacobian assembly, UMFPACK symbolic analysis (once), numeric
 * factorisation (every iteration), triangular solves, residual evaluations.
 * run_bench.sh runs this program with OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1.
 *
 * Then the whole design pipeline at N = 384 (target under 5 s):
 * loaded solve + reference law and tangent moduli + open configuration +
 * thickened structure + export of the HDF5 design file, best of two. */
#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#include "valve/h5io.h"
#include "valve/loaded.h"
#include "valve/valve.h"

int main(void) {
  ibv_keep_freed_memory(); /* the factorisations reuse freed memory (ibv.h) */
  ibv_loaded best;
  int have = 0;
  for (int rep = 0; rep < 3; rep++) {
    ibv_loaded_params p;
    ibv_loaded_params_default(&p);
    p.N = 384;
    ibv_loaded d;
    ibv_err e;
    if (ibv_loaded_solve(&d, &p, NULL, &e)) {
      fprintf(stderr, "bench_design: %s\n", e.msg);
      return 1;
    }
    if (!have || d.t_total < best.t_total) {
      if (have) ibv_loaded_free(&best);
      best = d;
      have = 1;
    } else {
      ibv_loaded_free(&d);
    }
  }
  const ibv_newton_report *r = &best.newton;
  vh_bench("design_loaded_N384_total", best.t_total, "s", 2.0);
  vh_bench("design_loaded_N384_assembly", r->t_assemble, "s", 0);
  vh_bench("design_loaded_N384_symbolic", r->t_symbolic, "s", 0);
  vh_bench("design_loaded_N384_factorisation", r->t_numeric, "s", 0);
  vh_bench("design_loaded_N384_solve", r->t_solve, "s", 0);
  vh_bench("design_loaded_N384_residuals", r->t_residual, "s", 0);
  vh_bench("design_loaded_N384_iterations", r->iterations, "count", 9);
  ibv_loaded_free(&best);

  double best_total = 0, phase[5] = {0};
  for (int rep = 0; rep < 2; rep++) {
    ibv_valve_params p;
    ibv_valve_params_default(&p);
    p.loaded.N = 384;
    ibv_valve v;
    ibv_err e;
    double t0 = vh_now();
    if (ibv_valve_design(&v, &p, &e)) {
      fprintf(stderr, "bench_design: %s\n", e.msg);
      return 1;
    }
    double t1 = vh_now();
    const char *dir = getenv("IBV_TMP");
    char path[1024];
    snprintf(path, sizeof path, "%s/bench_design_valve.h5", dir && *dir ? dir : "/tmp");
    if (ibv_h5_write_valve(path, &v, &e)) {
      fprintf(stderr, "bench_design: %s\n", e.msg);
      ibv_valve_free(&v);
      return 1;
    }
    double total = vh_now() - t0;
    remove(path);
    if (rep == 0 || total < best_total) {
      best_total = total;
      phase[0] = v.t_loaded;
      phase[1] = v.t_law;
      phase[2] = v.t_open;
      phase[3] = v.t_structure;
      phase[4] = vh_now() - t1;
    }
    ibv_valve_free(&v);
  }
  vh_bench("design_pipeline_N384_total", best_total, "s", 5.0);
  vh_bench("design_pipeline_N384_loaded", phase[0], "s", 0);
  vh_bench("design_pipeline_N384_law_and_moduli", phase[1], "s", 0);
  vh_bench("design_pipeline_N384_open", phase[2], "s", 0);
  vh_bench("design_pipeline_N384_structure", phase[3], "s", 0);
  vh_bench("design_pipeline_N384_export", phase[4], "s", 0);
  return 0;
}
