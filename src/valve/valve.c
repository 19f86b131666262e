/* valve.c -- the design pipeline of valve.h. */
#include "valve/valve.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "valve/equilibrium.h"

void ibv_valve_params_default(ibv_valve_params *p) {
  ibv_loaded_params_default(&p->loaded);
  ibv_constitutive_params_default(&p->constitutive);
  ibv_valve_structure_params_default(&p->structure);
  p->with_structure = 1;
  p->progress = NULL;
  p->progress_ctx = NULL;
}

void ibv_valve_free(ibv_valve *v) {
  ibv_loaded_free(&v->loaded);
  ibv_leaflet_free(&v->reference);
  ibv_leaflet_free(&v->open);
  ibv_structure_free(&v->structure);
  ibv_valve_parts_free(&v->parts);
  free(v->sigma_c);
  free(v->sigma_r);
  memset(v, 0, sizeof *v);
}

static void stat_add(ibv_stats *s, double x) {
  s->count++;
  s->min = fmin(s->min, x);
  s->max = fmax(s->max, x);
  s->mean += x;
}

/* Strains of the used links and the leaflets' distance from the axis. */
static void open_stats(ibv_valve *v) {
  const ibv_leaflet *o = &v->open;
  ibv_stats sc = {0, DBL_MAX, -DBL_MAX, 0}, sr = sc;
  double dmin = DBL_MAX;
  for (int k = 0; k < o->K; k++)
    for (int j = 0; j < o->N; j++) {
      int i = ibv_pt(o, j, k);
      if (o->circ[i].law != IBV_LINK_NONE)
        stat_add(&sc, ibv_dist3(o->X + 3 * i, o->X + 3 * ibv_pt(o, j + 1, k)) / o->circ[i].p2 - 1);
      if (k < o->K - 1 && o->radial[i].law != IBV_LINK_NONE)
        stat_add(&sr, ibv_dist3(o->X + 3 * i, o->X + 3 * ibv_pt(o, j, k + 1)) / o->radial[i].p2 - 1);
      dmin = fmin(dmin, hypot(o->X[3 * i], o->X[3 * i + 1]));
    }
  if (sc.count) sc.mean /= (double)sc.count;
  if (sr.count) sr.mean /= (double)sr.count;
  v->open_strain_circ = sc;
  v->open_strain_radial = sr;
  v->open_min_axis_distance = dmin;
}

/* Newton's progress callback, tagged with the stage of the pipeline. */
typedef struct stage_progress {
  ibv_valve_progress fn;
  void *ctx;
  const char *stage;
} stage_progress;

static void newton_progress(void *ctx, int iteration, double residual, double step) {
  const stage_progress *sp = ctx;
  sp->fn(sp->ctx, sp->stage, iteration, residual, step);
}

int ibv_valve_design(ibv_valve *v, const ibv_valve_params *vp, ibv_err *err) {
  const ibv_loaded_params *p = &vp->loaded;
  const ibv_constitutive_params *lp = &vp->constitutive;
  const ibv_valve_structure_params *sp = &vp->structure;
  int with_structure = vp->with_structure;
  ibv_valve_progress progress = vp->progress;
  void *ctx = vp->progress_ctx;
  memset(v, 0, sizeof *v);
  stage_progress loaded_stage = {progress, ctx, "loaded"}, open_stage = {progress, ctx, "open"};
  double t0 = ibv_wall();
  int rc = ibv_constitutive_params_check(lp, err);
  if (rc) return rc;
  v->constitutive = *lp;
  v->structure_params = *sp;
  v->with_structure = with_structure;
  ibv_loaded_opts lo = {NULL, progress ? newton_progress : NULL, &loaded_stage};
  if ((rc = ibv_loaded_solve(&v->loaded, p, &lo, err))) return rc;
  v->t_loaded = ibv_wall() - t0;

  double t1 = ibv_wall();
  if ((rc = ibv_reference_from_loaded(&v->reference, &v->loaded.leaflet, lp, err))) goto fail;
  size_t np = (size_t)p->N * v->reference.K;
  double *F = malloc(sizeof(double) * 3 * (size_t)v->reference.n_unknown_points);
  v->sigma_c = malloc(np * sizeof(double));
  v->sigma_r = malloc(np * sizeof(double));
  if (!F || !v->sigma_c || !v->sigma_r) {
    free(F);
    rc = ibv_fail(err, IBV_ENOMEM, "valve: out of memory");
    goto fail;
  }
  ibv_equilibrium_residual(&v->reference, F);
  v->residual_new_law = ibv_norm2(F, 3L * v->reference.n_unknown_points);
  free(F);
  v->kappa_circ = ibv_kappa_stats(&v->reference, 0);
  v->kappa_radial = ibv_kappa_stats(&v->reference, 1);
  v->ref_free_edge = ibv_reference_free_edge(&v->reference, 0);
  v->ref_height = ibv_reference_height(&v->reference);
  if ((rc = ibv_tangent_moduli(&v->reference, lp->thickness, v->sigma_c, v->sigma_r, &v->moduli, err))) goto fail;
  v->t_law = ibv_wall() - t1;

  t1 = ibv_wall();
  ibv_newton_opts o;
  ibv_newton_opts_default(&o);
  o.tol = p->tol;
  o.extra_iterations = p->extra_iterations;
  if (progress) {
    o.progress = newton_progress;
    o.progress_ctx = &open_stage;
  }
  if ((rc = ibv_open_configuration(&v->open, &v->reference, 1 + lp->strain_radial, &o, &v->open_newton, err))) {
    char msg[sizeof err->msg];
    snprintf(msg, sizeof msg, "%s", err->msg);
    rc = ibv_fail(err, rc, "open configuration: %s", msg);
    goto fail;
  }
  open_stats(v);
  ibv_open_release_free_edge(&v->open);
  v->t_open = ibv_wall() - t1;

  if (with_structure) {
    t1 = ibv_wall();
    if ((rc = ibv_valve_structure_build(&v->structure, &v->parts, &v->open, ibv_tension_base(p), sp, err))) goto fail;
    v->t_structure = ibv_wall() - t1;
  }
  v->t_total = ibv_wall() - t0;
  return IBV_OK;
fail:
  ibv_valve_free(v);
  return rc;
}

