/* cmd_fsi.c -- `ibvalve fsi`: run the valve (or an empty channel) in fluid.
 *
 * Reads the scene's fsi group (scene.h) and the /structure of a design file,
 * runs fsi.h's loop and writes
 *   <output>_bc.dat    one line per step: t (s), P_ao, Q (ml/s), P_wk, P_lv (mmHg),
 *                      the columns of the authors' bc_data files; P_ao, Q, P_wk
 *                      at the row's t = t^{n+1}, P_lv the one that drove the step,
 *                      P_lv(t^n) (model.md §S5);
 *   <output>_state.h5  the marker positions and circulation state, rewritten
 *                      every output_interval (temporary name, then renamed);
 *   <output>_checkpoint.h5  everything the next step reads (cardio/checkpoint.h),
 *                      every checkpoint_interval, at the end, and on SIGINT or
 *                      SIGTERM (the step in progress is finished first, then the
 *                      checkpoint written, and the program exits with status 75);
 *   <output>_run.txt   how the files were made (runlog.h).
 * `ibvalve fsi --restart <output>_checkpoint.h5` continues a run bit for bit
 * (same _bc.dat rows, positions and fields as an uninterrupted run): it takes
 * the scene from the checkpoint, refuses (status 2, nothing written) a
 * checkpoint whose grid, dt, kernel, load or structure differs from what the
 * command line asks for, imports the checkpoint's FFTW wisdom before planning,
 * and keeps the first `step` rows of _bc.dat before appending.
 * A run that stops being finite or stable (IBV_EBLOWUP) stops in that step,
 * names the step, time, velocity and marker, leaves the last good
 * <output>_state.h5 and the last checkpoint in place and exits with status 6. */
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "args.h"
#include "cardio/checkpoint.h"
#include "cardio/frames.h"
#include "cardio/fsi.h"
#include "cardio/scene.h"
#include "commands.h"
#include "ib/spread.h"
#include "ib/structure.h"
#include "runlog.h"

/* Exit status of a run stopped by SIGINT or SIGTERM after writing its checkpoint
 * (EX_TEMPFAIL of sysexits.h: try again, i.e. --restart). */
#define FSI_EXIT_STOPPED 75
#define FSI_CYCLE        0.8 /* s, the beat length of the summaries (the paper's 75 per minute) */

/* The one piece of mutable global state of the program: set by the signal handler. */
static volatile sig_atomic_t stop_signal = 0;
static void on_signal(int sig) { stop_signal = sig; }

/* Memory of a run per fluid cell: 117 MB for the empty 64x64x128 channel,
 * 159 MB with the N = 48 valve (measured max RSS), rounded up. */
#define FSI_BYTES_PER_CELL 250

