/* design_constitutive.c -- verification of the second half of the valve
 * construction: the collagen-like constitutive law, the open configuration,
 * the thickened structure and the automatic tuning.
 *
 * Case design-constitutive. From the predicted loaded configuration (link
 * forces f, lengths L) every used link gets the rest length R = L/(1 + E) and
 * the stiffness kappa = f/(exp(lambda E) - 1), E = 0.15 circumferential and
 * 0.54 radial (paper, "Setting the constitutive law"; paper/model.md §C6). Two things
 * follow by construction and are printed, not asserted (a check that is an identity of the
 * construction cannot fail): the loaded configuration is still an equilibrium under the new
 * law (every link force is unchanged; the residual is printed beside the loaded solve's),
 * and the reference free edge and height are the loaded ones divided by 1 + E_c and 1 + E_r.
 * Then the link statistics (tension and kappa min/max/mean) and the mean
 * tangent moduli (paper/model.md §C12) of the standard,
 * linear, half-rate, double-rate, low- and high-strain laws are compared with
 * the independent re-computation in verify/data/
 * model_reference_numbers.txt (copied below): relative error <= 1e-3 where it
 * gives a value (N = 384, and N = 192 for tensions, all N for the reference
 * free edge and height); at the other N the values are only reported. N = 384,
 * where the paper's headline moduli, kappa and strains live, runs at every
 * scale (CI included).
 * The paper's numbers are 1.43e8 / 5.75e6 dyn/cm^2 (ratio ~25) for the
 * standard law, 1.66e7 / 4.75e5 (~35) linear, 7.24e7 / 2.88e6 half,
 * 2.86e8 / 1.15e7 double.
 *
 * Case design-open. The zero-pressure solve with the free edge held (model.md
 * §C7) starts from straight radial rays at strain E_r. We print its Newton
 * history (it must converge, |F| < 1e-3 dyn, the step that crosses 1e-3 at order >= 1.8, as design-loaded's),
 * and compare the iteration count (16 at N = 192, 18 at N = 384), the initial
 * residual (9.17e6 dyn at N = 192) and, at N = 384, the strain statistics and
 * the distance of the leaflets from the axis with the re-computation. Then
 * the thickened structure (model.md §C8-§C15): every cross-layer spring has length
 * 0.022 cm to 1e-12 (the layers are exact offsets along unit normals); the
 * targets per layer are N + 3(K-1) and N + 9(K-1) (576/960/960 at N = 384,
 * 288/480/480 at N = 192); the partition, cylinder and split counts are
 * compared with the re-computation (split counts are rounding-sensitive and
 * only reported).
 *
 * Case design-tuning. The automatic tuning (src/valve/tuning.h) must recover the
 * standard valve's parameters (a_free_edge = 91.6, b = 24, a_annulus held at
 * 36) from its own loaded free edge and height, starting from (75, 30), to
 * relative 1e-3 (the tuning stops when the targets are met to 1e-6 cm); and it
 * must produce the +2 mm height valve (free edge 3.5 cm, height 1.95 cm), for
 * which the paper published no parameters, from the re-computation's rough
 * N = 192 trial (a_free_edge = 82.32, b = 28.66), its tuned parameters
 * reproducing the targets from a cold start to 1e-5 cm. Both use coarse-to-fine levels from
 * N = 96. With SCALE=full the standard is also recovered at N = 384 from the
 * published 5-digit targets 3.5006 / 1.7429 (bound 1e-2: a 1e-4 cm rounding of
 * the targets moves b by up to ~0.1 near the fold of the map, see tuning.h).
 *
 * Tables: verify/results/design-constitutive.dat, design-open.dat (Newton
 * histories), design-tuning.dat (iterates). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "valve/constitutive.h"
#include "valve/equilibrium.h"
#include "valve/tuning.h"
#include "valve/valve.h"

/* ---- reference numbers (model_reference_numbers.txt); 0 = not given ---- */
typedef struct reference {
  int N;
  double ref_height, ref_free_edge;
  double circ_T[3], radial_T[3], kappa_c[3], kappa_r[3]; /* min, max, mean */
  int open_iterations;
  double open_initial_residual;
  double open_strain_c[3], open_strain_r[3], open_min_axis;
  long targets[3], polar_pts, cart_pts, cart_springs, cylinder_pts, cylinder_springs;
  long split[3]; /* approximate in the reference */
} reference;

