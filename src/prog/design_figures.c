/* design_figures.c -- the PNG view and the figure data of `ibvalve design`
 * (design_figures.h). */
#include "design_figures.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "valve/constitutive.h"
#include "valve/equilibrium.h"
#include "valve/moduli_diagonal.h"

/* the scripts of figures/program, embedded by tools/embed.sh (Makefile) */
extern const char ibv_embed_valve_view_gp[], ibv_embed_design_data_gp[];

/* The curves of the PNG: every 4th circumferential fibre and every 4th radial
 * curve (all of them on coarse meshes), one index a leaflet. */
int figures_plot_loaded(const ibv_leaflet *lf, const char *png, const char *heading) {
  char dat[4096];
  snprintf(dat, sizeof dat, "%s.dat", png);
  FILE *f = fopen(dat, "w");
  if (!f) {
    fprintf(stderr, "ibvalve design: %s: %s\n", dat, strerror(errno));
    return 1;
  }
  int stride = lf->N >= 96 ? lf->N / 48 : 1;
  for (int m = 0; m < 3; m++) {
    fprintf(f, "# leaflet %d circumferential fibres\n", m);
    for (int k = 0; k < lf->K; k += (k + stride < lf->K || k == lf->K - 1) ? stride : lf->K - 1 - k) {
      for (int j = m * lf->N_each; j <= (m + 1) * lf->N_each; j++) {
        const double *x = lf->X + 3 * ibv_pt(lf, j, k);
        fprintf(f, "%.6f %.6f %.6f\n", x[0], x[1], x[2]);
      }
      fprintf(f, "\n");
      if (k == lf->K - 1) break;
    }
    for (int j = m * lf->N_each; j <= (m + 1) * lf->N_each; j += stride) {
      for (int k = 0; k < lf->K; k++) {
        const double *x = lf->X + 3 * ibv_pt(lf, j, k);
        fprintf(f, "%.6f %.6f %.6f\n", x[0], x[1], x[2]);
      }
      fprintf(f, "\n");
    }
    fprintf(f, "\n");
  }
  fclose(f);
  FILE *gp = popen("gnuplot 2>&1", "w");
  if (!gp) {
    fprintf(stderr, "ibvalve design: cannot run gnuplot (apt-get install gnuplot-nox)\n");
    return 1;
  }
  fprintf(gp, "dat = '%s'\nout = '%s'\nheading = '%s'\n", dat, png, heading);
  fputs(ibv_embed_valve_view_gp, gp);
  int st = pclose(gp);
  remove(dat);
  if (st != 0) {
    fprintf(stderr,
            "ibvalve design: gnuplot failed (status %d); is gnuplot installed? "
            "(apt-get install gnuplot-nox)\n",
            st);
    return 1;
  }
  return 0;
}

/* Grid positions, one row k per gnuplot block: j k x y z. */
static void write_grid(FILE *f, const ibv_leaflet *lf) {
  fprintf(f, "# j k x_cm y_cm z_cm  (N = %d, K = %d; a blank line after each row k)\n", lf->N, lf->K);
  for (int k = 0; k < lf->K; k++) {
    for (int j = 0; j <= lf->N; j++) {
      const double *x = lf->X + 3 * ibv_pt(lf, j, k);
      fprintf(f, "%d %d %.8f %.8f %.8f\n", j, k, x[0], x[1], x[2]);
    }
    fprintf(f, "\n");
  }
}

/* Plain-column data for the paper's figures (see the header lines) and the
 * script that draws them. */