static void usage_fsi(FILE *out) {
  fprintf(out,
          "usage: ibvalve fsi [SCENE] [options]\n"
          "       ibvalve fsi --restart PREFIX_checkpoint.h5 [--t-end T] [options]\n"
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
          "  --nx N             cells across x and y (the box has N x N x 2N; about 250 bytes a\n"
          "                     cell: nx = 96 needs ~0.5 GB, 384 ~28 GB; a grid larger than\n"
          "                     the machine's memory is refused)\n"
          "  --dt DT            time step, s\n"
          "  --t-end T          end time, s (>= 0)\n"
          "  --load NAME        normal, hypotensive, hypertensive\n"
          "  --kernel NAME      IB_3, IB_4, IB_5, IB_6, BSPLINE_3 ... BSPLINE_6\n"
          "  --threads N        OpenMP threads, the most (a run with a structure tries 1 and N and\n"
          "                     uses the faster; the empty channel runs on N)\n"
          "  --out PREFIX       output prefix (default fsi): PREFIX_bc.dat, PREFIX_state.h5,\n"
          "                     PREFIX_checkpoint.h5, PREFIX_run.txt\n"
          "  --output-interval T  seconds between snapshots (default 0.01)\n"
          "  --frame-interval T   write a frame every T s (default: none): PREFIX_frames.h5 and\n"
          "                     PREFIX.xdmf (ParaView, VisIt): leaflet mesh, slices x = 0 and z = 0\n"
          "  --field-interval T   also the whole 3-D velocity and pressure every T s (at least the\n"
          "                     frame interval, rounded to whole frames; default: none)\n"
          "  --frame-scaffold   also the partition and scaffold vertices as points in each frame\n"
          "  --checkpoint-interval T  simulated seconds between checkpoints (default 0.01)\n"
          "  --restart FILE     continue the run of checkpoint FILE (no SCENE): its scene, with\n"
          "                     --t-end, --threads, --out and the intervals changeable; --nx,\n"
          "                     --dt, --kernel, --load, --structure must match the checkpoint\n"
          "  --fftw-wisdom FILE read FFTW plans from FILE before planning and store them there\n"
          "                     (two runs with one wisdom file plan, and so compute, alike;\n"
          "                     ignored with --restart, which plans with the checkpoint's)\n"
          "  --interp SUMS      fused (default where the CPU has AVX2 and FMA): the interpolation\n"
          "                     sums over y, z, then x in fused multiply-adds (its time 0.72-0.83\n"
          "                     of the exact sums' in make bench); exact: the one-shot sums,\n"
          "                     bit for bit (the runs before this option). The two agree to\n"
          "                     round-off (make bench shows both and their difference). A\n"
          "                     3-point kernel (IB_3, BSPLINE_3) always gets the exact sums;\n"
          "                     the run record's interp line says which sums ran; a restart\n"
          "                     keeps its checkpoint's sums unless --interp is given\n"
          "  -q, --quiet        no progress lines\n"
          "  -h, --help         this text\n"
          "\n");
  fprintf(out,
          "FFTW's plans are measured once and kept (wisdom) in $IBV_FFTW_WISDOM, by default\n"
          "$XDG_CACHE_HOME/ibvalve/fftw.wisdom or ~/.cache/ibvalve/fftw.wisdom; IBV_FFTW_WISDOM=\"\"\n"
          "keeps none. OMP_WAIT_POLICY is PASSIVE unless set (threads sleep, not spin, when idle).\n"
          "\n"
          "Progress: a line per percent (step, t, P_lv, P_ao, Q, CFL, steps per second, time left)\n"
          "and at the end of each 0.8 s beat its summary (the columns of `ibvalve analyze`).\n"
          "\n"
          "Checkpoint PREFIX_checkpoint.h5 (HDF5, layout in src/cardio/checkpoint.h): /run (the\n"
          "scene), /identity (structure hash, markers, grid, dt, kernel), /state (step, t,\n"
          "pressures, flux, Windkessel, fluid time, AB2 step), /fluid/{u,v,w,p,N_u,N_v,N_w}\n"
          "(velocity, pressure, convection history), /ib/X and /ib/order (markers and their cell\n"
          "order), /fftw_wisdom. Written as\n"
          "PREFIX_checkpoint.h5.tmp and renamed: the previous one stays until the new one is\n"
          "complete. A restart continues PREFIX_bc.dat from the checkpoint's step and is bitwise\n"
          "identical to an uninterrupted run with the same thread count (and the checkpoint's\n"
          "sums: /run interp_fused; a checkpoint written before it existed restarts fused).\n"
          "\n"
          "Exit status: 0 done, 1 run-time failure, 2 bad input or a checkpoint that does not\n"
          "match (nothing written), 6 the run blew up (the last good state is kept in\n"
          "PREFIX_state.h5, the last checkpoint in PREFIX_checkpoint.h5), 75 stopped by SIGINT\n"
          "or SIGTERM after finishing the step and writing PREFIX_checkpoint.h5 (continue with\n"
          "--restart).\n");
}