static const reference refs[] = {
    {96, 1.1281, 3.0534, {0}, {0}, {0}, {0}, 0, 0, {0}, {0}, 0, {0}, 0, 0, 0, 0, 0, {0}},
    {192,
     1.1290,
     3.0473,
     {1.6490e3, 2.0777e4, 3.9611e3},
     {4.6111e1, 2.8438e3, 5.6369e2},
     {0},
     {0},
     16,
     9.17e6,
     {0},
     {0},
     0,
     {288, 480, 480},
     4608,
     8356,
     0,
     17856,
     0,
     {0}},
    {384,
     1.1317,
     3.0440,
     {8.1544e2, 1.3025e4, 2.0241e3},
     {1.3384e1, 1.5592e3, 2.8100e2},
     {1.4741e-1, 2.3545, 3.6589e-1},
     {7.4819e-5, 8.7166e-3, 1.5709e-3},
     18,
     0,
     {-0.2995, 0.1487, -0.0951},
     {0.4966, 0.6758, 0.5566},
     0.664,
     {576, 960, 960},
     18432,
     35082,
     69464,
     72576,
     192384,
     {2931, 2949, 2979}},
};

/* Mean tangent moduli at N = 384: circ, radial (dyn/cm^2). */
static const struct {
  const char *variant;
  double circ, radial;
} ref_moduli[] = {
    {"standard", 1.4288e8, 5.7471e6},    {"linear", 1.6576e7, 4.7518e5},     {"half_rate", 7.2402e7, 2.8804e6},
    {"double_rate", 2.8572e8, 1.1494e7}, {"low_strain", 1.4332e8, 5.7489e6}, {"high_strain", 1.4286e8, 5.7471e6},
};

/* Check |got - want| / |want| <= tol, or only report when want = 0. */
static int check_rel(const char *cs, const char *what, double got, double want, double tol, double wall) {
  char bound[96];
  if (want == 0) return vh_check(cs, what, got, "reported (no reference at this N)", 1, wall);
  snprintf(bound, sizeof bound, "rel <= %g vs %.5g", tol, want);
  return vh_check(cs, what, got, bound, fabs(got - want) <= tol * fabs(want), wall);
}
static int check_exact(const char *cs, const char *what, long got, long want, double wall) {
  char bound[64];
  if (want == 0) return vh_check(cs, what, (double)got, "reported (no reference at this N)", 1, wall);
  snprintf(bound, sizeof bound, "== %ld", want);
  return vh_check(cs, what, (double)got, bound, got == want, wall);
}

/* N = 96, 192 and 384 at every scale: the N = 384 design costs seconds, and it is the
 * resolution of the paper's headline numbers. */
static int nN(void) { return 3; }

/* Design the valve at each N into valves[i], its wall time into valve_wall[i]. */
static int build_valves(ibv_valve valves[3], double valve_wall[3]) {
  for (int i = 0; i < nN(); i++) {
    ibv_valve_params p;
    ibv_valve_params_default(&p);
    p.loaded.N = refs[i].N;
    ibv_err e;
    double t0 = vh_now();
    if (ibv_valve_design(&valves[i], &p, &e)) {
      fprintf(stderr, "design_constitutive: N = %d: %s\n", p.loaded.N, e.msg);
      return 0;
    }
    valve_wall[i] = vh_now() - t0;
  }
  return 1;
}

