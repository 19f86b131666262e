/* bench_fsi.c -- the whole `ibvalve fsi` step with the paper's structures (make bench).
 *
 * What is measured. A real run from t = 0 of fsi.h's loop, as `ibvalve fsi` takes it: the
 * design pipeline's valve (ibv_valve_design, written and read back as `ibvalve design`
 * writes it) in the paper's box, normal load, IB_5, the straightener and the flux meter on,
 * FFTW_MEASURE plans with the wisdom cache build/fftw.wisdom. The first `warm` = 20 steps
 * (the two-pass start, the first touch of every array) are not timed; the next `steps` =
 * 200 are, as wall seconds per step and as CPU seconds per step (the machine is shared: CPU
 * time shows what the process spends, wall time what it gets). The phase clocks of the
 * IB step and of the fluid (ibv_fsi_get_times) split the step into
 *   interpolation at X^n, forces, kernel weights at X^{n+1/2}, spreading, the fluid solve by
 *   part (convection, viscous: right-hand sides + state force + 3 Helmholtz solves,
 *   projection), the guard (folded into (u^n + u^{n+1})/2), interpolation at X^{n+1/2},
 *   and the rest of the step (the flux meter, the Windkessel); output is one snapshot
 *   write (ibv_fsi_write_snapshot) divided by the steps between snapshots (0.01 s).
 *
 * Reference. Each step time is a ratio to the "FFT set" measured in the same process just
 * before and just after the run (the better of the two, best of 3 blocks): the 8
 * three-dimensional transforms (forward and backward for u, v, w and p), as FFTW's own
 * threaded 3-D plans do them on the same grid with the same thread count
 * (ibv_fastsolve_opts.reference). Targets: the whole step <= 4x at the coarse
 * grid and <= 2.5x at the fine one; the fluid part <= 1.3x; the IB part <= the fluid part;
 * peak resident memory <= 300 MiB coarse and <= 2 GiB fine (each run is its own child
 * process, so the peak is that run's alone; the design is made in another one).
 *
 * Cases. 24 x 24 x 48 with the N = 96 valve and 48 x 48 x 96 with N = 192 (dt 2.4e-5, the
 * paper's coarse step: 33,334 steps a beat of 0.8 s), each on 2 threads and on 1 (the
 * 2-thread / 1-thread speed-up); a 128 x 128 x 1 periodic slab with a closed membrane curve
 * (2-D), both thread counts. BENCH=full adds 96 x 96 x 192 with N = 384 (dt 5e-6: 160,000
 * steps a beat), both thread counts; it takes tens of minutes on the shared machine.
 * IBV_BENCH_STEPS=n times n steps instead of 200 (a quick look; the row names say n).
 *
 * The interpolation's sums. The runs take them as `ibvalve fsi` does by default: fused
 * (spread.h's IBV_SIMD_FMA) where the CPU has AVX2 and FMA. At the paper's grids a third
 * child repeats the 2-thread run with the exact sums (`--interp exact`,
 * ibv_fsi_params.interp_fused = 0): the before/after pair of one make bench (the step and the interpolation, fused
 * against exact), and what the order changes after the 220 steps: the largest marker
 * displacement |X - X'| / h and the relative differences in Q and P_ao (round-off, grown by
 * the flow; not bitwise). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cardio/fsi.h"
#include "fluid/fastsolve.h"
#include "harness.h"
#include "ib/ibstep.h"
#include "ib/shapes.h"
#include "ib/spread.h"
#include "valve/h5io.h"
#include "valve/valve.h"

static const char *WISDOM = "build/fftw.wisdom";

static double cpu_now(void) {
  struct rusage r;
  getrusage(RUSAGE_SELF, &r);
  return (double)r.ru_utime.tv_sec + 1e-6 * (double)r.ru_utime.tv_usec + (double)r.ru_stime.tv_sec +
         1e-6 * (double)r.ru_stime.tv_usec;
}

/* What a child sends back. */
typedef struct {
  int ok;
  double wall, cpu, fft, output; /* s per step; fft: the 8-transform set */
  double ph[11];                 /* s per step, see names below */
  double peak_mib, markers;
  double threaded; /* fraction of the timed steps the thread policy ran on more than one thread */
  double dX, dQ, dP; /* exact run against the fused one: max |X - X'| / h, |Q - Q'| / |Q|, |P_ao - P_ao'| / P_ao */
} result;
enum { NPH = 11 };
static const char *ph_name[NPH] = {"interp_Xn",  "forces",     "weights_Xh", "spread",     "convection", "viscous",
                                   "projection", "guard_uavg", "interp_Xh",  "meter_rest", "output"};