/* A copy of PREFIX_run.txt's description of this segment. */
static void describe(char *buf, size_t n, const ibv_scene *sc, const ibv_structure *s, int have_structure,
                     const char *restart, const ibv_checkpoint *ck, long steps, const char *sums) {
  const ibv_fsi_params *p = &sc->fsi;
  double h = 2 * p->half_width / p->nx;
  char hash[64] = "";
  if (have_structure) snprintf(hash, sizeof hash, " (hash %016" PRIx64 ", %zu markers)", ibv_structure_hash(s), s->n);
  int k = snprintf(buf, n,
                   "grid:      %dx%dx%d cells, h = %.6g cm, box [%g, %g]^2 x [%g, %g] cm\n"
                   "dt:        %.10g s, t_end %.10g s, %ld steps in all\n"
                   "kernel:    %s\nload:      %s\nstructure: %s%s\nthreads:   %d\ninterp:    %s\n",
                   p->nx, p->nx, 2 * p->nx, h, -p->half_width, p->half_width, p->z_lo, p->z_lo + 4 * p->half_width,
                   p->dt, sc->fsi_t_end, steps, p->kernel, sc->fsi_load,
                   have_structure ? sc->fsi_structure : "none (empty channel)", hash, p->threads, sums);
  if (k > 0 && (size_t)k < n) {
    if (restart)
      snprintf(buf + k, n - (size_t)k, "from:      %s, step %ld, t = %.8f s\n", restart, ck->st.step, ck->st.t);
    else
      snprintf(buf + k, n - (size_t)k, "from:      rest at t = 0 (a new run)\n");
  }
}