int figures_write_data(const char *dir, const ibv_valve *v) {
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "ibvalve design: %s: %s\n", dir, strerror(errno));
    return 1;
  }
  char path[4096];
  const char *names[] = {"loaded.dat", "open.dat", "vertex_maps.dat", "constitutive_curves.dat", "figures.gp"};
  FILE *f[5];
  for (int q = 0; q < 5; q++) {
    snprintf(path, sizeof path, "%s/%s", dir, names[q]);
    f[q] = fopen(path, "w");
    if (!f[q]) {
      fprintf(stderr, "ibvalve design: %s: %s\n", path, strerror(errno));
      for (int r = 0; r < q; r++) fclose(f[r]);
      return 1;
    }
  }
  const ibv_leaflet *lf = &v->loaded.leaflet, *ref = &v->reference;
  write_grid(f[0], lf);
  write_grid(f[1], &v->open);
  size_t np = (size_t)lf->N * lf->K;
  double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
  if (!gc || !gr) {
    free(gc);
    free(gr);
    for (int q = 0; q < 5; q++) fclose(f[q]);
    return 1;
  }
  ibv_link_forces(lf, gc, gr);
  fprintf(f[2],
          "# loaded configuration, per grid point (j,k): j k x y z (cm), link force of the circumferential link\n"
          "# (j,k)-(j+1,k) and radial link (j,k)-(j,k+1) (dyn, 0 if unused), tangent moduli sigma_c sigma_r\n"
          "# (dyn/cm^2, paper/model.md §C12), kappa of those two links (dyn); a blank line after each row k\n"
          "# j k x y z T_circ T_radial sigma_circ sigma_radial kappa_circ kappa_radial\n");
  for (int k = 0; k < lf->K; k++) {
    for (int j = 0; j < lf->N; j++) {
      int i = ibv_pt(lf, j, k);
      const double *x = lf->X + 3 * i;
      double kc = ref->circ[i].law == IBV_LINK_NONE ? 0 : ref->circ[i].p1;
      double kr = ref->radial[i].law == IBV_LINK_NONE || k == lf->K - 1 ? 0 : ref->radial[i].p1;
      fprintf(f[2], "%d %d %.8f %.8f %.8f %.6e %.6e %.6e %.6e %.6e %.6e\n", j, k, x[0], x[1], x[2], gc[i], gr[i],
              v->sigma_c[i], v->sigma_r[i], kc, kr);
    }
    fprintf(f[2], "\n");
  }
  free(gc);
  free(gr);
  /* tau(E) / f: every law passes through 1 at its prescribed loaded strain */
  fprintf(
      f[3],
      "# constitutive curves of the four laws of the paper, tension / loaded link force against strain E\n"
      "# (tau = kappa (exp(lambda E) - 1) with kappa = f / (exp(lambda E*) - 1); linear tau = f E / E*;\n"
      "#  no force in compression), E* = 0.15 circ, 0.54 radial\n"
      "# E standard_circ standard_radial linear_circ linear_radial half_circ half_radial double_circ double_radial\n");
  const char *laws[4] = {"standard", "linear", "half_rate", "double_rate"};
  ibv_constitutive_params lp[4];
  for (int q = 0; q < 4; q++) {
    ibv_err e;
    ibv_constitutive_variant(&lp[q], laws[q], &e);
  }
  for (int s = 0; s <= 140; s++) {
    double E = -0.1 + 0.005 * s;
    fprintf(f[3], "%.4f", E);
    for (int q = 0; q < 4; q++)
      for (int dir = 0; dir < 2; dir++) {
        double Es = dir ? lp[q].strain_radial : lp[q].strain_circ, lam = dir ? lp[q].lambda_radial : lp[q].lambda_circ;
        ibv_link l = lp[q].linear ? (ibv_link){IBV_LINK_LINEAR, 1 / Es, 1, 0}
                                  : (ibv_link){IBV_LINK_EXP, 1 / expm1(lam * Es), 1, lam};
        fprintf(f[3], " %.6e", ibv_collagen_tension(&l, E, NULL));
      }
    fprintf(f[3], "\n");
  }
  fputs(ibv_embed_design_data_gp, f[4]);
  int bad = 0;
  for (int q = 0; q < 5; q++) bad |= fclose(f[q]) != 0;
  return bad;
}

/* ---- the paper's construction figures and numbers (make paper) ---- */

static FILE *open_in(const char *dir, const char *name) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  if (!f) fprintf(stderr, "ibvalve design: %s: %s\n", path, strerror(errno));
  return f;
}

/* annulus.dat: indices 0-2 the annulus of each leaflet (x y z leaflet, each
 * its own data set), index 3-5 the commissure columns, index 6 the tips. */
