/* ibvalve.c -- the ibvalve program: thin subcommand drivers over libibvalve.
 *
 *   ibvalve design [SCENE] [options]   design the valve of a scene (default: the
 *                                      paper's standard valve at N = 192)
 *
 * Exit status: 0 success, 1 run-time failure (solver, I/O, plotting),
 * 2 bad input (nothing is written). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <math.h>
#include <sys/stat.h>

#include "commands.h"
#include "valve/constitutive.h"
#include "valve/design.h"
#include "valve/equilibrium.h"
#include "valve/h5io.h"
#include "cardio/scene.h"
#include "valve/tuning.h"
#include "valve/valve.h"

static void usage_main(FILE *out) {
  fprintf(out,
          "usage: ibvalve COMMAND [options]\n"
          "\n"
          "ibvalve: the immersed boundary method and the design-based aortic valve model\n"
          "(Kaiser, Shad, Hiesinger, Marsden). Commands:\n"
          "  design    construct a valve: loaded configuration, constitutive law, open\n"
          "            configuration and thickened FSI structure; print the report, write\n"
          "            the HDF5 design file, a PNG view and (optionally) figure data\n"
          "  fsi       run the valve in fluid: Navier-Stokes, immersed boundary, Windkessel and\n"
          "            ventricular pressure over cardiac cycles\n"
          "  help      this text; `ibvalve COMMAND --help` describes a command's options\n"
          "\n"
          "Exit status: 0 success, 1 run-time failure, 2 bad input (nothing written),\n"
          "6 a simulation blew up (fsi).\n");
}

static void usage_design(FILE *out) {
  fprintf(out,
          "usage: ibvalve design [SCENE] [options]\n"
          "\n"
          "The whole model construction of the paper: the predicted loaded configuration\n"
          "(decreasing-tension law, Newton with line search, analytic Jacobian, UMFPACK), the\n"
          "reference lengths and collagen-like law per link, tangent moduli, the zero-pressure\n"
          "open configuration, and the three-layer structure for the FSI solver (partition,\n"
          "cylinder, targets, flow meter, tracers), all in one HDF5 file.\n"
          "\n"
          "  SCENE              scene file (libconfig, `version = 1; design = { ... };`);\n"
          "                     without one the embedded default scene is used: the paper's\n"
          "                     standard valve at N = 192 (see --print-scene)\n"
          "  --N N              override design.N (3*2^k: 48, 96, 192, 384, ...)\n"
          "  --pressure MMHG    override design.pressure_mmHg (> 0)\n"
          "  --law NAME         constitutive variant: standard, linear, half_rate, double_rate,\n"
          "                     low_strain (0.10/0.36), high_strain (0.20/0.72)\n"
          "  --geometry NAME    geometry variant: standard, minus2mm_free_edge, plus2mm_free_edge,\n"
          "                     minus2mm_height, plus2mm_height (tuned automatically)\n"
          "  --tune FE H        tune a_free_edge and b (a_annulus held) to a loaded free edge FE\n"
          "                     and height H, cm, coarse to fine from N = 96\n"
          "  --loaded-only      stop after the loaded configuration (issue-2 report, /loaded only)\n"
          "  --data DIR         write plain-column figure data into DIR (gnuplot reads them)\n"
          "  --out FILE         HDF5 design file to write (default valve.h5)\n"
          "  --png FILE         PNG view of the loaded leaflets (default valve.png)\n"
          "  --no-png           do not draw the PNG (no gnuplot needed)\n"
          "  --print-scene      print the embedded default scene and exit\n"
          "  -q, --quiet        print only errors\n"
          "  -h, --help         this text\n");
}

/* Parse an integer / number option value; 0 on success. */
static int parse_int(const char *opt, const char *s, int *v) {
  char *end;
  errno = 0;
  long x = strtol(s, &end, 10);
  if (errno || *end || end == s || x < -2147483647L || x > 2147483647L) {
    fprintf(stderr, "ibvalve design: command line: %s '%s': expected an integer\n", opt, s);
    return 1;
  }
  *v = (int)x;
  return 0;
}
static int parse_num(const char *opt, const char *s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  if (errno || *end || end == s) {
    fprintf(stderr, "ibvalve design: command line: %s '%s': expected a number\n", opt, s);
    return 1;
  }
  return 0;
}