static void stats3(const ibv_stats *s, double out[3]) {
  out[0] = s->min;
  out[1] = s->max;
  out[2] = s->mean;
}

static int constitutive_case(const ibv_valve valves[3], const double valve_wall[3]) {
  const char *cs = "design-constitutive";
  int ok = 1;
  FILE *tab =
      vh_table_open(cs, "N variant sigma_circ sigma_radial ratio residual_new_law kappa_c_mean kappa_r_mean wall_s");
  const char *names[3] = {"min", "max", "mean"};
  for (int i = 0; i < nN(); i++) {
    const ibv_valve *v = &valves[i];
    const reference *rf = &refs[i];
    double w = valve_wall[i], loaded_res = v->loaded.newton.residual[v->loaded.newton.iterations];
    char q[128];
    printf(
        "\n  N = %d: equilibrium of the new law at the loaded configuration: |F| = %.3e dyn "
        "(loaded solve %.3e)\n",
        rf->N, v->residual_new_law, loaded_res);
    snprintf(q, sizeof q, "ref_free_edge_N%d", rf->N);
    ok &= check_rel(cs, q, v->ref_free_edge, rf->ref_free_edge, 1e-3, w);
    snprintf(q, sizeof q, "ref_height_N%d", rf->N);
    ok &= check_rel(cs, q, v->ref_height, rf->ref_height, 1e-3, w);
    /* tensions under the new law, kappa */
    size_t np = (size_t)rf->N * v->reference.K;
    double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
    ibv_link_forces(&v->reference, gc, gr);
    ibv_stats tc = ibv_link_stats(&v->reference, 0, gc), tr = ibv_link_stats(&v->reference, 1, gr);
    free(gc);
    free(gr);
    double t3[2][3], k3[2][3];
    stats3(&tc, t3[0]);
    stats3(&tr, t3[1]);
    stats3(&v->kappa_circ, k3[0]);
    stats3(&v->kappa_radial, k3[1]);
    printf("  %-7s %-6s %12s %12s %12s\n", "", "", "min", "max", "mean");
    printf("  %-7s %-6s %12.5e %12.5e %12.5e\n", "tension", "circ", t3[0][0], t3[0][1], t3[0][2]);
    printf("  %-7s %-6s %12.5e %12.5e %12.5e\n", "tension", "radial", t3[1][0], t3[1][1], t3[1][2]);
    printf("  %-7s %-6s %12.5e %12.5e %12.5e\n", "kappa", "circ", k3[0][0], k3[0][1], k3[0][2]);
    printf("  %-7s %-6s %12.5e %12.5e %12.5e\n", "kappa", "radial", k3[1][0], k3[1][1], k3[1][2]);
    for (int s = 0; s < 3; s++) {
      snprintf(q, sizeof q, "circ_tension_%s_N%d", names[s], rf->N);
      ok &= check_rel(cs, q, t3[0][s], rf->circ_T[s], 1e-3, w);
      snprintf(q, sizeof q, "radial_tension_%s_N%d", names[s], rf->N);
      ok &= check_rel(cs, q, t3[1][s], rf->radial_T[s], 1e-3, w);
      snprintf(q, sizeof q, "kappa_circ_%s_N%d", names[s], rf->N);
      ok &= check_rel(cs, q, k3[0][s], rf->kappa_c[s], 1e-3, w);
      snprintf(q, sizeof q, "kappa_radial_%s_N%d", names[s], rf->N);
      ok &= check_rel(cs, q, k3[1][s], rf->kappa_r[s], 1e-3, w);
    }
    /* the variants: the loaded geometry does not depend on the law */
    printf("  %-12s %12s %12s %8s  %s\n", "law", "sigma_c", "sigma_r", "ratio", "|F| new law");
    for (size_t m = 0; m < sizeof ref_moduli / sizeof ref_moduli[0]; m++) {
      double t0 = vh_now();
      ibv_constitutive_params lp;
      ibv_err e;
      ibv_leaflet ref;
      ibv_moduli mod;
      if (ibv_constitutive_variant(&lp, ref_moduli[m].variant, &e) ||
          ibv_reference_from_loaded(&ref, &v->loaded.leaflet, &lp, &e) ||
          ibv_tangent_moduli(&ref, lp.thickness, NULL, NULL, &mod, &e)) {
        fprintf(stderr, "%s\n", e.msg);
        return 0;
      }
      double *F = malloc(sizeof(double) * 3 * (size_t)ref.n_unknown_points);
      ibv_equilibrium_residual(&ref, F);
      double res = ibv_norm2(F, 3L * ref.n_unknown_points);
      free(F);
      ibv_stats kc = ibv_kappa_stats(&ref, 0), kr = ibv_kappa_stats(&ref, 1);
      double wall = vh_now() - t0;
      printf("  %-12s %12.5e %12.5e %8.2f  %.2e\n", ref_moduli[m].variant, mod.circ_mean, mod.radial_mean, mod.ratio,
             res);
      if (tab)
        fprintf(tab, "%d %s %.6e %.6e %.4f %.3e %.6e %.6e %.3f\n", rf->N, ref_moduli[m].variant, mod.circ_mean,
                mod.radial_mean, mod.ratio, res, kc.mean, kr.mean, wall);
      int at384 = rf->N == 384;
      snprintf(q, sizeof q, "sigma_circ_%s_N%d", ref_moduli[m].variant, rf->N);
      ok &= check_rel(cs, q, mod.circ_mean, at384 ? ref_moduli[m].circ : 0, 1e-3, wall);
      snprintf(q, sizeof q, "sigma_radial_%s_N%d", ref_moduli[m].variant, rf->N);
      ok &= check_rel(cs, q, mod.radial_mean, at384 ? ref_moduli[m].radial : 0, 1e-3, wall);
      ibv_leaflet_free(&ref);
    }
  }
  if (tab) fclose(tab);
  return ok;
}