static void write_annulus(FILE *f, const ibv_leaflet *lf) {
  fprintf(f,
          "# the annulus (row k = 0) and commissures of the loaded configuration, cm\n"
          "# index 0-2: annulus of leaflet m = 0, 1, 2 (columns j = m N_each .. (m+1) N_each): x y z m\n"
          "# index 3-5: commissure columns j = m N_each, k = 0 .. K-1 (the Dirichlet attachment lines): x y z m\n"
          "# index 6: commissure tips (k = K-1): x y z m\n");
  for (int m = 0; m < 3; m++) {
    for (int j = m * lf->N_each; j <= (m + 1) * lf->N_each; j++) {
      const double *x = lf->X + 3 * ibv_pt(lf, j, 0);
      fprintf(f, "%.6f %.6f %.6f %d\n", x[0], x[1], x[2], m);
    }
    fprintf(f, "\n\n");
  }
  for (int m = 0; m < 3; m++) {
    for (int k = 0; k < lf->K; k++) {
      const double *x = lf->X + 3 * ibv_pt(lf, m * lf->N_each, k);
      fprintf(f, "%.6f %.6f %.6f %d\n", x[0], x[1], x[2], m);
    }
    fprintf(f, "\n\n");
  }
  for (int m = 0; m < 3; m++) {
    const double *x = lf->X + 3 * ibv_pt(lf, m * lf->N_each, lf->K - 1);
    fprintf(f, "%.6f %.6f %.6f %d\n", x[0], x[1], x[2], m);
  }
}

static void write_mesh(FILE *f, const ibv_leaflet *lf, int j0, int j1, int stride);

/* Mean of the values of the links at point (j,k) of leaflet 0 that carry a law:
 * circumferential links to j-1, j+1 inside the leaflet (radial = 0) or radial
 * links to k-1, k+1 (radial = 1). vals are per owning point (N K). */
static double point_mean(const ibv_leaflet *lf, const double *vals, int j, int k, int radial) {
  double s = 0;
  int n = 0;
  if (!radial) {
    if (j > 0 && lf->circ[ibv_pt(lf, j - 1, k)].law != IBV_LINK_NONE) {
      s += vals[ibv_pt(lf, j - 1, k)];
      n++;
    }
    if (j < lf->N_each && lf->circ[ibv_pt(lf, j, k)].law != IBV_LINK_NONE) {
      s += vals[ibv_pt(lf, j, k)];
      n++;
    }
  } else {
    if (k > 0 && lf->radial[ibv_pt(lf, j, k - 1)].law != IBV_LINK_NONE) {
      s += vals[ibv_pt(lf, j, k - 1)];
      n++;
    }
    if (k < lf->K - 1 && lf->radial[ibv_pt(lf, j, k)].law != IBV_LINK_NONE) {
      s += vals[ibv_pt(lf, j, k)];
      n++;
    }
  }
  return n ? s / n : NAN;
}

/* leaflet0.dat (rows k as blocks) and leaflet0_mesh8.dat (its every-8th
 * curves): leaflet 0, j = 0 .. N_each, at the loaded positions, with the
 * point values the tension and modulus figures colour by. */
static void write_leaflet0(FILE *f, FILE *fc, const ibv_valve *v, const double *gc, const double *gr) {
  const ibv_leaflet *lf = &v->loaded.leaflet;
  int Ne = lf->N_each;
  size_t np = (size_t)lf->N * lf->K;
  double *tc = malloc(np * sizeof(double)), *tr = malloc(np * sizeof(double)), *sr = malloc(np * sizeof(double));
  if (!tc || !tr || !sr) {
    free(tc);
    free(tr);
    free(sr);
    return;
  }
  for (int k = 0; k < lf->K; k++)
    for (int j = 0; j <= Ne; j++) {
      int i = ibv_pt(lf, j, k);
      tc[i] = point_mean(lf, gc, j, k, 0);
      tr[i] = point_mean(lf, gr, j, k, 1);
      sr[i] = v->sigma_r[i];
    }
  /* the commissure columns have no radial link (both ends held): colour them
     with the mean of their two neighbours, as the authors' plots do */
  for (int k = 0; k < lf->K; k++)
    for (int j = 0; j <= Ne; j += Ne) {
      int i = ibv_pt(lf, j, k), in = ibv_pt(lf, j == 0 ? 1 : Ne - 1, k);
      tr[i] = tr[in];
      sr[i] = v->sigma_r[in];
    }
  fprintf(f,
          "# leaflet 0 of the predicted loaded configuration (j = 0 .. N_each = %d, k = 0 .. K-1 = %d), values\n"
          "# at the grid points: circumferential / radial link force (dyn, mean of the point's links in that\n"
          "# direction), tangent moduli sigma_c, sigma_r (dyn/cm^2, model.md §C12) and their ratio. At the\n"
          "# commissure columns, which have no radial link, the radial values are the neighbour column's.\n"
          "# j k x y z T_circ T_radial sigma_circ sigma_radial ratio   (a blank line after each row k)\n",
          Ne, lf->K - 1);
  for (int k = 0; k < lf->K; k++) {
    for (int j = 0; j <= Ne; j++) {
      int i = ibv_pt(lf, j, k);
      const double *x = lf->X + 3 * i;
      double sc = v->sigma_c[i];
      fprintf(f, "%d %d %.8f %.8f %.8f %.6e %.6e %.6e %.6e %.6e\n", j, k, x[0], x[1], x[2], tc[i], tr[i], sc, sr[i],
              sr[i] > 0 ? sc / sr[i] : NAN);
    }
    fprintf(f, "\n");
  }
  write_mesh(fc, lf, 0, Ne, 8);
  free(tc);
  free(tr);
  free(sr);
}