/* Draw the loaded leaflets with gnuplot: every 4th circumferential fibre and
 * every 4th radial curve (all of them on coarse meshes), one colour a leaflet. */
static int plot_loaded(const ibv_leaflet *lf, const char *png, const char *title) {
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
  fprintf(gp,
          "set terminal pngcairo size 1400,700 font ',11'\n"
          "set output '%s'\n"
          "set multiplot layout 1,2 title '%s'\n"
          "set view equal xyz\n"
          "set xyplane 0\n"
          "set xlabel 'x (cm)'; set ylabel 'y (cm)'; set zlabel 'z (cm)'\n"
          "set title 'loaded leaflets, side view'\n"
          "set view 70, 30\n"
          "splot for [m=0:2] '%s' index m with lines lw 1 title sprintf('leaflet %%d', m+1)\n"
          "set title 'view from the aorta (+z)'\n"
          "set view 0, 0\n"
          "unset zlabel; unset ztics\n"
          "splot for [m=0:2] '%s' index m with lines lw 1 notitle\n"
          "unset multiplot\n",
          png, title, dat, dat);
  int st = pclose(gp);
  remove(dat);
  if (st != 0) {
    fprintf(stderr, "ibvalve design: gnuplot failed (status %d); is gnuplot installed? "
                    "(apt-get install gnuplot-nox)\n", st);
    return 1;
  }
  return 0;
}

