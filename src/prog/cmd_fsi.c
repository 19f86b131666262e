/* cmd_fsi.c -- `ibvalve fsi`: run the valve (or an empty channel) in fluid.
 *
 * Reads the scene's fsi group (scene.h) and the /structure of a design file,
 * runs fsi.h's loop and writes
 *   <output>_bc.dat    one line per step: t (s), P_ao, Q (ml/s), P_wk, P_lv (mmHg),
 *                      the columns of the authors' bc_data files;
 *   <output>_state.h5  the marker positions and circulation state, rewritten
 *                      every output_interval (temporary name, then renamed).
 * A run that stops being finite or stable (IBV_EBLOWUP) stops in that step,
 * names the step, time, velocity and marker, leaves the last good
 * <output>_state.h5 in place and exits with status 6. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "args.h"
#include "cardio/fsi.h"
#include "cardio/scene.h"
#include "commands.h"
#include "ib/structure.h"

static void usage_fsi(FILE *out) {
  fprintf(out,
          "usage: ibvalve fsi [SCENE] [options]\n"
          "\n"
          "Run the valve in fluid: staggered-grid Navier-Stokes (no-slip x, y walls, periodic z),\n"
          "the explicit midpoint IB step, the periodic body-force drive (P_lv - P_ao)/H, the flow\n"
          "straightener, the RCR Windkessel and the prescribed ventricular pressure. Defaults are\n"
          "the paper's coarse setup: 48x48x96 cells on [-2.25,2.25]^2 x [-4,5], dt 2.4e-5, IB_5,\n"
          "normal load, one beat (t_end 0.8 s).\n"
          "\n"
          "  SCENE              scene file with an fsi group (see src/cardio/scene.h)\n"
          "  --structure FILE   design file with /structure (from `ibvalve design`); without\n"
          "                     one the drive runs an empty channel\n"
          "  --nx N             cells across x and y (the box has N x N x 2N)\n"
          "  --dt DT            time step, s\n"
          "  --t-end T          end time, s\n"
          "  --load NAME        normal, hypotensive, hypertensive\n"
          "  --kernel NAME      IB_3, IB_4, IB_5, IB_6, BSPLINE_3 ... BSPLINE_6\n"
          "  --threads N        OpenMP threads, the most (a run tries 1 and N and uses the faster)\n"
          "  --out PREFIX       output prefix (default fsi): PREFIX_bc.dat, PREFIX_state.h5\n"
          "  --output-interval T  seconds between snapshots (default 0.01)\n"
          "  -q, --quiet        no progress lines\n"
          "\n"
          "FFTW's plans are measured once and kept (wisdom) in $IBV_FFTW_WISDOM, by default\n"
          "$XDG_CACHE_HOME/ibvalve/fftw.wisdom or ~/.cache/ibvalve/fftw.wisdom; IBV_FFTW_WISDOM=\"\"\n"
          "keeps none. OMP_WAIT_POLICY is PASSIVE unless set (threads sleep, not spin, when idle).\n"
          "  -h, --help         this text\n"
          "\n"
          "Exit status: 0 done, 1 run-time failure, 2 bad input, 6 the run blew up (the last good\n"
          "state is kept in PREFIX_state.h5).\n");
}

/* The FFTW wisdom cache (see usage_fsi); NULL when there is none to use. */
static const char *wisdom_cache(char *buf, size_t len) {
  const char *env = getenv("IBV_FFTW_WISDOM");
  if (env) return *env ? env : NULL;
  const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
  char dir[512];
  if (xdg && *xdg)
    snprintf(dir, sizeof dir, "%s/ibvalve", xdg);
  else if (home && *home)
    snprintf(dir, sizeof dir, "%s/.cache/ibvalve", home);
  else
    return NULL;
  char parent[512];
  snprintf(parent, sizeof parent, "%.*s", (int)(strrchr(dir, '/') - dir), dir);
  mkdir(parent, 0755); /* exists already: fine */
  if (mkdir(dir, 0755) != 0 && errno != EEXIST) return NULL;
  if (access(dir, W_OK) != 0) return NULL;
  if (snprintf(buf, len, "%s/fftw.wisdom", dir) >= (int)len) return NULL;
  return buf;
}