/* *_mesh8.dat: every stride-th fibre (row k, and the free edge) and cross-fibre
 * (column j) of columns j0 .. j1, each curve at full resolution and its own
 * data set (two blank lines after each), for line overlays. */
static void write_mesh(FILE *f, const ibv_leaflet *lf, int j0, int j1, int stride) {
  fprintf(f, "# every %dth fibre (rows k, index by index) then every %dth cross-fibre (columns j = %d .. %d): x y z\n",
          stride, stride, j0, j1);
  for (int k = 0; k < lf->K; k++) {
    if (k % stride && k != lf->K - 1) continue;
    for (int j = j0; j <= j1; j++) {
      const double *x = lf->X + 3 * ibv_pt(lf, j, k);
      fprintf(f, "%.6f %.6f %.6f\n", x[0], x[1], x[2]);
    }
    fprintf(f, "\n\n");
  }
  for (int j = j0; j <= j1; j += stride) {
    for (int k = 0; k < lf->K; k++) {
      const double *x = lf->X + 3 * ibv_pt(lf, j, k);
      fprintf(f, "%.6f %.6f %.6f\n", x[0], x[1], x[2]);
    }
    fprintf(f, "\n\n");
  }
}

/* setup.dat: the simulation set-up of paper Fig. "schematic" from the
 * structure that goes into the design file (/structure) and the FSI box. */
static void write_setup(FILE *f, const ibv_valve *v, const figures_box *box) {
  const ibv_structure *s = &v->structure;
  const ibv_valve_parts *vp = &v->parts;
  double L = box->half_width, z0 = box->z_lo, z1 = box->z_lo + 4 * box->half_width, zs = box->z_lo + box->straightener;
  fprintf(f,
          "# simulation set-up: the FSI box [-L, L]^2 x [z_lo, z_lo + 4L] (L = %g, z_lo = %g cm), the flow\n"
          "# straightener slab z_lo .. z_lo + %g cm, and vertices of the design's /structure (layer 0), cm\n"
          "# index 0: box edges (x y z); index 1: straightener slab top edges; index 2: partition vertices\n"
          "# (every 4th, polar and Cartesian net); index 3: cylinder scaffold (every 3rd); index 4: flow-meter\n"
          "# ring (closed); index 5: open-configuration leaflet layer 0 (every 4th vertex)\n",
          L, z0, box->straightener);
  const double sq[5][2] = {{-L, -L}, {L, -L}, {L, L}, {-L, L}, {-L, -L}};
  for (int e = 0; e < 2; e++) {
    for (int c = 0; c < 5; c++) fprintf(f, "%g %g %g\n", sq[c][0], sq[c][1], e ? z1 : z0);
    fprintf(f, "\n");
  }
  for (int c = 0; c < 4; c++) fprintf(f, "%g %g %g\n%g %g %g\n\n", sq[c][0], sq[c][1], z0, sq[c][0], sq[c][1], z1);
  fprintf(f, "\n");
  for (int c = 0; c < 5; c++) fprintf(f, "%g %g %g\n", sq[c][0], sq[c][1], zs);
  fprintf(f, "\n\n");
  const int want[3][2] = {{IBV_GROUP_POLAR, IBV_GROUP_CARTESIAN}, {IBV_GROUP_CYLINDER, -1}, {IBV_GROUP_LEAFLET, -1}};
  const int stride[3] = {4, 3, 4};
  for (int q = 0; q < 3; q++) {
    if (q == 2) { /* the meter ring first: index 4 */
      for (size_t m = 0; m <= vp->nmeter && vp->nmeter; m++) {
        const double *x = s->X + 3 * (size_t)vp->meter[m % vp->nmeter];
        fprintf(f, "%.6f %.6f %.6f\n", x[0], x[1], x[2]);
      }
      fprintf(f, "\n\n");
    }
    long c = 0;
    for (size_t i = 0; i < s->n; i++) {
      if (vp->group[i] != want[q][0] && vp->group[i] != want[q][1]) continue;
      if (c++ % stride[q]) continue;
      const double *x = s->X + 3 * i;
      fprintf(f, "%.6f %.6f %.6f\n", x[0], x[1], x[2]);
    }
    fprintf(f, "\n\n");
  }
}