static int plot_png(const ibv_leaflet *lf, const char *png, const ibv_design_params *p, int quiet) {
  char title[256];
  snprintf(title, sizeof title, "ibvalve: predicted loaded configuration, N = %d, %.0f mmHg", lf->N, p->pressure_mmHg);
  if (plot_loaded(lf, png, title)) return 1;
  if (!quiet) printf("  wrote       %s\n", png);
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

/* Plain-column data for the paper's figures (see the header lines). */
static int write_figure_data(const char *dir, const ibv_valve *v) {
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
  const ibv_leaflet *lf = &v->design.loaded, *ref = &v->reference;
  write_grid(f[0], lf);
  write_grid(f[1], &v->open);
  size_t np = (size_t)lf->N * lf->K;
  double *gc = malloc(np * sizeof(double)), *gr = malloc(np * sizeof(double));
  if (!gc || !gr) { free(gc); free(gr); for (int q = 0; q < 5; q++) fclose(f[q]); return 1; }
  ibv_link_forces(lf, gc, gr);
  fprintf(f[2], "# loaded configuration, per grid point (j,k): j k x y z (cm), link force of the circumferential link\n"
                "# (j,k)-(j+1,k) and radial link (j,k)-(j,k+1) (dyn, 0 if unused), tangent moduli sigma_c sigma_r\n"
                "# (dyn/cm^2, SPEC A9), kappa of those two links (dyn); a blank line after each row k\n"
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
  fprintf(f[4],
          "# gnuplot figures.gp (in this directory): the paper's construction figures\n"
          "set terminal pngcairo size 900,700 noenhanced\n"
          "set output 'loaded.png'; set view equal xyz; set title 'predicted loaded configuration'\n"
          "splot 'loaded.dat' u 3:4:5 w l lc rgb '#1f77b4' notitle\n"
          "set output 'open.png'; set title 'open configuration (p = 0)'\n"
          "splot 'open.dat' u 3:4:5 w l lc rgb '#2ca02c' notitle\n"
          "set output 'tension_circ.png'; set title 'circumferential link force (dyn)'; set pm3d map\n"
          "splot 'vertex_maps.dat' u 1:2:6 w pm3d notitle\n"
          "set output 'modulus_circ.png'; set title 'circumferential tangent modulus (dyn/cm^2)'\n"
          "splot 'vertex_maps.dat' u 1:2:8 w pm3d notitle\n"
          "set output 'modulus_radial.png'; set title 'radial tangent modulus (dyn/cm^2)'\n"
          "splot 'vertex_maps.dat' u 1:2:9 w pm3d notitle\n"
          "unset pm3d; unset view; set output 'laws.png'; set title 'tension / loaded force'; set xlabel 'strain E'\n"
          "set yrange [0:3]; set key left\n"
          "names = 'standard_circ standard_radial linear_circ linear_radial half_circ half_radial double_circ double_radial'\n"
          "plot for [c=2:9] 'constitutive_curves.dat' u 1:c w l lw 2 title word(names, c-1)\n");
  int bad = 0;
  for (int q = 0; q < 5; q++) bad |= fclose(f[q]) != 0;
  return bad;
}

/* Newton progress on stderr while the solves run (ctx: the start time). */
static void show_progress(void *ctx, const char *stage, int iteration, double residual, double step) {
  fprintf(stderr, "  %-6s Newton %2d  |F| = %.4e dyn  step %g  (%.2f s)\n", stage, iteration, residual, step,
          ibv_wall() - *(const double *)ctx);
}
static void show_loaded_progress(void *ctx, int iteration, double residual, double step) {
  show_progress(ctx, "loaded", iteration, residual, step);
}

static int cmd_design(int argc, char **argv) {
  const char *scene_path = NULL, *out = "valve.h5", *png = "valve.png";
  int quiet = 0, N = 0, have_N = 0;
  double pressure = 0, tune_fe = 0, tune_h = 0;
  int have_pressure = 0, loaded_only = 0, have_tune = 0;
  const char *law = NULL, *geometry = NULL, *data_dir = NULL;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int has_val = i + 1 < argc;
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) { usage_design(stdout); return 0; }
    else if (!strcmp(a, "--print-scene")) { fputs(ibv_scene_default_text(), stdout); return 0; }
    else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) quiet = 1;
    else if (!strcmp(a, "--no-png")) png = NULL;
    else if (!strcmp(a, "--loaded-only")) loaded_only = 1;
    else if (!strcmp(a, "--tune")) {
      if (i + 2 >= argc) {
        fprintf(stderr, "ibvalve design: command line: --tune needs two values FE H (see ibvalve design --help)\n");
        return 2;
      }
      if (parse_num(a, argv[i + 1], &tune_fe) || parse_num(a, argv[i + 2], &tune_h)) return 2;
      if (!(tune_fe > 0) || !(tune_h > 0)) {
        fprintf(stderr, "ibvalve design: command line: --tune %s %s: expected lengths > 0 (cm)\n", argv[i + 1],
                argv[i + 2]);
        return 2;
      }
      i += 2;
      have_tune = 1;
    }
    else if ((!strcmp(a, "--N") || !strcmp(a, "--pressure") || !strcmp(a, "--out") || !strcmp(a, "--png") ||
              !strcmp(a, "--law") || !strcmp(a, "--geometry") || !strcmp(a, "--data")) && !has_val) {
      fprintf(stderr, "ibvalve design: command line: %s needs a value (see ibvalve design --help)\n", a);
      return 2;
    }
    else if (!strcmp(a, "--N")) { if (parse_int(a, argv[++i], &N)) return 2; have_N = 1; }
    else if (!strcmp(a, "--pressure")) { if (parse_num(a, argv[++i], &pressure)) return 2; have_pressure = 1; }
    else if (!strcmp(a, "--out")) out = argv[++i];
    else if (!strcmp(a, "--png")) png = argv[++i];
    else if (!strcmp(a, "--law")) law = argv[++i];
    else if (!strcmp(a, "--geometry")) geometry = argv[++i];
    else if (!strcmp(a, "--data")) data_dir = argv[++i];
    else if (a[0] == '-') {
      fprintf(stderr, "ibvalve design: command line: unknown option '%s' (see ibvalve design --help)\n", a);
      return 2;
    } else if (!scene_path) scene_path = a;
    else {
      fprintf(stderr, "ibvalve design: command line: more than one scene file ('%s', '%s')\n", scene_path, a);
      return 2;
    }
  }
  ibv_scene scene;
  ibv_err err;
  int rc = scene_path ? ibv_scene_read_file(&scene, scene_path, &err)
                      : ibv_scene_read_string(&scene, ibv_scene_default_text(), "<default scene>", &err);
  if (rc) { fprintf(stderr, "ibvalve design: %s\n", err.msg); return 2; }
  if (!scene.has_design && scene_path) {
    fprintf(stderr, "ibvalve design: %s: the scene has no 'design' group; nothing to design\n", scene_path);
    return 2;
  }
  if (geometry && ibv_geometry_variant_apply(&scene.design, geometry, &scene.tune_free_edge, &scene.tune_height, &err)) {
    fprintf(stderr, "ibvalve design: command line: %s\n", err.msg);
    return 2;
  }
  if (law && ibv_constitutive_variant(&scene.constitutive, law, &err)) {
    fprintf(stderr, "ibvalve design: command line: %s\n", err.msg);
    return 2;
  }
  if (have_tune) { scene.tune_free_edge = tune_fe; scene.tune_height = tune_h; }
  if (have_N) scene.design.N = N;
  if (have_pressure) scene.design.pressure_mmHg = pressure;
  if (ibv_design_params_check(&scene.design, &err)) {
    fprintf(stderr, "ibvalve design: command line: %s\n", err.msg);
    return 2;
  }
  if (!quiet) fprintf(stderr, "designing N = %d from %s ...\n", scene.design.N, scene.source);
  if (scene.tune_free_edge > 0) {
    ibv_tuning_opts o;
    ibv_tuning_opts_default(&o, scene.tune_free_edge, scene.tune_height);
    ibv_tuning_report rep;
    int Nc = scene.design.N >= 96 ? 96 : scene.design.N;
    double a0 = scene.design.a_free_edge, b0 = scene.design.b;
    if ((rc = ibv_tune_design_coarse_to_fine(&scene.design, Nc, &o, NULL, &rep, NULL, &err))) {
      fprintf(stderr, "ibvalve design: %s\n", err.msg);
      return 1;
    }
    if (!quiet)
      printf("tuning        free edge %.4f, height %.4f cm from a_free_edge %g, b %g (a_annulus %g held):\n"
             "              a_free_edge %.6f, b %.6f; %d loaded solves (N = %d -> %d), %.2f s\n",
             scene.tune_free_edge, scene.tune_height, a0, b0, scene.design.a_annulus, scene.design.a_free_edge,
             scene.design.b, rep.solves, Nc, scene.design.N, rep.t_total);
  }
  if (loaded_only) {
    ibv_design d;
    double t_start = ibv_wall();
    if ((rc = ibv_design_loaded_progress(&d, &scene.design, NULL, quiet ? NULL : show_loaded_progress, &t_start,
                                         &err))) {
      fprintf(stderr, "ibvalve design: %s\n", err.msg);
      return 1;
    }
    if (!quiet) ibv_design_report(&d, stdout);
    rc = ibv_h5_write_design(out, &d, &err);
    if (rc) fprintf(stderr, "ibvalve design: %s\n", err.msg);
    else if (!quiet) printf("  wrote           %s\n", out);
    if (!rc && png) rc = plot_png(&d.loaded, png, &d.params, quiet);
    ibv_design_free(&d);
    return rc ? 1 : 0;
  }
  ibv_valve v;
  ibv_valve_structure_params sp;
  ibv_valve_structure_params_default(&sp);
  double t_start = ibv_wall();
  if ((rc = ibv_valve_design_progress(&v, &scene.design, &scene.constitutive, &sp, 1, quiet ? NULL : show_progress,
                                      &t_start, &err))) {
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
    return 1;
  }
  if (!quiet) ibv_valve_report(&v, stdout);
  if ((rc = ibv_h5_write_valve(out, &v, &err))) {
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
    ibv_valve_free(&v);
    return 1;
  }
  if (!quiet) printf("  wrote       %s\n", out);
  if (data_dir) {
    if (write_figure_data(data_dir, &v)) { ibv_valve_free(&v); return 1; }
    if (!quiet) printf("  wrote       %s/{loaded,open,vertex_maps,constitutive_curves}.dat, figures.gp\n", data_dir);
  }
  if (png && plot_png(&v.design.loaded, png, &v.design.params, quiet)) { ibv_valve_free(&v); return 1; }
  ibv_valve_free(&v);
  return 0;
}

int main(int argc, char **argv) {
  ibv_keep_freed_memory(); /* the factorisations reuse freed memory (ibv.h) */
  if (argc < 2 || !strcmp(argv[1], "-h") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "help")) {
    usage_main(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!strcmp(argv[1], "design")) return cmd_design(argc - 1, argv + 1);
  if (!strcmp(argv[1], "fsi")) return cmd_fsi(argc - 1, argv + 1);
  fprintf(stderr, "ibvalve: unknown command '%s' (expected: design, fsi, help)\n", argv[1]);
  return 2;
}
