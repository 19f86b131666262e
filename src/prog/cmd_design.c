/* cmd_design.c -- `ibvalve design`: construct a valve from a scene.
 *
 * Reads the scene's design group (or the embedded default scene), applies the
 * command-line overrides, optionally tunes a_free_edge and b (tuning.h), runs
 * the loaded solve alone (--loaded-only) or the whole pipeline (valve.h),
 * prints the report, writes the HDF5 design file (h5io.h) and, on request,
 * the PNG view and the figure data (design_figures.h). Every input is checked
 * before anything is written. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cardio/boxforce.h"
#include "cardio/orifice.h"
#include "cardio/scene.h"
#include "commands.h"
#include "design_figures.h"
#include "valve/h5io.h"
#include "valve/static_load.h"
#include "valve/tuning.h"
#include "valve/valve.h"
#include "valve/variants.h"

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
          "  --N N              override design.N (3*2^k: 12, ..., 192, 384, 768 at most;\n"
          "                     384 takes seconds, 768 many minutes)\n"
          "  --pressure MMHG    override design.pressure_mmHg (> 0, <= 1000)\n"
          "  --law NAME         constitutive variant: standard, linear, half_rate, double_rate,\n"
          "                     low_strain (0.10/0.36), high_strain (0.20/0.72)\n"
          "  --geometry NAME    geometry variant: standard, minus2mm_free_edge, plus2mm_free_edge,\n"
          "                     minus2mm_height, plus2mm_height (tuned automatically)\n"
          "  --tune FE H        tune a_free_edge and b (a_annulus held) to a loaded free edge FE\n"
          "                     and height H, cm, coarse to fine from N = 96\n"
          "  --loaded-only      stop after the loaded configuration (its report, /loaded only)\n"
          "  --data DIR         write plain-column figure data into DIR (gnuplot reads them;\n"
          "                     not with --loaded-only)\n"
          "  --static-load LIST after the design, the closed valve under each pressure of LIST\n"
          "                     (mmHg, comma-separated, e.g. 20,40,60,80,120,200): the design's\n"
          "                     links, Newton with continuation outwards from the design\n"
          "                     pressure; a table of strains, free edge, reach past the axis,\n"
          "                     slack and prolapse (and static_load.dat with --data)\n"
          "  --out FILE         HDF5 design file to write (default valve.h5)\n"
          "  --png FILE         PNG view of the loaded leaflets (default valve.png)\n"
          "  --no-png           do not draw the PNG (no gnuplot needed)\n"
          "  --print-scene      print the embedded default scene and exit\n"
          "  -q, --quiet        print only errors\n"
          "  -h, --help         this text\n");
}

/* The command line of `ibvalve design`. */
#define STATIC_LOAD_MAX 32
typedef struct design_args {
  const char *scene_path, *out, *png, *law, *geometry, *data_dir;
  int quiet, loaded_only, N, have_N, have_pressure, have_tune;
  double pressure, tune_fe, tune_h;
  int n_static;                        /* --static-load: how many pressures */
  double static_mmHg[STATIC_LOAD_MAX]; /* and which */
} design_args;

static int compare_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* --static-load's list: comma-separated pressures in mmHg, each > 0 and <= 1000, kept sorted
 * ascending. 0 or 2 (reported). */
static int parse_pressures(const char *list, design_args *o) {
  const char *s = list;
  o->n_static = 0;
  for (;;) {
    char item[64];
    size_t n = strcspn(s, ",");
    double p;
    if (n == 0 || n >= sizeof item || o->n_static == STATIC_LOAD_MAX) {
      fprintf(stderr,
              "ibvalve design: command line: --static-load '%s': expected up to %d pressures in mmHg, "
              "comma-separated (e.g. 20,40,60,80)\n",
              list, STATIC_LOAD_MAX);
      return 2;
    }
    memcpy(item, s, n);
    item[n] = 0;
    if (arg_number("design", "--static-load", item, &p)) return 2;
    if (!(p > 0) || !(p <= 1000)) {
      fprintf(stderr, "ibvalve design: command line: --static-load: pressure %s mmHg: expected > 0 and <= 1000\n",
              item);
      return 2;
    }
    o->static_mmHg[o->n_static++] = p;
    if (!s[n]) {
      qsort(o->static_mmHg, (size_t)o->n_static, sizeof(double), compare_double);
      return 0;
    }
    s += n + 1;
  }
}

