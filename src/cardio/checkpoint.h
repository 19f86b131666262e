/* checkpoint.h -- checkpoint and bitwise restart of an FSI run (fsi.h).
 *
 * A checkpoint holds everything the next step of an ibv_fsi reads, so that a
 * run continued from it computes exactly (bit for bit) what the run it was
 * taken from would have computed:
 *   - the fluid (fluid.h): u^n on its faces, p^{n-1/2} at the cell centres,
 *     the Adams-Bashforth history N^{n-1} (when the fluid has convection),
 *     whether it is there, the step that made it, and the fluid's time;
 *   - the markers X^n and the IB step counter (ibstep.h);
 *   - the box's last metered flux, the straightener's goal (boxforce.h);
 *   - the Windkessel's P_wk, P_ao (circulation.h) and the report state
 *     (step, t, P_lv, P_ao, P_wk, Q, CFL; fsi.h);
 *   - FFTW's wisdom, the plans the run's solvers chose. FFTW_MEASURE picks
 *     plans by timing them, and two plans of one transform differ in the last
 *     bits (measured 1.8e-15 between two identical coarse runs); a restart
 *     imports the wisdom before planning and so plans as the first run did;
 *   - the run's parameters (the scene's fsi group) and its identity: the
 *     structure's hash (ib/structure.h, ibv_structure_hash) and marker count,
 *     the grid, dt and kernel (written to /identity; a restart compares the
 *     /run values of grid, dt and kernel and the /identity hash and marker
 *     count with what it is asked to run, ibv_checkpoint_check) before
 *     anything is written.
 * Everything else a step touches (work arrays, kernel weights, padded copies)
 * is rewritten from these before it is read.
 *
 * HDF5 layout, version 1 (datasets float64 little-endian, C order, so the
 * last index is x; component c of the velocity lives on the faces normal to
 * axis c, at lo_c + i_c h along c and at cell centres along the others,
 * grid.h; walls' faces are stored, and hold 0):
 *   /                  attributes format = "ibvalve fsi checkpoint" (string),
 *                      layout_version = 1 (int), program (string: the
 *                      program version that wrote it, or "")
 *   /run               the scene, attributes: nx, straightener, threads,
 *                      fft_estimate, interp_fused (int; the last absent in
 *                      checkpoints before 2026-12-18, read as 1); half_width, z_lo, meter_radius,
 *                      meter_z (cm), dt (s), rho (g/cm^3), mu (poise), t_end,
 *                      output_interval, checkpoint_interval (s) (double);
 *                      load, kernel, structure (the design file as given, ""
 *                      for the empty channel), output (the prefix) (string)
 *   /identity          attributes structure_hash (string, 16 hex digits; ""
 *                      without a structure), markers (int64), grid_n (int[3]),
 *                      grid_h (cm), grid_lo (cm, double[3]), dt (s), kernel
 *   /state             attributes step (int64), t_s, P_lv_dyn_cm2,
 *                      P_ao_dyn_cm2, P_wk_dyn_cm2, Q_ml_s, cfl, rcr_P_wk_dyn_cm2,
 *                      rcr_P_ao_dyn_cm2, box_flux_ml_s, fluid_t_s, dt_old_s
 *                      (double), have_history (int)
 *   /fluid/u, v, w     (nz_c, ny_c, nx_c) velocity components, cm/s, with the
 *                      stored counts of grid.h: (2n, n, n+1), (2n, n+1, n),
 *                      (2n, n, n) for the paper's box (walls in x, y)
 *   /fluid/p           (2n, n, n) pressure p^{n-1/2} at cell centres, dyn/cm^2
 *   /fluid/N_u, N_v, N_w  the convection history, same shapes, cm/s^2 (present
 *                      when have_history = 1)
 *   /ib/X              (markers, 3) marker positions X^n, cm (absent without a
 *                      structure)
 *   /ib/order          int64 (markers) the markers' cell order (ibv_ib_order): it fixes
 *                      the summation order of spreading, so a restart restores it
 *   /fftw_wisdom       char (bytes + 1) FFTW's exported wisdom, NUL-terminated
 * The file is written as <path>.tmp and renamed over path when it is
 * complete (base/h5util.h, with an fsync first), so an interrupted write
 * leaves the previous checkpoint in place and readable. */
#ifndef IBV_CHECKPOINT_H
#define IBV_CHECKPOINT_H
#include <stdint.h>

#include "cardio/fsi.h"

#define IBV_CHECKPOINT_FORMAT         "ibvalve fsi checkpoint"
#define IBV_CHECKPOINT_LAYOUT_VERSION 1

/* What a program needs to go on beyond fsi.h's parameters. */
typedef struct ibv_checkpoint_run {
  char structure[512];        /* design file as given; "" = empty channel */
  char output[512];           /* output prefix */
  double t_end;               /* s */
  double output_interval;     /* s */
  double checkpoint_interval; /* s */
  char program[128];          /* version of the program that wrote it ("" unknown) */
} ibv_checkpoint_run;

/* A checkpoint's header: everything but the fields and positions. */
typedef struct ibv_checkpoint {
  ibv_fsi_params p; /* p.wisdom_path is NULL */
  ibv_checkpoint_run run;
  int has_structure;
  uint64_t structure_hash;
  long long markers;
  ibv_fsi_state st; /* the state the run goes on from */
  char *wisdom;     /* FFTW wisdom, malloc'ed (ibv_checkpoint_free) */
} ibv_checkpoint;

/* Write f's state (between steps) with run into path (temporary name, fsync,
 * rename). f is not changed. */
int ibv_checkpoint_write(const char *path, ibv_fsi *f, const ibv_checkpoint_run *run, ibv_err *err);

/* Read the header of path. IBV_EINPUT with "checkpoint PATH: ..." for a file
 * that is not HDF5 (corrupt, truncated), not a checkpoint (a foreign HDF5
 * file), of another layout version, or with an attribute missing or of the
 * wrong type. On failure *ck is empty. */
int ibv_checkpoint_read(const char *path, ibv_checkpoint *ck, ibv_err *err);

/* IBV_EINPUT, naming what differs and both values, unless p asks for the
 * checkpoint's grid (nx, half_width, z_lo), dt, kernel, load, fluid and box
 * parameters, and s (NULL: none) is the checkpoint's structure (marker count
 * and hash). Threads may differ (the result is then bitwise the same only if
 * FFTW's plans are: keep the thread count for a bitwise continuation). */
int ibv_checkpoint_check(const ibv_checkpoint *ck, const ibv_fsi_params *p, const ibv_structure *s, ibv_err *err);

/* Import the checkpoint's FFTW wisdom (fastsolve.h): call before creating
 * the simulation it restarts. */
int ibv_checkpoint_import_wisdom(const ibv_checkpoint *ck, ibv_err *err);

/* Set f (created with ck's parameters and structure, after
 * ibv_checkpoint_import_wisdom) to the state stored in path: the next
 * ibv_fsi_step goes on from it. Checks every dataset's shape first
 * (IBV_EINPUT naming it); on failure f may be partly set: free it. */
int ibv_checkpoint_restore(const char *path, const ibv_checkpoint *ck, ibv_fsi *f, ibv_err *err);

void ibv_checkpoint_free(ibv_checkpoint *ck);
#endif