/* The mean tangent moduli of every law variant, from the same loaded
 * configuration (model.md §C14), by both estimators. */
static void write_variant_moduli(FILE *f, const ibv_valve *v) {
  for (int q = 0; ibv_constitutive_variant_names[q]; q++) {
    ibv_constitutive_params lp;
    ibv_err e;
    ibv_leaflet ref;
    ibv_moduli m, m2;
    if (ibv_constitutive_variant(&lp, ibv_constitutive_variant_names[q], &e) ||
        ibv_reference_from_loaded(&ref, &v->loaded.leaflet, &lp, &e))
      continue;
    if (!ibv_tangent_moduli(&ref, lp.thickness, NULL, NULL, &m, &e)) {
      fprintf(f, "modulus_circ_%s\t%.6e\tdyn/cm^2\tmean circumferential tangent modulus, law %s\n",
              ibv_constitutive_variant_names[q], m.circ_mean, ibv_constitutive_variant_names[q]);
      fprintf(f, "modulus_radial_%s\t%.6e\tdyn/cm^2\tmean radial tangent modulus, law %s\n",
              ibv_constitutive_variant_names[q], m.radial_mean, ibv_constitutive_variant_names[q]);
      fprintf(f, "modulus_ratio_%s\t%.6g\t1\tratio of the means, law %s\n", ibv_constitutive_variant_names[q], m.ratio,
              ibv_constitutive_variant_names[q]);
    }
    if (!ibv_tangent_moduli_diagonal(&ref, lp.thickness, &m2, &e)) {
      fprintf(
          f, "modulus_circ_%s_diagonal\t%.6e\tdyn/cm^2\tthe same by the diagonal estimator (authors' published code)\n",
          ibv_constitutive_variant_names[q], m2.circ_mean);
      fprintf(
          f,
          "modulus_radial_%s_diagonal\t%.6e\tdyn/cm^2\tthe same by the diagonal estimator (authors' published code)\n",
          ibv_constitutive_variant_names[q], m2.radial_mean);
      fprintf(f, "modulus_ratio_%s_diagonal\t%.6g\t1\tthe same by the diagonal estimator (authors' published code)\n",
              ibv_constitutive_variant_names[q], m2.ratio);
    }
    ibv_leaflet_free(&ref);
  }
}

/* numbers.tsv: every number the paper's construction sections state, as
 * this design computes it (key, value, unit, what). */