/* The 8 transforms on the grid of fl's size, best of 3 blocks of `reps`. */
static double fft_set(const ibv_grid *g, int threads, int reps) {
  ibv_fastsolve_opts o;
  ibv_fastsolve_opts_default(&o);
  o.threads = threads;
  o.wisdom_path = WISDOM;
  o.reference = 1;
  ibv_fastsolve *fs[4];
  ibv_err e;
  for (int c = 0; c < 4; c++)
    if (ibv_fastsolve_create(&fs[c], g, c, &o, &e)) return fprintf(stderr, "bench_fsi: %s\n", e.msg), NAN;
  for (int c = 0; c < 4; c++) ibv_fastsolve_transforms_only(fs[c]);
  double best = 1e300;
  for (int r = 0; r < 3; r++) {
    double t0 = vh_now();
    for (int s = 0; s < reps; s++)
      for (int c = 0; c < 4; c++) ibv_fastsolve_transforms_only(fs[c]);
    best = fmin(best, (vh_now() - t0) / reps);
  }
  for (int c = 0; c < 4; c++) ibv_fastsolve_free(fs[c]);
  return best;
}

/* The child of one valve case: run and fill r. */
/* The end of the fused run (positions, Q, P_ao) for the exact run to compare with. */
static int end_write(const char *file, const ibv_fsi *f, size_t n) {
  FILE *o = fopen(file, "wb");
  if (!o) return 1;
  ibv_fsi_state st;
  ibv_fsi_state_get(f, &st);
  int bad = fwrite(&st, sizeof st, 1, o) != 1 || fwrite(ibv_fsi_positions(f), 3 * sizeof(double), n, o) != n;
  return fclose(o) || bad;
}

static int end_compare(const char *file, const ibv_fsi *f, size_t n, double h, result *r) {
  FILE *in = fopen(file, "rb");
  if (!in) return 1;
  ibv_fsi_state a, b;
  double *X = malloc(3 * n * sizeof *X);
  int bad = !X || fread(&a, sizeof a, 1, in) != 1 || fread(X, 3 * sizeof(double), n, in) != n;
  fclose(in);
  if (!bad) {
    ibv_fsi_state_get(f, &b);
    const double *Y = ibv_fsi_positions(f);
    r->dX = 0;
    for (size_t q = 0; q < 3 * n; q++) r->dX = fmax(r->dX, fabs(X[q] - Y[q]) / h);
    r->dQ = fabs(a.Q - b.Q) / fmax(fabs(a.Q), 1e-30);
    r->dP = fabs(a.P_ao - b.P_ao) / fabs(a.P_ao);
  }
  free(X);
  return bad;
}

/* fused: ibv_fsi_params.interp_fused (1 as `ibvalve fsi`, 0 the exact sums). end_mode 1: the
 * end written to `end`; 2: compared with it. */
