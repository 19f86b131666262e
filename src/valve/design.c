/* design.c -- the loaded-configuration design pipeline of design.h. */
#include "valve/design.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "valve/equilibrium.h"

ibv_stats ibv_link_stats(const ibv_leaflet *lf, int radial, const double *g) {
  ibv_stats s = {0, DBL_MAX, -DBL_MAX, 0};
  const ibv_link *links = radial ? lf->radial : lf->circ;
  for (int i = 0; i < lf->N * lf->K; i++) {
    if (links[i].law == IBV_LINK_NONE) continue;
    s.count++;
    if (g[i] < s.min) s.min = g[i];
    if (g[i] > s.max) s.max = g[i];
    s.mean += g[i];
  }
  if (s.count) s.mean /= (double)s.count;
  return s;
}

void ibv_design_free(ibv_design *d) {
  ibv_leaflet_free(&d->loaded);
}

int ibv_design_loaded(ibv_design *d, const ibv_design_params *p, ibv_err *err) {
  return ibv_design_loaded_progress(d, p, NULL, NULL, NULL, err);
}

int ibv_design_loaded_from(ibv_design *d, const ibv_design_params *p, const double *X0, ibv_err *err) {
  return ibv_design_loaded_progress(d, p, X0, NULL, NULL, err);
}

int ibv_design_loaded_progress(ibv_design *d, const ibv_design_params *p, const double *X0,
                               void (*progress)(void *ctx, int iteration, double residual, double step),
                               void *ctx, ibv_err *err) {
  memset(d, 0, sizeof *d);
  double t0 = ibv_wall();
  d->params = *p;
  int rc = ibv_leaflet_create(&d->loaded, p, err);
  if (rc) return rc;
  /* warm start: the Dirichlet points do not depend on a, b, alpha, beta, so
     only the unknowns are taken from X0 */
  if (X0)
    for (int i = 0; i < d->loaded.N * d->loaded.K; i++)
      if (!d->loaded.dirichlet[i]) memcpy(d->loaded.X + 3 * i, X0 + 3 * i, 3 * sizeof(double));
  d->t_setup = ibv_wall() - t0;
  ibv_newton_opts o;
  ibv_newton_opts_default(&o);
  o.tol = p->tol;
  o.extra_iterations = p->extra_iterations;
  o.progress = progress;
  o.progress_ctx = ctx;
  rc = ibv_newton_solve(&d->loaded, &o, &d->newton, err);
  if (rc) { ibv_design_free(d); return rc; }
  ibv_leaflet *lf = &d->loaded;
  size_t np = (size_t)lf->N * lf->K;
  double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
  if (!gc || !gr) {
    free(gc); free(gr); ibv_design_free(d);
    return ibv_fail(err, IBV_ENOMEM, "design: out of memory");
  }
  ibv_link_forces(lf, gc, gr);
  d->circ_tension = ibv_link_stats(lf, 0, gc);
  d->radial_tension = ibv_link_stats(lf, 1, gr);
  free(gc); free(gr);
  d->free_edge = ibv_leaflet_free_edge(lf);
  d->height = ibv_leaflet_height(lf);
  d->t_total = ibv_wall() - t0;
  return IBV_OK;
}

void ibv_design_report(const ibv_design *d, FILE *out) {
  const ibv_leaflet *lf = &d->loaded;
  const ibv_newton_report *nr = &d->newton;
  const ibv_design_params *p = &d->params;
  fprintf(out, "ibvalve design: predicted loaded configuration\n");
  fprintf(out, "  mesh            N = %d (N_each = %d), K = %d, %d unknowns\n", lf->N, lf->N_each, lf->K,
          nr->n_unknowns);
  fprintf(out, "  load            %.4g mmHg = %.6g dyn/cm^2\n", p->pressure_mmHg, p->pressure_mmHg * IBV_MMHG);
  double tb = p->pressure_mmHg * IBV_MMHG / p->tension_ratio;
  fprintf(out, "  coefficients    alpha = %.6g dyn, beta = %.6g dyn, a = %g -> %g, b = %g\n",
          p->alpha_factor * tb, p->beta_factor * tb, p->a_annulus, p->a_free_edge, p->b);
  fprintf(out, "  Newton          %d iterations%s\n", nr->iterations, nr->converged ? "" : " (NOT converged)");
  fprintf(out, "    it   |F|_2 (dyn)   step\n");
  fprintf(out, "    %2d   %.4e\n", 0, nr->residual[0]);
  for (int i = 1; i <= nr->iterations && i < 256; i++)
    fprintf(out, "    %2d   %.4e    %g\n", i, nr->residual[i], nr->step[i - 1]);
  fprintf(out, "  time (s)        setup %.3f, assembly %.3f, symbolic %.3f, factorisation %.3f, "
               "solve %.3f, residuals %.3f, total %.3f\n",
          d->t_setup, nr->t_assemble, nr->t_symbolic, nr->t_numeric, nr->t_solve, nr->t_residual, d->t_total);
  fprintf(out, "  morphology      free edge %.4f cm (target 3.5), height %.4f cm (target 1.75)\n",
          d->free_edge, d->height);
  fprintf(out, "  tension (dyn)   %-6s %6s  %11s %11s %11s\n", "", "links", "min", "max", "mean");
  fprintf(out, "                  %-6s %6ld  %11.4e %11.4e %11.4e\n", "circ", d->circ_tension.count,
          d->circ_tension.min, d->circ_tension.max, d->circ_tension.mean);
  fprintf(out, "                  %-6s %6ld  %11.4e %11.4e %11.4e\n", "radial", d->radial_tension.count,
          d->radial_tension.min, d->radial_tension.max, d->radial_tension.mean);
}
