/* loaded.c -- the predicted loaded configuration of loaded.h. */
#include "valve/loaded.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "valve/equilibrium.h"

void ibv_loaded_params_default(ibv_loaded_params *p) {
  p->N = 192;
  p->radius = 1.25;
  p->h1_factor = 0.9;
  p->tip_factor = 1.4;
  p->pressure_mmHg = 60.0;
  p->tension_ratio = 0.00477;
  p->alpha_factor = 1.6;
  p->beta_factor = 0.055;
  p->a_annulus = 36.0;
  p->a_free_edge = 91.6;
  p->b = 24.0;
  p->tol = 1e-3;
  p->extra_iterations = 2;
}

static int is_power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

int ibv_loaded_params_check(const ibv_loaded_params *p, ibv_err *err) {
  if (p->N % 3 != 0 || !is_power_of_two(p->N / 3) || p->N < 12 || p->N > 49152)
    return ibv_fail(err, IBV_EINPUT,
                    "N = %d: expected 3*2^k with 2 <= k <= 14 (12, 24, 48, 96, 192, 384, ..., 49152: the int indices "
                    "of its 3 N (N/6 + 1) coordinates)",
                    p->N);
  if (!(p->pressure_mmHg > 0) || !(p->pressure_mmHg <= IBV_LOADED_PRESSURE_MAX))
    return ibv_fail(err, IBV_EINPUT, "pressure_mmHg = %g: the loaded solve needs a pressure > 0 and <= %g mmHg",
                    p->pressure_mmHg, IBV_LOADED_PRESSURE_MAX);
  struct {
    const char *name;
    double v;
  } pos[] = {{"radius", p->radius},
             {"h1_factor", p->h1_factor},
             {"tip_factor", p->tip_factor},
             {"tension_ratio", p->tension_ratio},
             {"alpha_factor", p->alpha_factor},
             {"beta_factor", p->beta_factor},
             {"a_annulus", p->a_annulus},
             {"a_free_edge", p->a_free_edge},
             {"b", p->b},
             {"tol", p->tol}};
  for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
    if (!(pos[i].v > 0) || !isfinite(pos[i].v))
      return ibv_fail(err, IBV_EINPUT, "%s = %g: expected a finite value > 0", pos[i].name, pos[i].v);
  if (!(p->tip_factor > p->h1_factor))
    return ibv_fail(err, IBV_EINPUT, "tip_factor = %g must exceed h1_factor = %g", p->tip_factor, p->h1_factor);
  if (2 * IBV_PI / 6 > p->tip_factor)
    return ibv_fail(err, IBV_EINPUT, "tip_factor = %g: the initial free edge needs 2 pi/6 <= tip_factor",
                    p->tip_factor);
  if (p->extra_iterations < 0)
    return ibv_fail(err, IBV_EINPUT, "extra_iterations = %d: expected >= 0", p->extra_iterations);
  return IBV_OK;
}

double ibv_tension_base(const ibv_loaded_params *p) { return p->pressure_mmHg * IBV_MMHG / p->tension_ratio; }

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

void ibv_loaded_free(ibv_loaded *d) { ibv_leaflet_free(&d->leaflet); }