static void valve_child(const char *path, int nx, double dt, int threads, int warm, int steps, int fused,
                        const char *end, int end_mode, result *r) {
  ibv_structure s;
  ibv_err e;
  memset(r, 0, sizeof *r);
  if (ibv_structure_read(path, &s, &e)) {
    fprintf(stderr, "bench_fsi: %s: %s\n", path, e.msg);
    return;
  }
  ibv_fsi_params p;
  ibv_fsi_params_default(&p);
  p.nx = nx;
  p.dt = dt;
  p.threads = threads;
  p.wisdom_path = WISDOM;
  p.interp_fused = fused;
  ibv_fsi *f;
  if (ibv_fsi_create(&f, &p, &s, &e)) {
    fprintf(stderr, "bench_fsi: %s\n", e.msg);
    return;
  }
  ibv_grid g;
  int n[3] = {nx, nx, 2 * nx}, per[3] = {0, 0, 1};
  double lo[3] = {-p.half_width, -p.half_width, p.z_lo};
  ibv_grid_init(&g, n, 2 * p.half_width / nx, lo, per, NULL);
  int reps = nx <= 48 ? 10 : 3;
  double fft0 = fft_set(&g, threads, reps);
  ibv_ib_times a0, a1;
  ibv_fluid_times b0, b1;
  double t0 = 0, c0 = 0;
  for (int q = 0; q < warm + steps; q++) {
    if (q == warm) {
      ibv_fsi_get_times(f, &a0, &b0);
      t0 = vh_now();
      c0 = cpu_now();
    }
    if (ibv_fsi_step(f, &e)) {
      fprintf(stderr, "bench_fsi: step %d: %s\n", q, e.msg);
      ibv_fsi_free(f);
      return;
    }
  }
  r->wall = (vh_now() - t0) / steps;
  r->cpu = (cpu_now() - c0) / steps;
  ibv_fsi_get_times(f, &a1, &b1);
  char snap[1200];
  const char *dir = getenv("IBV_RESULTS");
  snprintf(snap, sizeof snap, "%s/bench-fsi-snapshot-%d.h5", dir && *dir ? dir : "verify/results", (int)getpid());
  double ts = vh_now();
  int wrc = ibv_fsi_write_snapshot(f, snap, &e);
  ts = vh_now() - ts;
  remove(snap);
  if (wrc) fprintf(stderr, "bench_fsi: %s\n", e.msg);
  double per_output = floor(0.01 / dt + 0.5);
  r->output = ts / per_output;
  double fft1 = fft_set(&g, threads, reps);
  r->fft = fmin(fft0, fft1);
  double *ph = r->ph, sn = steps;
  ph[0] = (a1.interp_n - a0.interp_n) / sn;
  ph[1] = (a1.forces - a0.forces) / sn;
  ph[2] = (a1.weights - a0.weights) / sn;
  ph[3] = (a1.spread - a0.spread) / sn;
  ph[4] = (b1.convection - b0.convection) / sn;
  ph[5] = (b1.viscous - b0.viscous) / sn;
  ph[6] = (b1.projection - b0.projection) / sn;
  ph[7] = (a1.guard - a0.guard) / sn;
  ph[8] = (a1.interp_h - a0.interp_h) / sn;
  double sum = 0;
  for (int q = 0; q < 9; q++) sum += ph[q];
  ph[9] = r->wall - sum;
  ph[10] = r->output;
  r->markers = (double)s.n;
  r->threaded = (double)(a1.threaded_steps - a0.threaded_steps) / sn;
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  r->peak_mib = ru.ru_maxrss / 1024.0;
  r->ok = !end_mode || (end_mode == 1 ? !end_write(end, f, s.n) : !end_compare(end, f, s.n, g.h, r));
  if (!r->ok) fprintf(stderr, "bench_fsi: %s: cannot %s\n", end, end_mode == 1 ? "write" : "read");
  ibv_fsi_free(f);
  ibv_structure_free(&s);
}

/* The 2-D slab: a 128 x 128 x 1 periodic box of side 1 cm, a stretched circular membrane
 * (R = 0.25 cm, 804 markers ~ h/2 apart, tension 10 dyn/cm, an ellipse a/b = 1.2 so it
 * moves), dt 1e-4 s; timed like the valve runs (fluid + IB step). */