static int open_case(const ibv_valve valves[3]) {
  const char *cs = "design-open";
  int ok = 1;
  FILE *tab = vh_table_open(cs, "N iteration residual_dyn step");
  const char *names[3] = {"min", "max", "mean"};
  for (int i = 0; i < nN(); i++) {
    const ibv_valve *v = &valves[i];
    const reference *rf = &refs[i];
    const ibv_newton_report *r = &v->open_newton;
    double w = v->t_open;
    char q[128];
    printf("\n  N = %d open configuration (p = 0, free edge held): %d Newton iterations, %.2f s\n", rf->N,
           r->iterations, w);
    printf("    it  |F|_2 (dyn)   step\n    %2d  %.4e\n", 0, r->residual[0]);
    for (int it = 1; it <= r->iterations; it++) printf("    %2d  %.4e    %g\n", it, r->residual[it], r->step[it - 1]);
    if (tab) {
      fprintf(tab, "%d 0 %.6e 0\n", rf->N, r->residual[0]);
      for (int it = 1; it <= r->iterations; it++)
        fprintf(tab, "%d %d %.6e %g\n", rf->N, it, r->residual[it], r->step[it - 1]);
      fprintf(tab, "\n\n");
    }
    snprintf(q, sizeof q, "open_final_residual_N%d_dyn", rf->N);
    ok &= vh_check(cs, q, r->residual[r->iterations], "< 1e-3 (Newton tol)",
                   r->converged && r->residual[r->iterations] < 1e-3, w);
    /* quadratic convergence, measured as design-loaded does: the step that first crosses the tolerance */
    int nq = 1;
    while (nq + 1 <= r->iterations && r->residual[nq + 1] >= 1e-3) nq++;
    if (nq + 1 <= r->iterations) {
      double order = log(r->residual[nq + 1] / r->residual[nq]) / log(r->residual[nq] / r->residual[nq - 1]);
      snprintf(q, sizeof q, "open_newton_order_N%d", rf->N);
      ok &= vh_check(cs, q, order, ">= 1.8 (design 2)", order >= 1.8, w);
    }
    snprintf(q, sizeof q, "open_newton_iterations_N%d", rf->N);
    ok &= check_exact(cs, q, r->iterations, rf->open_iterations, w);
    snprintf(q, sizeof q, "open_initial_residual_N%d_dyn", rf->N);
    ok &= check_rel(cs, q, r->residual[0], rf->open_initial_residual, 1e-3, w);
    double sc[3], sr[3];
    stats3(&v->open_strain_circ, sc);
    stats3(&v->open_strain_radial, sr);
    printf("    strain circ %.4f .. %.4f (mean %.4f), radial %.4f .. %.4f (mean %.4f), min axis distance %.4f cm\n",
           sc[0], sc[1], sc[2], sr[0], sr[1], sr[2], v->open_min_axis_distance);
    for (int s = 0; s < 3; s++) {
      snprintf(q, sizeof q, "open_strain_circ_%s_N%d", names[s], rf->N);
      ok &= check_rel(cs, q, sc[s], rf->open_strain_c[s], 1e-3, w);
      snprintf(q, sizeof q, "open_strain_radial_%s_N%d", names[s], rf->N);
      ok &= check_rel(cs, q, sr[s], rf->open_strain_r[s], 1e-3, w);
    }
    snprintf(q, sizeof q, "open_min_axis_distance_N%d_cm", rf->N);
    ok &= check_rel(cs, q, v->open_min_axis_distance, rf->open_min_axis, 1e-3, w);

    /* the thickened structure */
    const ibv_structure *s = &v->structure;
    const ibv_valve_parts *vp = &v->parts;
    double worst = 0;
    for (size_t k = 0; k < s->ns; k++) {
      if (vp->kind[k] != IBV_KIND_CROSS_LAYER) continue;
      const double *a = s->X + 3 * s->ends[2 * k], *b = s->X + 3 * s->ends[2 * k + 1];
      double L = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      worst = vh_max(worst, fabs(L - 0.022));
    }
    w = v->t_structure;
    printf("    structure: %zu vertices, %zu springs, %zu targets; targets per layer %ld/%ld/%ld, split %ld/%ld/%ld\n",
           s->n, s->ns, s->nt, vp->targets_per_layer[0], vp->targets_per_layer[1], vp->targets_per_layer[2],
           vp->split_per_layer[0], vp->split_per_layer[1], vp->split_per_layer[2]);
    snprintf(q, sizeof q, "layer_spacing_error_N%d_cm", rf->N);
    ok &= vh_check(cs, q, worst, "<= 1e-12", worst <= 1e-12, w);
    int K = v->open.K, N = rf->N;
    long want_t[3] = {N + 3L * (K - 1), N + 9L * (K - 1), N + 9L * (K - 1)};
    for (int c = 0; c < 3; c++) {
      snprintf(q, sizeof q, "targets_layer%d_N%d", c + 1, N);
      ok &= check_exact(cs, q, vp->targets_per_layer[c], rf->targets[c] ? rf->targets[c] : want_t[c], w);
    }
    snprintf(q, sizeof q, "cross_layer_springs_N%d", N);
    ok &= check_exact(cs, q, vp->springs_per_kind[IBV_KIND_CROSS_LAYER], 2L * N * K, w);
    snprintf(q, sizeof q, "polar_partition_points_layer1_N%d", N);
    ok &= check_exact(cs, q, (long)ibv_valve_parts_count_group(vp, IBV_GROUP_POLAR), rf->polar_pts, w);
    snprintf(q, sizeof q, "cartesian_partition_points_layer1_N%d", N);
    ok &= check_exact(cs, q, (long)ibv_valve_parts_count_group(vp, IBV_GROUP_CARTESIAN), rf->cart_pts, w);
    snprintf(q, sizeof q, "cylinder_points_N%d", N);
    ok &= check_exact(cs, q, (long)ibv_valve_parts_count_group(vp, IBV_GROUP_CYLINDER), rf->cylinder_pts, w);
    snprintf(q, sizeof q, "cylinder_springs_N%d", N);
    ok &= check_exact(cs, q, vp->springs_per_kind[IBV_KIND_CYLINDER], rf->cylinder_springs, w);
    if (rf->cart_springs) {
      /* partition springs per layer = polar hoop + ray + Cartesian */
      long polar = rf->polar_pts + (rf->polar_pts - N);
      snprintf(q, sizeof q, "partition_springs_all_layers_N%d", N);
      ok &= check_exact(cs, q, vp->springs_per_kind[IBV_KIND_PARTITION], 3 * (polar + rf->cart_springs), w);
    }
    for (int c = 0; c < 3; c++) {
      snprintf(q, sizeof q, "split_vertices_layer%d_N%d", c + 1, N);
      char bound[96];
      if (rf->split[c])
        snprintf(bound, sizeof bound, "reported (reference ~%ld, rounding-sensitive)", rf->split[c]);
      else
        snprintf(bound, sizeof bound, "reported (no reference at this N)");
      vh_check(cs, q, (double)vp->split_per_layer[c], bound, 1, w);
    }
    snprintf(q, sizeof q, "tracers_N%d", N);
    ok &= check_exact(cs, q, (long)ibv_valve_parts_count_group(vp, IBV_GROUP_TRACER), 1024, w);
  }
  if (tab) fclose(tab);
  return ok;
}