static void write_numbers(FILE *f, const ibv_valve *v, const figures_box *box) {
  const ibv_loaded *d = &v->loaded;
  const ibv_leaflet *lf = &d->leaflet;
  const ibv_loaded_params *p = &d->params;
  double tb = ibv_tension_base(p), r = p->radius;
  double ann = 0;
  for (int j = 0; j < lf->N; j++) ann += ibv_dist3(lf->X + 3 * ibv_pt(lf, j, 0), lf->X + 3 * ibv_pt(lf, j + 1, 0));
  double fluid_dx = 2 * box->half_width / 96, target = fluid_dx / 2; /* the paper's fine grid, 96 cells across */
  int implied = 3 * (int)lround(pow(2, lround(log2(ann / (3 * target)))));
  double zmax = IBV_PI * r / 3, ds = 2 * IBV_PI * r / lf->N;
  int Nz = (int)floor(zmax / ds);
  fprintf(f, "key\tvalue\tunit\twhat\n");
#define NUM(key, fmt, val, unit, what) fprintf(f, "%s\t" fmt "\t%s\t%s\n", key, val, unit, what)
  NUM("N", "%d", lf->N, "1", "columns of the leaflet mesh");
  NUM("K", "%d", lf->K, "1", "rows of the leaflet mesh");
  NUM("inertio_elastic_time", "%.6e", r * sqrt(1.0 / 1e7), "s", "r sqrt(rho/eta), rho = 1 g/cm^3, eta = 1e7 dyn/cm^2");
  NUM("radius", "%.6g", r, "cm", "annulus radius r");
  NUM("annulus_height", "%.6g", p->tip_factor * r, "cm", "annular (commissure tip) height 1.4 r");
  NUM("commissure_low", "%.6g", p->h1_factor * r, "cm", "lowest commissure attachment 0.9 r");
  NUM("pressure", "%.6g", p->pressure_mmHg, "mmHg", "design pressure");
  NUM("alpha", "%.6e", p->alpha_factor * tb, "dyn", "maximum circumferential tension alpha");
  NUM("beta", "%.6e", p->beta_factor * tb, "dyn", "maximum radial tension beta");
  NUM("a_annulus", "%.6g", p->a_annulus, "cm", "decreasing-tension a at the annulus");
  NUM("a_free_edge", "%.6g", p->a_free_edge, "cm", "decreasing-tension a at the free edge");
  NUM("b", "%.6g", p->b, "cm", "decreasing-tension b");
  NUM("loaded_free_edge", "%.6f", d->free_edge, "cm", "loaded free edge, commissure to commissure");
  NUM("loaded_height", "%.6f", d->height, "cm", "loaded height, centre column");
  NUM("reference_free_edge", "%.6f", v->ref_free_edge, "cm", "reference free edge (sum of rest lengths)");
  NUM("reference_free_edge_row_below", "%.6f", ibv_reference_free_edge(&v->reference, 1), "cm",
      "reference free edge summed on row K-2 (the authors' loop)");
  NUM("reference_height", "%.6f", v->ref_height, "cm", "reference height");
  NUM("newton_iterations", "%d", d->newton.iterations, "1", "Newton steps of the loaded solve");
  NUM("newton_residual", "%.3e", d->newton.residual[d->newton.iterations], "dyn", "final |F|_2 of the loaded solve");
  NUM("kappa_circ_min", "%.6e", v->kappa_circ.min, "dyn", "circumferential stiffness coefficient, min");
  NUM("kappa_circ_max", "%.6e", v->kappa_circ.max, "dyn", "circumferential stiffness coefficient, max");
  NUM("kappa_circ_mean", "%.6e", v->kappa_circ.mean, "dyn", "circumferential stiffness coefficient, mean");
  NUM("tension_circ_min", "%.6e", d->circ_tension.min, "dyn", "circumferential link tension, min");
  NUM("tension_circ_max", "%.6e", d->circ_tension.max, "dyn", "circumferential link tension, max");
  NUM("tension_circ_mean", "%.6e", d->circ_tension.mean, "dyn", "circumferential link tension, mean");
  NUM("kappa_radial_min", "%.6e", v->kappa_radial.min, "dyn", "radial stiffness coefficient, min");
  NUM("kappa_radial_max", "%.6e", v->kappa_radial.max, "dyn", "radial stiffness coefficient, max");
  NUM("kappa_radial_mean", "%.6e", v->kappa_radial.mean, "dyn", "radial stiffness coefficient, mean");
  NUM("tension_radial_min", "%.6e", d->radial_tension.min, "dyn", "radial link tension, min");
  NUM("tension_radial_max", "%.6e", d->radial_tension.max, "dyn", "radial link tension, max");
  NUM("tension_radial_mean", "%.6e", d->radial_tension.mean, "dyn", "radial link tension, mean");
  NUM("strain_circ", "%.6g", v->constitutive.strain_circ, "1", "prescribed loaded strain E_c");
  NUM("strain_radial", "%.6g", v->constitutive.strain_radial, "1", "prescribed loaded strain E_r");
  NUM("lambda_circ", "%.15g", v->constitutive.lambda_circ, "1", "exponential rate lambda_c (constant in the code)");
  NUM("lambda_radial", "%.15g", v->constitutive.lambda_radial, "1", "exponential rate lambda_r (constant in the code)");
  NUM("lambda_circ_half", "%.6g", v->constitutive.lambda_circ / 2, "1", "half-rate variant lambda_c");
  NUM("lambda_radial_half", "%.6g", v->constitutive.lambda_radial / 2, "1", "half-rate variant lambda_r");
  NUM("lambda_circ_double", "%.6g", v->constitutive.lambda_circ * 2, "1", "double-rate variant lambda_c");
  NUM("lambda_radial_double", "%.6g", v->constitutive.lambda_radial * 2, "1", "double-rate variant lambda_r");
  NUM("thickness", "%.6g", v->constitutive.thickness, "cm", "leaflet thickness h");
  NUM("layer_spacing", "%.6g", v->parts.layer_spacing, "cm", "distance between the three layers");
  NUM("layers", "%d", v->structure_params.layers, "1", "leaflet layers");
  NUM("annulus_length", "%.6f", ann, "cm", "3-D length of the annulus polygon (row k = 0)");
  NUM("structure_target_mesh", "%.6g", target, "cm", "target structure mesh width, half the fine fluid mesh");
  NUM("N_implied", "%d", implied, "1", "3 * 2^p nearest (in log) to annulus length / target mesh width");
  NUM("mesh_width", "%.6g", ds, "cm", "2 pi r / N");
  NUM("cylinder_height", "%.6f", zmax, "cm", "cylinder scaffold height pi r / 3");
  NUM("cylinder_top", "%.6f", zmax * (Nz - 1) / Nz, "cm", "z of the cylinder's top ring of vertices");
  NUM("fluid_half_width", "%.6g", box->half_width, "cm", "L of the fluid box");
  NUM("fluid_z_lo", "%.6g", box->z_lo, "cm", "bottom of the fluid box");
  NUM("fluid_dx_fine", "%.6g", fluid_dx, "cm", "fluid mesh width of the paper's 96 x 96 x 192 grid");
  NUM("straightener_height", "%.6g", box->straightener, "cm", "flow-straightener slab thickness");
  NUM("structure_vertices", "%zu", v->structure.n, "1", "vertices of /structure");
  NUM("open_newton_iterations", "%d", v->open_newton.iterations, "1", "Newton steps of the open configuration");
#undef NUM
  write_variant_moduli(f, v);
}

