/* cmd_run.c -- `ibvalve run SCENE`: a general immersed-boundary scene (cardio/ibscene.h).
 *
 * Reads the scene, builds it (cardio/ibrun.h), steps to t_end and writes
 *   PREFIX_trace.tsv    '#'-header, then t and the scalars the scene's output.trace asks for,
 *                       every trace_every steps (and at t = 0);
 *   PREFIX_markers.tsv  marker positions x y z every markers_interval s, one block per
 *                       snapshot ("# t = ..." then one line per marker, blocks separated by
 *                       two blank lines: gnuplot's `index`), for the page figures and movies;
 *   PREFIX_profile.tsv  at the end, when output.profile names an axis: cell-centre
 *                       coordinate, cross-section mean pressure and velocity components.
 *   PREFIX_frames.h5 and PREFIX.xdmf  when output.frames (or --frames) is set: the frames of
 *                       `ibvalve fsi`, one format (cardio/frames.h; what a run shows:
 *                       ibv_ibrun_frames_open in cardio/ibrun.h), for ParaView and VisIt.
 * A run stopped by the blow-up guard (ib/ibstep.h) keeps what it wrote, prints the guard's
 * message and exits with status 6. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cardio/ibrun.h"
#include "cardio/ibscene.h"
#include "commands.h"

static void usage_run(FILE *out) {
  fprintf(out,
          "usage: ibvalve run SCENE [options]\n"
          "\n"
          "Run a general immersed-boundary scene: a 2-D or 3-D box of fluid (periodic or walled\n"
          "axes), built-in shapes (ellipse, line, cylinder, sphere) or an HDF5 structure file,\n"
          "springs and target points, and an optional body-force or pressure-jump drive. The\n"
          "teaching scenes are in scenes/ (start with scenes/ellipse.md); the file format is in\n"
          "src/cardio/ibscene.h.\n"
          "\n"
          "  SCENE              the scene file (libconfig)\n"
          "  --out PREFIX       output prefix (default: the scene's output.prefix)\n"
          "  --dt DT            time step, s\n"
          "  --t-end T          end time, s\n"
          "  --kernel NAME      IB_3, IB_4, IB_5, IB_6, BSPLINE_3 ... BSPLINE_6\n"
          "  --stiffness F      multiply every spring and target stiffness by F\n"
          "  --frames T         write a frame every T s (default: the scene's output.frames;\n"
          "                     0: none): PREFIX_frames.h5 and PREFIX.xdmf (ParaView, VisIt)\n"
          "  -q, --quiet        no progress lines\n"
          "  -h, --help         this text\n"
          "\n"
          "Writes PREFIX_trace.tsv, PREFIX_markers.tsv (if markers_interval > 0),\n"
          "PREFIX_profile.tsv (if output.profile is set) and the frames (if output.frames > 0:\n"
          "markers, springs and surfaces with displacement; velocity and pressure on the 2-D\n"
          "plane, or on the planes x, y, z through a 3-D box's centre, and the 3-D field every\n"
          "output.fields s; layout in src/cardio/frames.h).\n"
          "Exit status: 0 done, 1 run-time failure, 2 bad input, 6 the run blew up (the\n"
          "blow-up guard fired: the message names the step, the velocity and the spring).\n");
}

static void write_markers(FILE *f, ibv_ibrun *r) {
  const double *X = ibv_ibrun_positions(r);
  size_t n = ibv_ibrun_structure(r)->n;
  fprintf(f, "# t = %.9g\n", ibv_ibrun_time(r));
  for (size_t m = 0; m < n; m++) fprintf(f, "%.9g\t%.9g\t%.9g\n", X[3 * m], X[3 * m + 1], X[3 * m + 2]);
  fprintf(f, "\n\n");
}

static void write_row(FILE *f, ibv_ibrun *r, double *row) {
  ibv_ibrun_trace(r, row);
  int n = ibv_ibrun_trace_count(r);
  for (int c = 0; c < n; c++) fprintf(f, c ? "\t%.12g" : "%.12g", row[c]);
  fputc('\n', f);
}

int cmd_run(int argc, char **argv) {
  const char *scene_path = NULL, *opt_out = NULL, *opt_kernel = NULL;
  double opt_dt = 0, opt_t_end = -1, opt_stiff = 0, opt_frames = -1;
  int quiet = 0, have_dt = 0, have_t_end = 0, have_stiff = 0; /* given values are all checked */
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
    int takes = !strcmp(a, "--out") || !strcmp(a, "--dt") || !strcmp(a, "--t-end") || !strcmp(a, "--kernel") ||
                !strcmp(a, "--stiffness") || !strcmp(a, "--frames");
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage_run(stdout);
      return 0;
    }
    if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      quiet = 1;
      continue;
    }
    if (takes && !val) {
      fprintf(stderr, "ibvalve run: command line: %s needs a value (see ibvalve run --help)\n", a);
      return 2;
    }
    if (takes) i++;
    if (!strcmp(a, "--out"))
      opt_out = val;
    else if (!strcmp(a, "--kernel"))
      opt_kernel = val;
    else if (!strcmp(a, "--dt")) {
      if (arg_number("run", a, val, &opt_dt)) return 2;
      have_dt = 1;
    } else if (!strcmp(a, "--t-end")) {
      if (arg_number("run", a, val, &opt_t_end)) return 2;
      have_t_end = 1;
    } else if (!strcmp(a, "--stiffness")) {
      if (arg_number("run", a, val, &opt_stiff)) return 2;
      have_stiff = 1;
    } else if (!strcmp(a, "--frames")) {
      if (arg_number("run", a, val, &opt_frames)) return 2;
      if (!(opt_frames >= 0)) {
        fprintf(stderr, "ibvalve run: command line: --frames %s, expected T >= 0 (s; 0: none)\n", val);
        return 2;
      }
    } else if (a[0] == '-') {
      fprintf(stderr, "ibvalve run: command line: unknown option '%s' (see ibvalve run --help)\n", a);
      return 2;
    } else if (!scene_path)
      scene_path = a;
    else {
      fprintf(stderr, "ibvalve run: command line: more than one scene file ('%s', '%s')\n", scene_path, a);
      return 2;
    }
  }
  if (!scene_path) {
    fprintf(stderr, "ibvalve run: command line: no scene file (see ibvalve run --help; scenes/ has examples)\n");
    return 2;
  }
  ibv_ibscene sc;
  ibv_err err;
  if (ibv_ibscene_read_file(&sc, scene_path, &err)) {
    fprintf(stderr, "ibvalve run: %s\n", err.msg);
    return 2;
  }
  if (opt_out) snprintf(sc.prefix, sizeof sc.prefix, "%s", opt_out);
  if (opt_kernel) snprintf(sc.kernel, sizeof sc.kernel, "%s", opt_kernel);
  if (have_dt) sc.dt = opt_dt; /* ibv_ibscene_check below refuses a bad one */
  if (have_t_end) sc.t_end = opt_t_end;
  if (have_stiff) sc.stiffness_factor = opt_stiff;
  if (opt_frames >= 0) sc.frames_interval = opt_frames;
  if (sc.frames_interval == 0) sc.fields_interval = 0;
  if (ibv_ibscene_check(&sc, &err)) {
    fprintf(stderr, "ibvalve run: command line: %s\n", err.msg);
    return 2;
  }
  ibv_ibrun *r;
  int rc = ibv_ibrun_create(&r, &sc, &err);
  if (rc) {
    fprintf(stderr, "ibvalve run: %s\n", err.msg);
    return rc == IBV_EINPUT ? 2 : 1;
  }
  char path[3][600];
  snprintf(path[0], sizeof path[0], "%s_trace.tsv", sc.prefix);
  snprintf(path[1], sizeof path[1], "%s_markers.tsv", sc.prefix);
  snprintf(path[2], sizeof path[2], "%s_profile.tsv", sc.prefix);
  int want_markers = sc.markers_interval > 0 && ibv_ibrun_positions(r);
  FILE *tr = fopen(path[0], "w"), *mk = want_markers ? fopen(path[1], "w") : NULL;
  if (!tr || (want_markers && !mk)) {
    fprintf(stderr, "ibvalve run: %s: %s\n", !tr ? path[0] : path[1], strerror(errno));
    if (tr) fclose(tr);
    ibv_ibrun_free(r);
    return 1;
  }
  int ncol = ibv_ibrun_trace_count(r);
  double *row = malloc((size_t)ncol * sizeof *row);
  ibv_frames *fr = NULL;
  if (row && sc.frames_interval > 0) {
    ibv_frames_params fp;
    ibv_frames_params_default(&fp);
    fp.frame_interval = sc.frames_interval;
    fp.field_interval = sc.fields_interval;
    if ((rc = ibv_ibrun_frames_open(r, &fr, sc.prefix, &fp, &err)) || (rc = ibv_ibrun_frames_write(r, fr, &err)))
      fprintf(stderr, "ibvalve run: %s\n", err.msg);
  }
  if (!row || rc) {
    if (!row) fprintf(stderr, "ibvalve run: out of memory\n");
    free(row);
    ibv_frames_free(fr);
    fclose(tr);
    if (mk) fclose(mk);
    ibv_ibrun_free(r);
    return rc == IBV_EINPUT ? 2 : 1;
  }
  fprintf(tr, "# %s: ibvalve run, h = %g cm, dt = %g s, kernel %s, stiffness x %g\n#", scene_path, sc.h, sc.dt,
          sc.kernel, sc.stiffness_factor);
  for (int c = 0; c < ncol; c++) fprintf(tr, " %s", ibv_ibrun_trace_name(r, c));
  fputc('\n', tr);
  write_row(tr, r, row);
  if (mk) write_markers(mk, r);
  long nsteps = ibv_ibrun_nsteps(r), every_m = want_markers ? lround(sc.markers_interval / sc.dt) : 0;
  if (every_m < 1) every_m = 1;
  double t0 = ibv_wall();
  int status = 0;
  if (!quiet)
    printf("ibvalve run: %s: %ld steps of %g s, %zu markers, %zu springs, %zu triangles, %d x %d x %d cells\n",
           scene_path, nsteps, sc.dt, ibv_ibrun_structure(r)->n, ibv_ibrun_structure(r)->ns,
           ibv_ibrun_triangle_count(r), sc.cells[0], sc.cells[1], sc.cells[2]);
  for (long n = 1; n <= nsteps; n++) {
    if ((rc = ibv_ibrun_step(r, &err))) {
      fprintf(stderr, "ibvalve run: %s\n", err.msg);
      status = rc == IBV_EBLOWUP ? 6 : 1;
      break;
    }
    if (n % sc.trace_every == 0 || n == nsteps) write_row(tr, r, row);
    if (mk && (n % every_m == 0 || n == nsteps)) write_markers(mk, r);
    if (fr && (rc = ibv_ibrun_frames_write(r, fr, &err))) {
      fprintf(stderr, "ibvalve run: %s\n", err.msg);
      status = 1;
      break;
    }
    if (!quiet && nsteps >= 10 && n % (nsteps / 10) == 0)
      printf("  t = %-10.6g  %3ld%%  %.1f s\n", ibv_ibrun_time(r), 100 * n / nsteps, ibv_wall() - t0);
  }
  if (status == 0 && sc.profile_axis >= 0) {
    int n = sc.cells[sc.profile_axis];
    double *x = malloc((size_t)n * 5 * sizeof(double));
    FILE *pf = x ? fopen(path[2], "w") : NULL;
    if (!pf) {
      fprintf(stderr, "ibvalve run: %s: %s\n", path[2], x ? strerror(errno) : "out of memory");
      status = 1;
    } else {
      ibv_ibrun_profile(r, sc.profile_axis, x, x + n, x + 2 * n);
      fprintf(pf, "# %s: cross-section means along axis %d at t = %g\n# x p u v w\n", scene_path, sc.profile_axis,
              ibv_ibrun_time(r));
      for (int i = 0; i < n; i++)
        fprintf(pf, "%.9g\t%.12g\t%.12g\t%.12g\t%.12g\n", x[i], x[n + i], x[2 * n + 3 * i], x[2 * n + 3 * i + 1],
                x[2 * n + 3 * i + 2]);
      fclose(pf);
    }
    free(x);
  }
  if (fclose(tr) || (mk && fclose(mk))) {
    fprintf(stderr, "ibvalve run: writing %s: %s\n", sc.prefix, strerror(errno));
    if (!status) status = 1;
  }
  if (!quiet)
    printf("ibvalve run: %s at t = %g s after %.2f s wall; wrote %s%s%s\n", status ? "stopped" : "done",
           ibv_ibrun_time(r), ibv_wall() - t0, path[0], mk ? ", " : "", mk ? path[1] : "");
  if (!quiet && fr)
    printf("ibvalve run: %ld frames in %s_frames.h5, described by %s.xdmf\n", ibv_frames_count(fr), sc.prefix,
           sc.prefix);
  ibv_frames_free(fr);
  free(row);
  ibv_ibrun_free(r);
  return status;
}