/* One tuning run, coarse to fine from N = 96; prints and tabulates it. */
static int tune(FILE *tab, const char *label, int N, double a_fe, double b, double fe, double h, ibv_loaded_params *out,
                ibv_tuning_report *rep) {
  ibv_loaded_params p;
  ibv_loaded_params_default(&p);
  p.N = N;
  p.a_free_edge = a_fe;
  p.b = b;
  ibv_tuning_opts o;
  ibv_tuning_opts_default(&o, fe, h);
  ibv_tuning_report levels[8];
  ibv_err e;
  memset(levels, 0, sizeof levels);
  int rc = ibv_tune_loaded(&p, 96, &o, NULL, rep, levels, &e);
  printf("\n  tuning '%s' at N = %d to free edge %.6f, height %.6f from a_free_edge %.2f, b %.2f\n", label, N, fe, h,
         a_fe, b);
  printf("    %-5s %-4s %-12s %-12s %-10s %-10s %s\n", "N", "it", "a_free_edge", "b", "free edge", "height", "misfit");
  for (int l = 0, n = 96; n <= N; n *= 2, l++)
    for (int it = 0; it <= levels[l].iterations && it < IBV_TUNING_HISTORY; it++) {
      const double *hh = levels[l].history[it];
      if (hh[0] == 0) continue;
      printf("    %-5d %-4d %-12.6f %-12.6f %-10.6f %-10.6f %.2e\n", n, it, hh[0], hh[1], hh[2], hh[3], hh[4]);
      if (tab) fprintf(tab, "%s %d %d %.8f %.8f %.8f %.8f %.3e\n", label, n, it, hh[0], hh[1], hh[2], hh[3], hh[4]);
    }
  if (tab) fprintf(tab, "\n\n");
  if (rc) {
    printf("    FAILED: %s\n", e.msg);
    return 0;
  }
  printf(
      "    -> a_free_edge %.6f, b %.6f (a_annulus %.1f held): %d iterations at N = %d, %d loaded solves "
      "(%d Newton iterations) in %.2f s\n",
      p.a_free_edge, p.b, p.a_annulus, rep->iterations, N, rep->solves, rep->newton_iterations, rep->t_total);
  *out = p;
  return 1;
}