/* 0: parsed; 1: --help or --print-scene done; 2: bad input (reported). */
static int parse_args(int argc, char **argv, design_args *o) {
  *o = (design_args){.out = "valve.h5", .png = "valve.png"};
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int has_val = i + 1 < argc;
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage_design(stdout);
      return 1;
    } else if (!strcmp(a, "--print-scene")) {
      fputs(ibv_scene_default_text(), stdout);
      return 1;
    } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet"))
      o->quiet = 1;
    else if (!strcmp(a, "--no-png"))
      o->png = NULL;
    else if (!strcmp(a, "--loaded-only"))
      o->loaded_only = 1;
    else if (!strcmp(a, "--tune")) {
      if (i + 2 >= argc) {
        fprintf(stderr, "ibvalve design: command line: --tune needs two values FE H (see ibvalve design --help)\n");
        return 2;
      }
      if (arg_number("design", a, argv[i + 1], &o->tune_fe) || arg_number("design", a, argv[i + 2], &o->tune_h))
        return 2;
      if (!(o->tune_fe > 0) || !(o->tune_h > 0)) {
        fprintf(stderr, "ibvalve design: command line: --tune %s %s: expected lengths > 0 (cm)\n", argv[i + 1],
                argv[i + 2]);
        return 2;
      }
      i += 2;
      o->have_tune = 1;
    } else if ((!strcmp(a, "--N") || !strcmp(a, "--pressure") || !strcmp(a, "--out") || !strcmp(a, "--png") ||
                !strcmp(a, "--law") || !strcmp(a, "--geometry") || !strcmp(a, "--data") ||
                !strcmp(a, "--static-load")) &&
               !has_val) {
      fprintf(stderr, "ibvalve design: command line: %s needs a value (see ibvalve design --help)\n", a);
      return 2;
    } else if (!strcmp(a, "--N")) {
      if (arg_int("design", a, argv[++i], &o->N)) return 2;
      o->have_N = 1;
    } else if (!strcmp(a, "--pressure")) {
      if (arg_number("design", a, argv[++i], &o->pressure)) return 2;
      o->have_pressure = 1;
    } else if (!strcmp(a, "--out"))
      o->out = argv[++i];
    else if (!strcmp(a, "--png"))
      o->png = argv[++i];
    else if (!strcmp(a, "--law"))
      o->law = argv[++i];
    else if (!strcmp(a, "--geometry"))
      o->geometry = argv[++i];
    else if (!strcmp(a, "--data"))
      o->data_dir = argv[++i];
    else if (!strcmp(a, "--static-load")) {
      if (parse_pressures(argv[++i], o)) return 2;
    } else if (a[0] == '-') {
      fprintf(stderr, "ibvalve design: command line: unknown option '%s' (see ibvalve design --help)\n", a);
      return 2;
    } else if (!o->scene_path)
      o->scene_path = a;
    else {
      fprintf(stderr, "ibvalve design: command line: more than one scene file ('%s', '%s')\n", o->scene_path, a);
      return 2;
    }
  }
  return 0;
}

