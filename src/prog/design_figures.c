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

/* the scripts of figures/program, embedded by tools/embed.sh (Makefile) */
extern const char ibv_embed_valve_view_gp[], ibv_embed_design_data_gp[];

/* The curves of the PNG: every 4th circumferential fibre and every 4th radial
 * curve (all of them on coarse meshes), one index a leaflet. */
int figures_plot_loaded(const ibv_leaflet *lf, const char *png, const char *heading) {
  char dat[4096];
  snprintf(dat, sizeof dat, "%s.dat", png);
  FILE *f = fopen(dat, "w");
  if (!f) { fprintf(stderr, "ibvalve design: %s: %s\n", dat, strerror(errno)); return 1; }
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
  if (!gp) { fprintf(stderr, "ibvalve design: cannot run gnuplot (apt-get install gnuplot-nox)\n"); return 1; }
  fprintf(gp, "dat = '%s'\nout = '%s'\nheading = '%s'\n", dat, png, heading);
  fputs(ibv_embed_valve_view_gp, gp);
  int st = pclose(gp);
  remove(dat);
  if (st != 0) {
    fprintf(stderr, "ibvalve design: gnuplot failed (status %d); is gnuplot installed? "
                    "(apt-get install gnuplot-nox)\n", st);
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
  if (!gc || !gr) { free(gc); free(gr); for (int q = 0; q < 5; q++) fclose(f[q]); return 1; }
  ibv_link_forces(lf, gc, gr);
  fprintf(f[2], "# loaded configuration, per grid point (j,k): j k x y z (cm), link force of the circumferential link\n"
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
  fprintf(f[3], "# constitutive curves of the four laws of the paper, tension / loaded link force against strain E\n"
                "# (tau = kappa (exp(lambda E) - 1) with kappa = f / (exp(lambda E*) - 1); linear tau = f E / E*;\n"
                "#  no force in compression), E* = 0.15 circ, 0.54 radial\n"
                "# E standard_circ standard_radial linear_circ linear_radial half_circ half_radial double_circ double_radial\n");
  const char *laws[4] = {"standard", "linear", "half_rate", "double_rate"};
  ibv_constitutive_params lp[4];
  for (int q = 0; q < 4; q++) { ibv_err e; ibv_constitutive_variant(&lp[q], laws[q], &e); }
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