int cmd_fsi(int argc, char **argv) {
  const char *scene_path = NULL;
  const char *opt_structure = NULL, *opt_out = NULL, *opt_load = NULL, *opt_kernel = NULL;
  double v, opt_nx = 0, opt_dt = 0, opt_t_end = -1, opt_threads = 0, opt_interval = 0;
  int quiet = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *val = i + 1 < argc ? argv[i + 1] : NULL;
    int takes = !strcmp(a, "--structure") || !strcmp(a, "--nx") || !strcmp(a, "--dt") || !strcmp(a, "--t-end") ||
                !strcmp(a, "--load") || !strcmp(a, "--kernel") || !strcmp(a, "--threads") || !strcmp(a, "--out") ||
                !strcmp(a, "--output-interval");
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage_fsi(stdout);
      return 0;
    }
    if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      quiet = 1;
      continue;
    }
    if (takes && !val) {
      fprintf(stderr, "ibvalve fsi: command line: %s needs a value (see ibvalve fsi --help)\n", a);
      return 2;
    }
    if (takes) i++;
    if (!strcmp(a, "--structure"))
      opt_structure = val;
    else if (!strcmp(a, "--out"))
      opt_out = val;
    else if (!strcmp(a, "--load"))
      opt_load = val;
    else if (!strcmp(a, "--kernel"))
      opt_kernel = val;
    else if (!strcmp(a, "--nx")) {
      if (arg_number("fsi", a, val, &v) || v != floor(v)) return 2;
      opt_nx = v;
    } else if (!strcmp(a, "--threads")) {
      if (arg_number("fsi", a, val, &v) || v != floor(v)) return 2;
      opt_threads = v;
    } else if (!strcmp(a, "--dt")) {
      if (arg_number("fsi", a, val, &opt_dt)) return 2;
    } else if (!strcmp(a, "--t-end")) {
      if (arg_number("fsi", a, val, &opt_t_end)) return 2;
    } else if (!strcmp(a, "--output-interval")) {
      if (arg_number("fsi", a, val, &opt_interval)) return 2;
    } else if (a[0] == '-') {
      fprintf(stderr, "ibvalve fsi: command line: unknown option '%s' (see ibvalve fsi --help)\n", a);
      return 2;
    } else if (!scene_path)
      scene_path = a;
    else {
      fprintf(stderr, "ibvalve fsi: command line: more than one scene file ('%s', '%s')\n", scene_path, a);
      return 2;
    }
  }
  ibv_scene sc;
  ibv_err err;
  int rc = scene_path ? ibv_scene_read_file(&sc, scene_path, &err)
                      : ibv_scene_read_string(&sc, "version = 1;\n", "<command line>", &err);
  if (rc) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    return 2;
  }
  ibv_fsi_params *p = &sc.fsi;
  if (opt_structure) snprintf(sc.fsi_structure, sizeof sc.fsi_structure, "%s", opt_structure);
  if (opt_out) snprintf(sc.fsi_output, sizeof sc.fsi_output, "%s", opt_out);
  if (opt_kernel) snprintf(p->kernel, sizeof p->kernel, "%s", opt_kernel);
  if (opt_load && ibv_load_from_name(opt_load, &p->load, &err)) {
    fprintf(stderr, "ibvalve fsi: command line: --load: %s\n", err.msg);
    return 2;
  }
  if (opt_nx) p->nx = (int)opt_nx;
  if (opt_threads) p->threads = (int)opt_threads;
  if (opt_dt) p->dt = opt_dt;
  if (opt_t_end >= 0) sc.fsi_t_end = opt_t_end;
  if (opt_interval) sc.fsi_output_interval = opt_interval;
  char wisdom[600];
  if (!p->wisdom_path) p->wisdom_path = wisdom_cache(wisdom, sizeof wisdom);
  if (ibv_scene_fsi_check(&sc, &err)) { /* the scene's own values passed when it was read */
    fprintf(stderr, "ibvalve fsi: command line: %s\n", err.msg);
    return 2;
  }
  /* everything that can be checked is checked before anything is written */
  ibv_structure s;
  memset(&s, 0, sizeof s);
  int have_structure = sc.fsi_structure[0] != 0;
  if (have_structure && ibv_structure_read(sc.fsi_structure, &s, &err)) {
    fprintf(stderr, "ibvalve fsi: %s: %s\n", sc.fsi_structure, err.msg);
    return 2;
  }
  ibv_fsi *f;
  if ((rc = ibv_fsi_create(&f, p, have_structure ? &s : NULL, &err))) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    ibv_structure_free(&s);
    return rc == IBV_EINPUT ? 2 : 1;
  }
  char bc_path[600], state_path[600];
  snprintf(bc_path, sizeof bc_path, "%s_bc.dat", sc.fsi_output);
  snprintf(state_path, sizeof state_path, "%s_state.h5", sc.fsi_output);
  FILE *bc = fopen(bc_path, "w");
  if (!bc) {
    fprintf(stderr, "ibvalve fsi: %s: %s\n", bc_path, strerror(errno));
    ibv_fsi_free(f);
    ibv_structure_free(&s);
    return 1;
  }
  fprintf(bc, "# ibvalve fsi: t_s P_ao_mmHg Q_ml_s P_wk_mmHg P_lv_mmHg  (grid %dx%dx%d, dt %g, %s, %zu markers)\n",
          p->nx, p->nx, 2 * p->nx, p->dt, sc.fsi_structure[0] ? sc.fsi_structure : "no structure", s.n);
  long steps = (long)ceil(sc.fsi_t_end / p->dt - 1e-9);
  long per_output = (long)fmax(1, floor(sc.fsi_output_interval / p->dt + 0.5));
  long per_report = steps / 50 > 0 ? steps / 50 : 1;
  if (!quiet)
    fprintf(stderr, "ibvalve fsi: %ld steps of %g s on %dx%dx%d, %s, %zu markers\n", steps, p->dt, p->nx, p->nx,
            2 * p->nx, sc.fsi_structure[0] ? sc.fsi_structure : "empty channel", s.n);
  double t0 = ibv_wall();
  int status = 0;
  rc = ibv_fsi_write_snapshot(f, state_path, &err);
  for (long n = 0; !rc && n < steps; n++) {
    rc = ibv_fsi_step(f, &err);
    if (rc) break;
    ibv_fsi_state st;
    ibv_fsi_state_get(f, &st);
    fprintf(bc, "%.8f %.6f %.6f %.6f %.6f\n", st.t, st.P_ao / IBV_MMHG, st.Q, st.P_wk / IBV_MMHG, st.P_lv / IBV_MMHG);
    if ((n + 1) % per_output == 0 || n + 1 == steps) {
      fflush(bc);
      rc = ibv_fsi_write_snapshot(f, state_path, &err);
    }
    if (!quiet && ((n + 1) % per_report == 0 || n + 1 == steps)) {
      double el = ibv_wall() - t0;
      fprintf(stderr,
              "  step %7ld  t %.5f s  P_lv %7.2f  P_ao %7.2f mmHg  Q %8.2f ml/s  CFL %.3f  %.1f s, %.0f s left\n",
              st.step, st.t, st.P_lv / IBV_MMHG, st.P_ao / IBV_MMHG, st.Q, st.cfl, el,
              el / (double)(n + 1) * (double)(steps - n - 1));
    }
  }
  fclose(bc);
  if (rc) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    if (rc == IBV_EBLOWUP) fprintf(stderr, "ibvalve fsi: the last good state is in %s\n", state_path);
    status = rc == IBV_EBLOWUP ? 6 : 1;
  } else if (!quiet) {
    fprintf(stderr, "ibvalve fsi: done in %.1f s; wrote %s and %s\n", ibv_wall() - t0, bc_path, state_path);
  }
  ibv_fsi_free(f);
  ibv_structure_free(&s);
  return status;
}