int figures_write_paper(const char *dir, const ibv_valve *v, const figures_box *box) {
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "ibvalve design: %s: %s\n", dir, strerror(errno));
    return 1;
  }
  const ibv_leaflet *lf = &v->loaded.leaflet;
  size_t np = (size_t)lf->N * lf->K;
  double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
  if (!gc || !gr) {
    free(gc);
    free(gr);
    fprintf(stderr, "ibvalve design: out of memory\n");
    return 1;
  }
  ibv_link_forces(lf, gc, gr);
  int bad = 0;
  FILE *f;
  if ((f = open_in(dir, "annulus.dat"))) {
    write_annulus(f, lf);
    bad |= fclose(f) != 0;
  } else
    bad = 1;
  FILE *fc = open_in(dir, "leaflet0_mesh8.dat");
  if ((f = open_in(dir, "leaflet0.dat")) && fc)
    write_leaflet0(f, fc, v, gc, gr);
  else
    bad = 1;
  if (f) bad |= fclose(f) != 0;
  if (fc) bad |= fclose(fc) != 0;
  if ((f = open_in(dir, "loaded_mesh8.dat"))) {
    write_mesh(f, lf, 0, lf->N, 8);
    bad |= fclose(f) != 0;
  } else
    bad = 1;
  if (v->with_structure) {
    if ((f = open_in(dir, "setup.dat"))) {
      write_setup(f, v, box);
      bad |= fclose(f) != 0;
    } else
      bad = 1;
  }
  if ((f = open_in(dir, "numbers.tsv"))) {
    write_numbers(f, v, box);
    bad |= fclose(f) != 0;
  } else
    bad = 1;
  free(gc);
  free(gr);
  return bad;
}