static void slab_child(int threads, int warm, int steps, result *r) {
  memset(r, 0, sizeof *r);
  ibv_grid g;
  ibv_err e;
  int n[3] = {128, 128, 1}, per[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0}, h = 1.0 / 128;
  if (ibv_grid_init(&g, n, h, lo, per, &e)) return;
  ibv_fluid_params fp;
  ibv_fluid_params_default(&fp);
  fp.threads = threads;
  fp.wisdom_path = WISDOM;
  ibv_fluid *fl;
  if (ibv_fluid_create(&fl, &g, &fp, &e)) {
    fprintf(stderr, "bench_fsi: %s\n", e.msg);
    return;
  }
  ibv_curve_params cp = {{0.5, 0.5, 0.5 * h}, 0.3, 0.25, 804, h, 10.0, 0, 1};
  ibv_structure s;
  ibv_kernel k;
  ibv_ib *ib;
  if (ibv_shape_curve(&s, &cp, &e) || ibv_kernel_from_name("IB_5", &k, &e) || ibv_ib_create(&ib, fl, &s, &k, &e)) {
    fprintf(stderr, "bench_fsi: %s\n", e.msg);
    return;
  }
  double t0 = 0, c0 = 0;
  for (int q = 0; q < warm + steps; q++) {
    if (q == warm) t0 = vh_now(), c0 = cpu_now();
    if (ibv_ib_step(ib, 1e-4, NULL, &e)) {
      fprintf(stderr, "bench_fsi: %s\n", e.msg);
      return;
    }
  }
  r->wall = (vh_now() - t0) / steps;
  r->cpu = (cpu_now() - c0) / steps;
  r->fft = fft_set(&g, threads, 50);
  r->markers = (double)s.n;
  r->ok = 1;
  ibv_ib_free(ib);
  ibv_fluid_free(fl);
  ibv_structure_free(&s);
}

/* Run fn in a child process; its result comes back through a pipe. */
static int in_child(result *r, const char *path, int nx, double dt, int threads, int warm, int steps, int slab,
                    int fused, const char *end, int end_mode) {
  int fd[2];
  if (pipe(fd)) return 1;
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) return 1;
  if (pid == 0) {
    close(fd[0]);
    result rr;
    if (slab)
      slab_child(threads, warm, steps, &rr);
    else
      valve_child(path, nx, dt, threads, warm, steps, fused, end, end_mode, &rr);
    ssize_t w = write(fd[1], &rr, sizeof rr);
    _exit(w == (ssize_t)sizeof rr && rr.ok ? 0 : 1);
  }
  close(fd[1]);
  ssize_t got = read(fd[0], r, sizeof *r);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return !(got == (ssize_t)sizeof *r && WIFEXITED(status) && WEXITSTATUS(status) == 0 && r->ok);
}

/* Design the valve of N columns into the results folder (in a child: its memory is not
 * the run's). */