/* The scene with the command line applied and checked; 0 or 2 (reported). */
static int read_scene(ibv_scene *scene, const design_args *o) {
  ibv_err err;
  int rc = o->scene_path ? ibv_scene_read_file(scene, o->scene_path, &err)
                         : ibv_scene_read_string(scene, ibv_scene_default_text(), "<default scene>", &err);
  if (rc) {
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
    return 2;
  }
  if (!scene->has_design && o->scene_path) {
    fprintf(stderr, "ibvalve design: %s: the scene has no 'design' group; nothing to design\n", o->scene_path);
    return 2;
  }
  if ((o->geometry &&
       ibv_geometry_variant_apply(&scene->design, o->geometry, &scene->tune_free_edge, &scene->tune_height, &err)) ||
      (o->law && ibv_constitutive_variant(&scene->constitutive, o->law, &err))) {
    fprintf(stderr, "ibvalve design: command line: %s\n", err.msg);
    return 2;
  }
  if (o->have_tune) {
    scene->tune_free_edge = o->tune_fe;
    scene->tune_height = o->tune_h;
  }
  if (o->have_N) scene->design.N = o->N;
  if (o->have_pressure) scene->design.pressure_mmHg = o->pressure;
  if (ibv_loaded_params_check(&scene->design, &err)) {
    fprintf(stderr, "ibvalve design: command line: %s\n", err.msg);
    return 2;
  }
  if (scene->design.N > IBV_LOADED_N_MAX) {
    fprintf(stderr, "ibvalve design: command line: N = %d: at most %d (N = 768 takes many minutes; see --help)\n",
            scene->design.N, IBV_LOADED_N_MAX);
    return 2;
  }
  return 0;
}

/* Tune a_free_edge and b to the scene's targets, coarse to fine from N = 96. */
static int tune(ibv_scene *scene, int quiet) {
  ibv_tuning_opts o;
  ibv_tuning_opts_default(&o, scene->tune_free_edge, scene->tune_height);
  ibv_tuning_report rep;
  ibv_err err;
  ibv_loaded_params *p = &scene->design;
  int Nc = p->N >= 96 ? 96 : p->N;
  double a0 = p->a_free_edge, b0 = p->b;
  if (ibv_tune_loaded(p, Nc, &o, NULL, &rep, NULL, &err)) {
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
    return 1;
  }
  if (!quiet)
    printf(
        "tuning        free edge %.4f, height %.4f cm from a_free_edge %g, b %g (a_annulus %g held):\n"
        "              a_free_edge %.6f, b %.6f; %d loaded solves (N = %d -> %d), %.2f s\n",
        scene->tune_free_edge, scene->tune_height, a0, b0, p->a_annulus, p->a_free_edge, p->b, rep.solves, Nc, p->N,
        rep.t_total);
  return 0;
}

/* Newton progress on stderr while the solves run (ctx: the start time). */
static void show_progress(void *ctx, const char *stage, int iteration, double residual, double step) {
  fprintf(stderr, "  %-6s Newton %2d  |F| = %.4e dyn  step %g  (%.2f s)\n", stage, iteration, residual, step,
          ibv_wall() - *(const double *)ctx);
}
static void show_loaded_progress(void *ctx, int iteration, double residual, double step) {
  show_progress(ctx, "loaded", iteration, residual, step);
}

static int plot_png(const ibv_leaflet *lf, const char *png, const ibv_loaded_params *p, int quiet) {
  char heading[256];
  snprintf(heading, sizeof heading, "ibvalve: predicted loaded configuration, N = %d, %.0f mmHg", lf->N,
           p->pressure_mmHg);
  if (figures_plot_loaded(lf, png, heading)) return 1;
  if (!quiet) printf("  wrote       %s\n", png);
  return 0;
}

/* --loaded-only: the loaded solve, its report and /loaded. */
static int design_loaded(const ibv_scene *scene, const design_args *o) {
  ibv_loaded d;
  ibv_err err;
  double t_start = ibv_wall();
  ibv_loaded_opts lo = {NULL, o->quiet ? NULL : show_loaded_progress, &t_start};
  if (ibv_loaded_solve(&d, &scene->design, &lo, &err)) {
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
    return 1;
  }
  if (!o->quiet) ibv_loaded_report(&d, stdout);
  int rc = ibv_h5_write_design(o->out, &d, &err);
  if (rc)
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
  else if (!o->quiet)
    printf("  wrote           %s\n", o->out);
  if (!rc && o->png) rc = plot_png(&d.leaflet, o->png, &d.params, o->quiet);
  ibv_loaded_free(&d);
  return rc ? 1 : 0;
}

/* One row of the --static-load table. */
typedef struct static_row {
  int solved, its;
  ibv_static_shape shape;
  double slack, prolapse;
} static_row;

