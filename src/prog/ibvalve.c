/* ibvalve.c -- the ibvalve program: dispatch to its commands, one file each
 * (commands.h), thin drivers over libibvalve.
 *
 *   ibvalve design [SCENE] [options]   design the valve of a scene (default: the
 *                                      paper's standard valve at N = 192)
 *   ibvalve fsi [SCENE] [options]      run the valve in fluid
 *   ibvalve run SCENE [options]        a general IB scene (scenes/, cardio/ibscene.h)
 *   ibvalve analyze, ibvalve frames    a run's trace and frames, after the run
 *
 * Exit status: 0 success, 1 run-time failure (solver, I/O, plotting),
 * 2 bad input (nothing is written), 6 a blow-up (fsi, run), 75 fsi stopped by
 * a signal with a checkpoint. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/ibv.h"
#include "commands.h"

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
          "  run       a general immersed-boundary scene (the teaching scenes of scenes/)\n"
          "  analyze   per-beat pressures, volumes and valve events of a run's _bc.dat\n"
          "  frames    the slice views of a run's frames file as plain data for gnuplot\n"
          "  help      this text; `ibvalve COMMAND --help` describes a command's options\n"
          "\n"
          "Exit status: 0 success, 1 run-time failure, 2 bad input (nothing written),\n"
          "6 a simulation blew up (fsi, run), 75 fsi stopped by a signal with a checkpoint.\n");
}

/* OpenMP threads that wait at the end of a parallel region or at a barrier spin by default
 * (libgomp: some 300,000 polls) before they sleep. On a machine whose cores are shared with
 * other work that spinning takes the core from the thread being waited for: measured on the
 * loaded 2-core machine (load 11), a 48x48x96 fluid step on 2 threads cost 130-330 ms of CPU
 * against 42-52 ms on 1, and as much wall time or more; with OMP_WAIT_POLICY=PASSIVE 2
 * threads cost the CPU time of 1 (README, "Threads"). The policy is read from the
 * environment once, before main: so the program sets it and starts itself again, unless
 * the caller chose a policy. A failed exec changes nothing. */
static void passive_wait_policy(char **argv) {
  if (getenv("OMP_WAIT_POLICY")) return;
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  execv("/proc/self/exe", argv);
}

int main(int argc, char **argv) {
  passive_wait_policy(argv);
  ibv_keep_freed_memory(); /* the factorisations reuse freed memory (ibv.h) */
  if (argc < 2 || !strcmp(argv[1], "-h") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "help")) {
    usage_main(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!strcmp(argv[1], "design")) return cmd_design(argc - 1, argv + 1);
  if (!strcmp(argv[1], "fsi")) return cmd_fsi(argc - 1, argv + 1);
  if (!strcmp(argv[1], "analyze")) return cmd_analyze(argc - 1, argv + 1);
  if (!strcmp(argv[1], "run")) return cmd_run(argc - 1, argv + 1);
  if (!strcmp(argv[1], "frames")) return cmd_frames(argc - 1, argv + 1);
  fprintf(stderr, "ibvalve: unknown command '%s' (expected: design, fsi, run, analyze, frames, help)\n", argv[1]);
  return 2;
}