static int design(int N, char *path, size_t len) {
  const char *dir = getenv("IBV_RESULTS");
  snprintf(path, len, "%s/bench-fsi-valve-N%d.h5", dir && *dir ? dir : "verify/results", N);
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) return 1;
  if (pid == 0) {
    ibv_valve_params vp;
    ibv_valve_params_default(&vp);
    vp.loaded.N = N;
    ibv_valve v;
    ibv_err e;
    if (ibv_valve_design(&v, &vp, &e) || ibv_h5_write_valve(path, &v, &e)) {
      fprintf(stderr, "bench_fsi: design N = %d: %s\n", N, e.msg);
      _exit(1);
    }
    ibv_valve_free(&v);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

static int valve_case(int N, int nx, double dt, double beat_steps, double mem_target_mib, int warm, int steps) {
  char path[1100], name[200];
  double t0 = vh_now();
  if (design(N, path, sizeof path)) return 1;
  printf("  valve N = %d designed in %.1f s\n", N, vh_now() - t0);
  result r[3]; /* [threads], `ibvalve fsi`'s sums; r[0]: the exact sums, 2 threads */
  char end[1200];
  const char *dir = getenv("IBV_RESULTS");
  snprintf(end, sizeof end, "%s/bench-fsi-end-%d.bin", dir && *dir ? dir : "verify/results", (int)getpid());
  const int fma = ibv_kernel_has_fma(), pair = nx >= 48 && fma; /* the pair at the paper's grids */
  for (int th = 2; th >= (pair ? 0 : 1); th--) {
    t0 = vh_now();
    const int end_mode = !pair || th == 1 ? 0 : th == 2 ? 1 : 2;
    if (in_child(&r[th], path, nx, dt, th ? th : 2, warm, steps, 0, th != 0, end, end_mode)) {
      remove(path);
      remove(end);
      return fprintf(stderr, "bench_fsi: the N = %d run on %d thread(s)%s failed\n", N, th ? th : 2,
                     th ? "" : " (exact sums)"),
             1;
    }
    printf("  %dx%dx%d, N = %d valve (%.0f markers), %d thread(s)%s: %d+%d steps in %.1f s\n", nx, nx, 2 * nx, N,
           r[th].markers, th ? th : 2, th ? (fma ? ", fused sums" : ", exact sums") : ", exact sums", warm, steps,
           vh_now() - t0);
  }
  remove(path);
  remove(end);
  const char *g = nx == 24 ? "24" : nx == 48 ? "coarse48" : "fine96";
  for (int th = 2; th >= 1; th--) {
    const result *q = &r[th];
    double fluid = q->ph[4] + q->ph[5] + q->ph[6];
    double ibp = q->ph[0] + q->ph[1] + q->ph[2] + q->ph[3] + q->ph[7] + q->ph[8];
    snprintf(name, sizeof name, "fsi_step_%s_valve%d_%dthr_%dsteps (ref: FFT set)", g, N, th, steps);
    vh_bench(name, q->wall, "s/step", q->fft);
    snprintf(name, sizeof name, "fsi_step_cpu_%s_valve%d_%dthr (ref: wall)", g, N, th);
    vh_bench(name, q->cpu, "cpu_s/step", q->wall);
    snprintf(name, sizeof name, "fsi_fft_set_%s_%dthr", g, th);
    vh_bench(name, q->fft, "s", 0);
    snprintf(name, sizeof name, "fsi_fluid_part_%s_valve%d_%dthr (ref: FFT set)", g, N, th);
    vh_bench(name, fluid, "s/step", q->fft);
    snprintf(name, sizeof name, "fsi_ib_part_%s_valve%d_%dthr (ref: fluid part)", g, N, th);
    vh_bench(name, ibp, "s/step", fluid);
    if (th == 2)
      for (int k = 0; k < NPH; k++) {
        snprintf(name, sizeof name, "fsi_phase_%s_%s_valve%d_2thr (ref: step)", ph_name[k], g, N);
        vh_bench(name, q->ph[k], "s/step", q->wall);
      }
    snprintf(name, sizeof name, "fsi_threaded_step_fraction_%s_valve%d_%dthr", g, N, th);
    vh_bench(name, q->threaded, "", 0);
    snprintf(name, sizeof name, "fsi_steps_per_s_%s_valve%d_%dthr", g, N, th);
    vh_bench(name, 1.0 / q->wall, "steps/s", 0);
    snprintf(name, sizeof name, "fsi_one_beat_%s_valve%d_%dthr (%.0f steps)", g, N, th, beat_steps);
    vh_bench(name, q->wall * beat_steps / 3600, "h", 0);
    snprintf(name, sizeof name, "fsi_three_beats_%s_valve%d_%dthr", g, N, th);
    vh_bench(name, 3 * q->wall * beat_steps / 3600, "h", 0);
    snprintf(name, sizeof name, "fsi_peak_rss_%s_valve%d_%dthr (ref: target)", g, N, th);
    vh_bench(name, q->peak_mib, "MiB", mem_target_mib);
  }
  if (pair) { /* the 2-thread run with the exact sums: the before of one make bench */
    const result *q = &r[0];
    snprintf(name, sizeof name, "fsi_step_exact_sums_%s_valve%d_2thr (ref: FFT set)", g, N);
    vh_bench(name, q->wall, "s/step", q->fft);
    snprintf(name, sizeof name, "fsi_step_%s_valve%d_2thr, fused (ref: exact sums step)", g, N);
    vh_bench(name, r[2].wall, "s/step", q->wall);
    snprintf(name, sizeof name, "fsi_interp_%s_valve%d_2thr, fused (ref: exact sums interp)", g, N);
    vh_bench(name, r[2].ph[0] + r[2].ph[8], "s/step", q->ph[0] + q->ph[8]);
    snprintf(name, sizeof name, "fsi_ib_part_exact_sums_%s_valve%d_2thr (ref: fluid part)", g, N);
    vh_bench(name, q->ph[0] + q->ph[1] + q->ph[2] + q->ph[3] + q->ph[7] + q->ph[8], "s/step",
             q->ph[4] + q->ph[5] + q->ph[6]);
    snprintf(name, sizeof name, "fsi_fused_vs_exact_max_dX_over_h_%s_valve%d_%dsteps", g, N, warm + steps);
    vh_bench(name, q->dX, "", 0);
    snprintf(name, sizeof name, "fsi_fused_vs_exact_rel_dQ_%s_valve%d_%dsteps", g, N, warm + steps);
    vh_bench(name, q->dQ, "", 0);
    snprintf(name, sizeof name, "fsi_fused_vs_exact_rel_dPao_%s_valve%d_%dsteps", g, N, warm + steps);
    vh_bench(name, q->dP, "", 0);
  }
  snprintf(name, sizeof name, "fsi_speedup_2thr_over_1thr_%s_valve%d", g, N);
  vh_bench(name, r[1].wall / r[2].wall, "x", 0);
  snprintf(name, sizeof name, "fsi_cpu_2thr_over_1thr_%s_valve%d", g, N);
  vh_bench(name, r[2].cpu / r[1].cpu, "x", 0);
  return 0;
}

int main(void) {
  printf("bench_fsi (other load on the machine: see uptime)\n");
  const char *full = getenv("BENCH"), *st = getenv("IBV_BENCH_STEPS");
  int steps = st && atoi(st) > 0 ? atoi(st) : 200, warm = 20;
  result sl[3];
  for (int th = 2; th >= 1; th--)
    if (in_child(&sl[th], NULL, 0, 0, th, warm, steps, 1, 1, NULL, 0)) return fprintf(stderr, "bench_fsi: slab failed\n"), 1;
  for (int th = 2; th >= 1; th--) {
    char name[160];
    snprintf(name, sizeof name, "slab128x128x1_curve_step_%dthr (ref: FFT set)", th);
    vh_bench(name, sl[th].wall, "s/step", sl[th].fft);
  }
  vh_bench("slab128x128x1_speedup_2thr_over_1thr", sl[1].wall / sl[2].wall, "x", 0);
  if (valve_case(96, 24, 2.4e-5, 33334, 300, warm, steps)) return 1;
  if (valve_case(192, 48, 2.4e-5, 33334, 300, warm, steps)) return 1;
  if (full && !strcmp(full, "full")) {
    if (valve_case(384, 96, 5e-6, 160000, 2048, warm, steps)) return 1;
  } else {
    printf("  (the fine grid, 96x96x192 with the N = 384 valve, runs with BENCH=full)\n");
  }
  return 0;
}