static const char *load_name(ibv_load l) {
  return l == IBV_LOAD_HYPO ? "hypotensive" : l == IBV_LOAD_HYPER ? "hypertensive" : "normal";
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

/* The trace a restart continues: the checkpointed run's (PREFIX_bc.dat of its --out), else
 * the one beside the checkpoint file (the run folder moved), else the new --out's (a run
 * continued under another prefix, its trace copied there). */
static void restart_trace(const char *old_prefix, const char *ckpt, const char *new_bc, char *path, size_t len) {
  snprintf(path, len, "%s_bc.dat", old_prefix);
  if (!access(path, R_OK)) return;
  const char *suffix = "_checkpoint.h5";
  const size_t nc = strlen(ckpt), ns = strlen(suffix);
  if (nc > ns && !strcmp(ckpt + nc - ns, suffix) &&
      snprintf(path, len, "%.*s_bc.dat", (int)(nc - ns), ckpt) < (int)len && !access(path, R_OK))
    return;
  snprintf(path, len, "%s", new_bc);
}

int cmd_fsi(int argc, char **argv) {
  const char *scene_path = NULL;
  const char *opt_structure = NULL, *opt_out = NULL, *opt_load = NULL, *opt_kernel = NULL;
  const char *opt_restart = NULL, *opt_wisdom = NULL;
  int opt_nx = 0, opt_threads = 0, have_nx = 0, have_threads = 0, have_dt = 0, have_t_end = 0, have_interval = 0,
      have_ckpt_interval = 0;
  double opt_dt = 0, opt_t_end = 0, opt_interval = 0, opt_ckpt_interval = 0;
  int quiet = 0, fused = 1, have_interp = 0;
  ibv_frames_params frp; /* frames.h: off unless --frame-interval or --field-interval */
  ibv_frames_params_default(&frp);
  frp.frame_interval = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *val = i + 1 < argc ? argv[i + 1] : NULL;
    int takes = !strcmp(a, "--structure") || !strcmp(a, "--nx") || !strcmp(a, "--dt") || !strcmp(a, "--t-end") ||
                !strcmp(a, "--load") || !strcmp(a, "--kernel") || !strcmp(a, "--threads") || !strcmp(a, "--out") ||
                !strcmp(a, "--output-interval") || !strcmp(a, "--frame-interval") || !strcmp(a, "--field-interval") ||
                !strcmp(a, "--checkpoint-interval") || !strcmp(a, "--restart") || !strcmp(a, "--fftw-wisdom") ||
                !strcmp(a, "--interp");
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage_fsi(stdout);
      return 0;
    }
    if (!strcmp(a, "--frame-scaffold")) {
      frp.scaffold = 1;
      continue;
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
    else if (!strcmp(a, "--interp")) {
      if (strcmp(val, "fused") && strcmp(val, "exact")) {
        fprintf(stderr, "ibvalve fsi: command line: --interp '%s': expected fused or exact\n", val);
        return 2;
      }
      fused = !strcmp(val, "fused");
      have_interp = 1;
    }
    else if (!strcmp(a, "--nx")) {
      if (arg_int("fsi", a, val, &opt_nx)) return 2;
      have_nx = 1;
    } else if (!strcmp(a, "--threads")) {
      if (arg_int("fsi", a, val, &opt_threads)) return 2;
      have_threads = 1;
    } else if (!strcmp(a, "--dt")) {
      if (arg_number("fsi", a, val, &opt_dt)) return 2;
      have_dt = 1;
    } else if (!strcmp(a, "--t-end")) {
      if (arg_number("fsi", a, val, &opt_t_end)) return 2;
      have_t_end = 1;
    } else if (!strcmp(a, "--output-interval")) {
      if (arg_number("fsi", a, val, &opt_interval)) return 2;
      have_interval = 1;
    } else if (!strcmp(a, "--frame-interval") || !strcmp(a, "--field-interval")) {
      double v;
      if (arg_number("fsi", a, val, &v)) return 2;
      if (!(v > 0)) {
        fprintf(stderr, "ibvalve fsi: command line: %s '%s': expected a time > 0 (s)\n", a, val);
        return 2;
      }
      *(!strcmp(a, "--frame-interval") ? &frp.frame_interval : &frp.field_interval) = v;
    } else if (!strcmp(a, "--checkpoint-interval")) {
      if (arg_number("fsi", a, val, &opt_ckpt_interval)) return 2;
      have_ckpt_interval = 1;
    } else if (!strcmp(a, "--restart")) {
      opt_restart = val;
    } else if (!strcmp(a, "--fftw-wisdom")) {
      opt_wisdom = val;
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
  int rc;
  /* ---- checkpoint and restart: the scene of a restart is the checkpoint's ---- */
  ibv_checkpoint ck;
  memset(&ck, 0, sizeof ck);
  if (opt_restart) {
    if (scene_path) {
      fprintf(stderr, "ibvalve fsi: command line: --restart takes the scene from the checkpoint; no SCENE ('%s')\n",
              scene_path);
      return 2;
    }
    if (ibv_checkpoint_read(opt_restart, &ck, &err)) {
      fprintf(stderr, "ibvalve fsi: --restart: %s\n", err.msg);
      return 2;
    }
  }
  rc = scene_path ? ibv_scene_read_file(&sc, scene_path, &err)
                  : ibv_scene_read_string(&sc, "version = 1;\n", "<command line>", &err);
  if (rc) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    return 2;
  }
  ibv_fsi_params *p = &sc.fsi;
  if (opt_restart) {
    *p = ck.p;
    snprintf(sc.fsi_load, sizeof sc.fsi_load, "%s", load_name(ck.p.load));
    snprintf(sc.fsi_structure, sizeof sc.fsi_structure, "%s", ck.run.structure);
    snprintf(sc.fsi_output, sizeof sc.fsi_output, "%s", ck.run.output);
    sc.fsi_t_end = ck.run.t_end;
    sc.fsi_output_interval = ck.run.output_interval;
    sc.fsi_checkpoint_interval = ck.run.checkpoint_interval;
  }
  /* ---- end of the restart's scene ---- */
  if (opt_structure) snprintf(sc.fsi_structure, sizeof sc.fsi_structure, "%s", opt_structure);
  if (opt_out) snprintf(sc.fsi_output, sizeof sc.fsi_output, "%s", opt_out);
  if (opt_kernel) snprintf(p->kernel, sizeof p->kernel, "%s", opt_kernel);
  if (opt_load) {
    if (ibv_load_from_name(opt_load, &p->load, &err)) {
      fprintf(stderr, "ibvalve fsi: command line: --load: %s\n", err.msg);
      ibv_checkpoint_free(&ck);
      return 2;
    }
    snprintf(sc.fsi_load, sizeof sc.fsi_load, "%s", opt_load);
  }
  if (have_nx) p->nx = opt_nx;
  if (have_threads) p->threads = opt_threads;
  if (have_interp || !opt_restart) p->interp_fused = fused; /* a restart keeps its checkpoint's sums */
  if (have_dt) p->dt = opt_dt;
  if (have_t_end) sc.fsi_t_end = opt_t_end;
  if (have_interval) sc.fsi_output_interval = opt_interval;
  if (have_ckpt_interval) sc.fsi_checkpoint_interval = opt_ckpt_interval;
  p->wisdom_path = opt_restart ? NULL : opt_wisdom; /* a restart plans with the checkpoint's wisdom */
  char wisdom[600];
  if (!opt_restart && !p->wisdom_path) p->wisdom_path = wisdom_cache(wisdom, sizeof wisdom);
  if (ibv_scene_fsi_check(&sc, &err)) {             /* the scene's own values passed when it was read */
    fprintf(stderr, "ibvalve fsi: command line: %s\n", err.msg);
    ibv_checkpoint_free(&ck);
    return 2;
  }
  /* a grid this machine cannot hold is refused here: the allocation would
   * otherwise succeed lazily and the run be killed by the kernel later */
  double need = FSI_BYTES_PER_CELL * 2.0 * (double)p->nx * p->nx * p->nx;
  long pages = sysconf(_SC_PHYS_PAGES), psize = sysconf(_SC_PAGESIZE);
  if (pages > 0 && psize > 0 && need > (double)pages * psize) {
    fprintf(stderr,
            "ibvalve fsi: command line: nx = %d: the %dx%dx%d grid needs about %.1f GB (%d bytes a cell), more than "
            "this machine's %.1f GB\n",
            p->nx, p->nx, p->nx, 2 * p->nx, need / 1e9, FSI_BYTES_PER_CELL, (double)pages * psize / 1e9);
    return 2;
  }
  /* everything that can be checked is checked before anything is written */
  ibv_structure s;
  memset(&s, 0, sizeof s);
  int have_structure = sc.fsi_structure[0] != 0;
  if (have_structure && ibv_structure_read(sc.fsi_structure, &s, &err)) {
    fprintf(stderr, "ibvalve fsi: %s: %s\n", sc.fsi_structure, err.msg);
    ibv_checkpoint_free(&ck);
    return 2;
  }
  long steps = (long)ceil(sc.fsi_t_end / p->dt - 1e-9); /* the run's last step, counted from t = 0 */
  /* ---- checkpoint and restart: refuse a checkpoint that is not this run's ---- */
  if (opt_restart) {
    rc = ibv_checkpoint_check(&ck, p, have_structure ? &s : NULL, &err);
    if (!rc && steps < ck.st.step)
      rc = ibv_fail(&err, IBV_EINPUT, "t_end = %g s ends before the checkpoint's t = %.8g s (step %ld)", sc.fsi_t_end,
                    ck.st.t, ck.st.step);
    if (!rc) rc = ibv_checkpoint_import_wisdom(&ck, &err);
    if (rc) {
      fprintf(stderr, "ibvalve fsi: --restart %s: %s\n", opt_restart, err.msg);
      ibv_checkpoint_free(&ck);
      ibv_structure_free(&s);
      return 2;
    }
  }
  ibv_fsi *f;
  if ((rc = ibv_fsi_create(&f, p, have_structure ? &s : NULL, &err))) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    ibv_checkpoint_free(&ck);
    ibv_structure_free(&s);
    return rc == IBV_EINPUT ? 2 : 1;
  }
  const int simd = ibv_fsi_simd(f);
  const char *sums = simd < 0                ? "none (no structure)"
                     : !p->interp_fused      ? "exact"
                     : simd == IBV_SIMD_FMA  ? "fused (FMA)"
                     : !ibv_kernel_has_fma() ? "exact (no FMA on this CPU)"
                                             : "exact (the kernel is narrower than the fused sums' 4 points)";
  ibv_frames *frames = NULL; /* frames.h: created before the trace is opened */
  char bc_path[600], state_path[600], ckpt_path[600], src_path[600];
  snprintf(bc_path, sizeof bc_path, "%s_bc.dat", sc.fsi_output);
  snprintf(state_path, sizeof state_path, "%s_state.h5", sc.fsi_output);
  snprintf(ckpt_path, sizeof ckpt_path, "%s_checkpoint.h5", sc.fsi_output);
  FILE *bc = NULL;
  if (opt_restart) { /* restore the state first; the trace is continued once the frames are open */
    restart_trace(ck.run.output, opt_restart, bc_path, src_path, sizeof src_path);
    if ((rc = ibv_checkpoint_restore(opt_restart, &ck, f, &err))) {
      fprintf(stderr, "ibvalve fsi: --restart %s: %s\n", opt_restart, err.msg);
      ibv_fsi_free(f);
      ibv_checkpoint_free(&ck);
      ibv_structure_free(&s);
      return rc == IBV_EINPUT ? 2 : 1;
    }
  }
  /* Frames (frames.h), before the trace is touched: a frames setting or a structure file
   * that frames refuse stops the run with the old trace intact. A frames file is never
   * overwritten: a restart starts a new series, PREFIX_rSTEP_frames.h5 and PREFIX_rSTEP.xdmf,
   * from the checkpoint's step. */
  if (frp.frame_interval == 0 && frp.field_interval > 0) frp.frame_interval = frp.field_interval;
  if (frp.frame_interval > 0) {
    char frames_prefix[620];
    if (opt_restart)
      snprintf(frames_prefix, sizeof frames_prefix, "%s_r%06ld", sc.fsi_output, ck.st.step);
    else
      snprintf(frames_prefix, sizeof frames_prefix, "%s", sc.fsi_output);
    frp.design_path = have_structure ? sc.fsi_structure : NULL;
    if ((rc = ibv_frames_create(&frames, frames_prefix, &frp, f, &err))) {
      fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
      ibv_fsi_free(f);
      ibv_checkpoint_free(&ck);
      ibv_structure_free(&s);
      return rc == IBV_EINPUT ? 2 : 1;
    }
  }
  if (opt_restart) { /* continue the trace from the checkpoint's row */
    if ((rc = runlog_bc_continue(src_path, bc_path, ck.st.step, ck.st.t, &err))) {
      fprintf(stderr, "ibvalve fsi: --restart %s: %s\n", opt_restart, err.msg);
      ibv_frames_free(frames);
      ibv_fsi_free(f);
      ibv_checkpoint_free(&ck);
      ibv_structure_free(&s);
      return rc == IBV_EINPUT ? 2 : 1;
    }
    bc = fopen(bc_path, "a");
  } else if ((bc = fopen(bc_path, "w")))
    fprintf(bc, "# ibvalve fsi: t_s P_ao_mmHg Q_ml_s P_wk_mmHg P_lv_mmHg  (grid %dx%dx%d, dt %g, %s, %zu markers)\n",
            p->nx, p->nx, 2 * p->nx, p->dt, sc.fsi_structure[0] ? sc.fsi_structure : "no structure", s.n);
  if (!bc) {
    fprintf(stderr, "ibvalve fsi: %s: %s\n", bc_path, strerror(errno));
    ibv_frames_free(frames);
    ibv_fsi_free(f);
    ibv_checkpoint_free(&ck);
    ibv_structure_free(&s);
    return 1;
  }
  long per_output = (long)fmax(1, floor(sc.fsi_output_interval / p->dt + 0.5));
  long per_ckpt = (long)fmax(1, floor(sc.fsi_checkpoint_interval / p->dt + 0.5));
  long per_report = steps / 100 > 0 ? steps / 100 : 1;
  ibv_checkpoint_run run;
  memset(&run, 0, sizeof run);
  snprintf(run.structure, sizeof run.structure, "%s", sc.fsi_structure);
  snprintf(run.output, sizeof run.output, "%s", sc.fsi_output);
  snprintf(run.program, sizeof run.program, "%s", runlog_version());
  run.t_end = sc.fsi_t_end;
  run.output_interval = sc.fsi_output_interval;
  run.checkpoint_interval = sc.fsi_checkpoint_interval;
  ibv_fsi_state st;
  ibv_fsi_state_get(f, &st);
  /* ---- long runs: the run record ---- */
  char description[4096], prev_record[620];
  describe(description, sizeof description, &sc, &s, have_structure, opt_restart, &ck, steps, sums);
  snprintf(prev_record, sizeof prev_record, "%s_run.txt", opt_restart ? ck.run.output : sc.fsi_output);
  runlog log;
  rc = runlog_begin(&log, sc.fsi_output, opt_restart ? prev_record : NULL, argc, argv, description, st.step, &err);
  if (!quiet)
    fprintf(stderr, "ibvalve fsi: %s steps %ld..%ld of %g s on %dx%dx%d, %s, %zu markers\n",
            opt_restart ? "restart:" : "", st.step + 1, steps, p->dt, p->nx, p->nx, 2 * p->nx,
            sc.fsi_structure[0] ? sc.fsi_structure : "empty channel", s.n);
  struct sigaction sa, old_int, old_term;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART | SA_RESETHAND; /* a second signal ends the program at once */
  stop_signal = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  int status = 0;
  if (!rc) rc = ibv_fsi_write_snapshot(f, state_path, &err);
  if (!rc && frames) rc = ibv_frames_write(frames, f, &err);
  while (!rc && st.step < steps) {
    double t_prev = st.t;
    rc = ibv_fsi_step(f, &err);
    if (rc) break;
    ibv_fsi_state_get(f, &st);
    fprintf(bc, "%.8f %.6f %.6f %.6f %.6f\n", st.t, st.P_ao / IBV_MMHG, st.Q, st.P_wk / IBV_MMHG, st.P_lv / IBV_MMHG);
    if (frames && (rc = ibv_frames_write(frames, f, &err))) break;
    if (st.step % per_output == 0 || st.step == steps) {
      fflush(bc);
      rc = ibv_fsi_write_snapshot(f, state_path, &err);
    }
    /* checkpoint: every checkpoint_interval, at the end, after a signal; the trace first */
    if (!rc && (st.step % per_ckpt == 0 || st.step == steps || stop_signal)) {
      if (fflush(bc) || fsync(fileno(bc))) rc = ibv_fail(&err, IBV_EIO, "%s: %s", bc_path, strerror(errno));
      if (!rc) rc = ibv_checkpoint_write(ckpt_path, f, &run, &err);
    }
    if (!quiet && (st.step % per_report == 0 || st.step == steps)) runlog_progress(stderr, &log, &st, steps);
    int beat = (int)floor(t_prev / FSI_CYCLE);
    if (!quiet && floor(st.t / FSI_CYCLE) > beat) {
      fflush(bc);
      runlog_beat_summary(stderr, bc_path, beat, FSI_CYCLE);
    }
    if (!rc && stop_signal) break;
  }
  sigaction(SIGINT, &old_int, NULL);
  sigaction(SIGTERM, &old_term, NULL);
  if (fclose(bc) && !rc) rc = ibv_fail(&err, IBV_EIO, "%s: %s", bc_path, strerror(errno));
  const char *how = "done";
  char how_buf[128];
  if (rc) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    if (rc == IBV_EBLOWUP) {
      fprintf(stderr, "ibvalve fsi: the last good state is in %s; the last checkpoint in %s\n", state_path, ckpt_path);
      how = "blew up";
    } else
      how = "failed";
    status = rc == IBV_EBLOWUP ? 6 : 1;
  } else if (stop_signal) {
    snprintf(how_buf, sizeof how_buf, "stopped by %s, checkpoint written",
             stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
    how = how_buf;
    fprintf(stderr, "ibvalve fsi: %s at step %ld, t = %.8f s; continue with ibvalve fsi --restart %s\n", how, st.step,
            st.t, ckpt_path);
    status = FSI_EXIT_STOPPED;
  } else if (!quiet) {
    fprintf(stderr, "ibvalve fsi: done in %.1f s; wrote %s, %s and %s\n", ibv_wall() - log.wall0, bc_path, state_path,
            ckpt_path);
  }
  ibv_frames_free(frames);
  if (log.segment && runlog_end(&log, how, st.step, &err)) {
    fprintf(stderr, "ibvalve fsi: %s\n", err.msg);
    if (!status) status = 1;
  }
  runlog_free(&log);
  ibv_fsi_free(f);
  ibv_checkpoint_free(&ck);
  ibv_structure_free(&s);
  return status;
}