int ibv_loaded_solve(ibv_loaded *d, const ibv_loaded_params *p, const ibv_loaded_opts *opts, ibv_err *err) {
  const ibv_loaded_opts none = {NULL, NULL, NULL};
  if (!opts) opts = &none;
  const double *X0 = opts->X0;
  memset(d, 0, sizeof *d);
  double t0 = ibv_wall();
  d->params = *p;
  int rc = ibv_leaflet_create(&d->leaflet, p, err);
  if (rc) return rc;
  /* warm start: the Dirichlet points do not depend on a, b, alpha, beta, so
     only the unknowns are taken from X0 */
  if (X0)
    for (int i = 0; i < d->leaflet.N * d->leaflet.K; i++)
      if (!d->leaflet.dirichlet[i]) memcpy(d->leaflet.X + 3 * i, X0 + 3 * i, 3 * sizeof(double));
  d->t_setup = ibv_wall() - t0;
  ibv_newton_opts o;
  ibv_newton_opts_default(&o);
  o.tol = p->tol;
  o.extra_iterations = p->extra_iterations;
  o.progress = opts->progress;
  o.progress_ctx = opts->progress_ctx;
  rc = ibv_newton_solve(&d->leaflet, &o, &d->newton, err);
  if (rc) {
    ibv_loaded_free(d);
    return rc;
  }
  ibv_leaflet *lf = &d->leaflet;
  size_t np = (size_t)lf->N * lf->K;
  double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
  if (!gc || !gr) {
    free(gc);
    free(gr);
    ibv_loaded_free(d);
    return ibv_fail(err, IBV_ENOMEM, "design: out of memory");
  }
  ibv_link_forces(lf, gc, gr);
  d->circ_tension = ibv_link_stats(lf, 0, gc);
  d->radial_tension = ibv_link_stats(lf, 1, gr);
  free(gc);
  free(gr);
  d->free_edge = ibv_leaflet_free_edge(lf);
  d->height = ibv_leaflet_height(lf);
  d->t_total = ibv_wall() - t0;
  return IBV_OK;
}

void ibv_loaded_report(const ibv_loaded *d, FILE *out) {
  const ibv_leaflet *lf = &d->leaflet;
  const ibv_newton_report *nr = &d->newton;
  const ibv_loaded_params *p = &d->params;
  fprintf(out, "ibvalve design: predicted loaded configuration\n");
  fprintf(out, "  mesh            N = %d (N_each = %d), K = %d, %d unknowns\n", lf->N, lf->N_each, lf->K,
          nr->n_unknowns);
  fprintf(out, "  load            %.4g mmHg = %.6g dyn/cm^2\n", p->pressure_mmHg, p->pressure_mmHg * IBV_MMHG);
  double tb = p->pressure_mmHg * IBV_MMHG / p->tension_ratio;
  fprintf(out, "  coefficients    alpha = %.6g dyn, beta = %.6g dyn, a = %g -> %g, b = %g\n", p->alpha_factor * tb,
          p->beta_factor * tb, p->a_annulus, p->a_free_edge, p->b);
  fprintf(out, "  Newton          %d iterations%s\n", nr->iterations, nr->converged ? "" : " (NOT converged)");
  fprintf(out, "    it   |F|_2 (dyn)   step\n");
  fprintf(out, "    %2d   %.4e\n", 0, nr->residual[0]);
  for (int i = 1; i <= nr->iterations && i < IBV_NEWTON_HISTORY; i++)
    fprintf(out, "    %2d   %.4e    %g\n", i, nr->residual[i], nr->step[i - 1]);
  fprintf(out,
          "  time (s)        setup %.3f, assembly %.3f, symbolic %.3f, factorisation %.3f, "
          "solve %.3f, residuals %.3f, total %.3f\n",
          d->t_setup, nr->t_assemble, nr->t_symbolic, nr->t_numeric, nr->t_solve, nr->t_residual, d->t_total);
  fprintf(out, "  morphology      free edge %.4f cm, height %.4f cm\n", d->free_edge, d->height);
  fprintf(out, "  tension (dyn)   %-6s %6s  %11s %11s %11s\n", "", "links", "min", "max", "mean");
  fprintf(out, "                  %-6s %6ld  %11.4e %11.4e %11.4e\n", "circ", d->circ_tension.count,
          d->circ_tension.min, d->circ_tension.max, d->circ_tension.mean);
  fprintf(out, "                  %-6s %6ld  %11.4e %11.4e %11.4e\n", "radial", d->radial_tension.count,
          d->radial_tension.min, d->radial_tension.max, d->radial_tension.mean);
}