/* The rows of one side of the design pressure: pressures p[i0], p[i0 + step], ... while inside
 * [0, n), each solved from the previous one's solution (the first from the reference). After a
 * pressure without an equilibrium the farther ones on this side are not tried: the way to them
 * passes it. 0, or 1 on an error other than a failed solve (reported). */
static int static_side(const ibv_leaflet *ref, const double *p, int n, int i0, int step, const ibv_newton_opts *no,
                       int quiet, static_row *row) {
  double t0 = ibv_wall();
  ibv_leaflet prev = {0};
  const ibv_leaflet *from = ref;
  int rc = 0;
  for (int i = i0; i >= 0 && i < n; i += step) {
    ibv_leaflet lf;
    ibv_err err;
    int solve_rc = ibv_static_load(&lf, from, p[i], no, &row[i].its, &err);
    if (solve_rc) {
      fprintf(stderr, "ibvalve design: %s\n", err.msg);
      if (solve_rc != IBV_ESOLVE) rc = 1;
      break;
    }
    double len[3], slack[3];
    ibv_static_shape_measure(&lf, &row[i].shape);
    if (ibv_free_edge_slack(lf.X, lf.N, lf.K, len, slack, &err) ||
        ibv_prolapse_depth(lf.X, lf.N, lf.K, &row[i].prolapse, NULL, &err)) {
      fprintf(stderr, "ibvalve design: static load at %g mmHg: %s\n", p[i], err.msg);
      ibv_leaflet_free(&lf);
      rc = 1;
      break;
    }
    row[i].slack = (slack[0] + slack[1] + slack[2]) / 3;
    row[i].solved = 1;
    if (!quiet)
      fprintf(stderr, "  static %6.4g mmHg: Newton %d its, reach %.4f cm  (%.2f s)\n", p[i], row[i].its,
              row[i].shape.centre_reach, ibv_wall() - t0);
    ibv_leaflet_free(&prev);
    prev = lf;
    from = &prev;
  }
  ibv_leaflet_free(&prev);
  return rc;
}

/* --static-load: the closed valve of the design under each pressure of the list (static_load.h),
 * swept outwards from the design pressure on both sides; a table on stdout and, with --data,
 * DIR/static_load.dat. 0, or 1 if a pressure had no equilibrium or on an error (reported). */
static int static_load_table(const ibv_valve *v, const design_args *o) {
  ibv_newton_opts no;
  ibv_newton_opts_default(&no);
  no.tol = v->loaded.params.tol;
  no.extra_iterations = v->loaded.params.extra_iterations;
  int n = o->n_static;
  const double *p = o->static_mmHg; /* ascending (parse_pressures) */
  static_row row[STATIC_LOAD_MAX] = {{0}};
  int above = 0; /* the first pressure above the design's */
  while (above < n && p[above] <= v->loaded.params.pressure_mmHg) above++;
  if (static_side(&v->reference, p, n, above - 1, -1, &no, o->quiet, row) ||
      static_side(&v->reference, p, n, above, 1, &no, o->quiet, row))
    return 1;
  FILE *dat = NULL;
  char path[4096];
  if (o->data_dir) {
    snprintf(path, sizeof path, "%s/static_load.dat", o->data_dir);
    if (!(dat = fopen(path, "w"))) {
      fprintf(stderr, "ibvalve design: cannot write %s\n", path);
      return 1;
    }
    fprintf(dat,
            "# ibvalve design --static-load: the closed valve (N = %d, law %s) under pressure p, design p* = %.4g "
            "mmHg\n# p_mmHg newton_its strain_circ strain_radial free_edge_cm slack centre_reach_cm prolapse_cm\n",
            v->reference.N, v->constitutive.linear ? "linear" : "exponential", v->loaded.params.pressure_mmHg);
  }
  if (!o->quiet)
    printf(
        "  static load (the design's links, free edge free, no contact; reach > 0: past the axis)\n"
        "    p (mmHg)  Newton  strain circ  radial  free edge (cm)   slack  reach (cm)  prolapse (cm)\n");
  int failed = 0;
  for (int i = 0; i < n; i++) {
    const static_row *r = &row[i];
    if (!r->solved) {
      failed++;
      if (!o->quiet) printf("    %8.4g  no equilibrium on the way from the design pressure\n", p[i]);
      if (dat) fprintf(dat, "# %g: no equilibrium on the way from the design pressure\n", p[i]);
      continue;
    }
    if (!o->quiet)
      printf("    %8.4g  %6d  %11.4f  %6.4f  %14.4f  %6.4f  %10.4f  %13.4f\n", p[i], r->its, r->shape.strain_circ,
             r->shape.strain_radial, r->shape.free_edge, r->slack, r->shape.centre_reach, r->prolapse);
    if (dat)
      fprintf(dat, "%g %d %.6f %.6f %.6f %.6f %.6f %.6f\n", p[i], r->its, r->shape.strain_circ, r->shape.strain_radial,
              r->shape.free_edge, r->slack, r->shape.centre_reach, r->prolapse);
  }
  if (dat && fclose(dat)) {
    fprintf(stderr, "ibvalve design: cannot write %s\n", path);
    return 1;
  }
  if (dat && !o->quiet) printf("  wrote       %s\n", path);
  if (failed)
    fprintf(stderr, "ibvalve design: --static-load: no equilibrium at %d of %d pressures (exit status 1)\n", failed, n);
  return failed ? 1 : 0;
}