static int tuning_case(const ibv_valve valves[3]) {
  const char *cs = "design-tuning";
  int ok = 1;
  FILE *tab = vh_table_open(cs, "label N iteration a_free_edge b free_edge height misfit_cm");
  ibv_loaded_params p;
  ibv_tuning_report rep;
  char q[128];
  /* 1. the standard valve from its own loaded morphology at N = 192 */
  const ibv_valve *v = &valves[1];
  int got = tune(tab, "standard", 192, 75, 30, v->loaded.free_edge, v->loaded.height, &p, &rep);
  ok &= vh_check(cs, "standard_N192_converged", got, "1", got, rep.t_total);
  if (got) {
    ok &= check_rel(cs, "standard_N192_a_free_edge", p.a_free_edge, 91.6, 1e-3, rep.t_total);
    ok &= check_rel(cs, "standard_N192_b", p.b, 24.0, 1e-3, rep.t_total);
    vh_check(cs, "standard_N192_loaded_solves", rep.solves, "reported", 1, rep.t_total);
  }
  /* 2. the +2 mm height valve: free edge 3.5, height 1.95 */
  int Nh = vh_full_scale() ? 384 : 192;
  got = tune(tab, "plus2mm_height", Nh, 82.32, 28.66, 3.5, 1.95, &p, &rep);
  snprintf(q, sizeof q, "plus2mm_height_N%d_converged", Nh);
  ok &= vh_check(cs, q, got, "1", got, rep.t_total);
  if (got) {
    ibv_loaded d;
    ibv_err e;
    if (ibv_loaded_solve(&d, &p, NULL, &e) == IBV_OK) { /* cold start: the tuned parameters alone reproduce it */
      double mis = vh_max(fabs(d.free_edge - 3.5), fabs(d.height - 1.95));
      snprintf(q, sizeof q, "plus2mm_height_N%d_misfit_cold_start_cm", Nh);
      ok &= vh_check(cs, q, mis, "<= 1e-5", mis <= 1e-5, rep.t_total);
      ibv_loaded_free(&d);
    } else {
      ok = 0;
    }
    snprintf(q, sizeof q, "plus2mm_height_N%d_a_free_edge", Nh);
    vh_check(cs, q, p.a_free_edge, "reported (no published parameters)", 1, rep.t_total);
    snprintf(q, sizeof q, "plus2mm_height_N%d_b", Nh);
    vh_check(cs, q, p.b, "reported (no published parameters)", 1, rep.t_total);
    snprintf(q, sizeof q, "plus2mm_height_N%d_seconds", Nh);
    vh_check(cs, q, rep.t_total, "reported", 1, rep.t_total);
  }
  /* 3. full scale: the standard at N = 384 from the published targets */
  if (vh_full_scale()) {
    got = tune(tab, "standard_published", 384, 75, 30, 3.5006, 1.7429, &p, &rep);
    ok &= vh_check(cs, "standard_N384_converged", got, "1", got, rep.t_total);
    if (got) {
      ok &= check_rel(cs, "standard_N384_a_free_edge", p.a_free_edge, 91.6, 1e-2, rep.t_total);
      ok &= check_rel(cs, "standard_N384_b", p.b, 24.0, 1e-2, rep.t_total);
    }
  }
  if (tab) fclose(tab);
  return ok;
}

int main(void) {
  ibv_keep_freed_memory(); /* the factorisations reuse freed memory (ibv.h) */
  ibv_valve valves[3]; /* N = 96, 192, 384 (refs[]) */
  double valve_wall[3];
  if (!build_valves(valves, valve_wall)) return 1;
  int ok = constitutive_case(valves, valve_wall);
  ok &= open_case(valves);
  ok &= tuning_case(valves);
  for (int i = 0; i < nN(); i++) ibv_valve_free(&valves[i]);
  return ok ? 0 : 1;
}