void ibv_valve_report(const ibv_valve *v, FILE *out) {
  const ibv_loaded *d = &v->loaded;
  const ibv_loaded_params *p = &d->params;
  const ibv_constitutive_params *lp = &v->constitutive;
  const ibv_leaflet *lf = &d->leaflet;
  double tb = ibv_tension_base(p);
  fprintf(out, "ibvalve design: N = %d (K = %d), p = %.4g mmHg, tension_base %.6g dyn\n", lf->N, lf->K,
          p->pressure_mmHg, tb);
  fprintf(out, "  loaded      alpha %.4g, beta %.4g dyn; a %g -> %g, b %g; Newton %d its, |F| %.2e dyn, %.2f s\n",
          p->alpha_factor * tb, p->beta_factor * tb, p->a_annulus, p->a_free_edge, p->b, d->newton.iterations,
          d->newton.residual[d->newton.iterations], v->t_loaded);
  fprintf(out, "  morphology  loaded free edge %.4f cm, height %.4f cm; reference %.4f, %.4f cm\n", d->free_edge,
          d->height, v->ref_free_edge, v->ref_height);
  fprintf(out, "  tension     circ %.3g .. %.3g, mean %.3g dyn; radial %.3g .. %.3g, mean %.3g dyn\n",
          d->circ_tension.min, d->circ_tension.max, d->circ_tension.mean, d->radial_tension.min, d->radial_tension.max,
          d->radial_tension.mean);
  fprintf(out, "  law         %s, E_c %.4g, E_r %.4g", lp->linear ? "linear (no compression)" : "exponential",
          lp->strain_circ, lp->strain_radial);
  if (!lp->linear) fprintf(out, ", lambda_c %.5g, lambda_r %.5g", lp->lambda_circ, lp->lambda_radial);
  fprintf(out, "\n  kappa       circ %.3g .. %.3g, mean %.3g; radial %.3g .. %.3g, mean %.3g dyn\n", v->kappa_circ.min,
          v->kappa_circ.max, v->kappa_circ.mean, v->kappa_radial.min, v->kappa_radial.max, v->kappa_radial.mean);
  fprintf(out, "  equilibrium new law at %.4g mmHg: |F| = %.2e dyn (loaded solve %.2e)\n", p->pressure_mmHg,
          v->residual_new_law, d->newton.residual[d->newton.iterations]);
  fprintf(out, "  moduli      tangent, h = %.3g cm: circ %.3g, radial %.3g dyn/cm^2, ratio %.1f\n", lp->thickness,
          v->moduli.circ_mean, v->moduli.radial_mean, v->moduli.ratio);
  const ibv_newton_report *r = &v->open_newton;
  fprintf(out, "  open        p = 0, free edge held: Newton %d its, |F| %.2e -> %.2e dyn, %.2f s\n", r->iterations,
          r->residual[0], r->residual[r->iterations], v->t_open);
  fprintf(out,
          "              strain circ %.3f .. %.3f (mean %.3f), radial %.3f .. %.3f (mean %.3f); "
          "min distance to axis %.3f cm\n",
          v->open_strain_circ.min, v->open_strain_circ.max, v->open_strain_circ.mean, v->open_strain_radial.min,
          v->open_strain_radial.max, v->open_strain_radial.mean, v->open_min_axis_distance);
  if (v->with_structure) {
    const ibv_structure *s = &v->structure;
    const ibv_valve_parts *vp = &v->parts;
    fprintf(out, "  structure   %zu vertices, %zu springs, %zu targets (layer spacing %.4g cm)\n", s->n, s->ns, s->nt,
            vp->layer_spacing);
    fprintf(out, "              leaflet targets per layer %ld/%ld/%ld; split vertices %ld/%ld/%ld\n",
            vp->targets_per_layer[0], vp->targets_per_layer[1], vp->targets_per_layer[2], vp->split_per_layer[0],
            vp->split_per_layer[1], vp->split_per_layer[2]);
    fprintf(out, "              springs: leaflet circ %ld, radial %ld, cross-layer %ld, partition %ld, cylinder %ld\n",
            vp->springs_per_kind[IBV_KIND_LEAFLET_CIRC], vp->springs_per_kind[IBV_KIND_LEAFLET_RADIAL],
            vp->springs_per_kind[IBV_KIND_CROSS_LAYER], vp->springs_per_kind[IBV_KIND_PARTITION],
            vp->springs_per_kind[IBV_KIND_CYLINDER]);
    fprintf(out,
            "              partition polar %zu + Cartesian %zu per layer 1, cylinder %zu, tracers %zu, "
            "meter %zu\n",
            ibv_valve_parts_count_group(vp, IBV_GROUP_POLAR), ibv_valve_parts_count_group(vp, IBV_GROUP_CARTESIAN),
            ibv_valve_parts_count_group(vp, IBV_GROUP_CYLINDER), ibv_valve_parts_count_group(vp, IBV_GROUP_TRACER),
            vp->nmeter);
  }
  fprintf(out, "  time        loaded %.2f, law %.2f, open %.2f, structure %.2f, total %.2f s\n", v->t_loaded, v->t_law,
          v->t_open, v->t_structure, v->t_total);
}