/* The whole pipeline: report, design file, figure data, PNG. */
static int design_valve(const ibv_scene *scene, const design_args *o) {
  ibv_valve_params vp;
  ibv_valve_params_default(&vp);
  vp.loaded = scene->design;
  vp.constitutive = scene->constitutive;
  double t_start = ibv_wall();
  if (!o->quiet) {
    vp.progress = show_progress;
    vp.progress_ctx = &t_start;
  }
  ibv_valve v;
  ibv_err err;
  if (ibv_valve_design(&v, &vp, &err)) {
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
    return 1;
  }
  if (!o->quiet) ibv_valve_report(&v, stdout);
  int rc = ibv_h5_write_valve(o->out, &v, &err);
  if (rc)
    fprintf(stderr, "ibvalve design: %s\n", err.msg);
  else if (!o->quiet)
    printf("  wrote       %s\n", o->out);
  if (!rc && o->data_dir) {
    ibv_box_params bp;
    ibv_box_params_default(&bp);
    figures_box box = {scene->fsi.half_width, scene->fsi.z_lo, bp.straightener_height};
    rc = figures_write_data(o->data_dir, &v) || figures_write_paper(o->data_dir, &v, &box);
    if (!rc && !o->quiet)
      printf(
          "  wrote       %s/{loaded,open,vertex_maps,constitutive_curves}.dat, figures.gp,\n"
          "              %s/{annulus,leaflet0,leaflet0_mesh8,loaded_mesh8,setup}.dat, numbers.tsv\n",
          o->data_dir, o->data_dir);
  }
  if (!rc && o->n_static) rc = static_load_table(&v, o);
  if (!rc && o->png) rc = plot_png(&v.loaded.leaflet, o->png, &v.loaded.params, o->quiet);
  ibv_valve_free(&v);
  return rc ? 1 : 0;
}

int cmd_design(int argc, char **argv) {
  design_args o;
  int rc = parse_args(argc, argv, &o);
  if (rc) return rc == 1 ? 0 : 2;
  if (o.loaded_only && o.n_static) {
    fprintf(stderr, "ibvalve design: command line: --static-load needs the whole design, not --loaded-only\n");
    return 2;
  }
  ibv_scene scene;
  if (read_scene(&scene, &o)) return 2;
  if (!o.quiet) fprintf(stderr, "designing N = %d from %s ...\n", scene.design.N, scene.source);
  if (scene.tune_free_edge > 0 && tune(&scene, o.quiet)) return 1;
  return o.loaded_only ? design_loaded(&scene, &o) : design_valve(&scene, &o);
}
