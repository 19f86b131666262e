/* fsi.h -- the model valve in fluid: one cardiac simulation (paper,
 * "Fluid-structure interaction"; model.md §S1-§S10).
 *
 * The box is [-L, L]^2 x [z_lo, z_lo + 4L] (L = 2.25 cm), no-slip walls in x
 * and y, periodic in z, with nx x nx x 2nx cells. Each time step t^n -> t^n + dt:
 *
 *   P_lv = ventricular pressure series at t^n (circulation.h, a_0 + the first
 *          IBV_LV_FOURIER_USED = 599 pairs)
 *   f_z  = (P_lv - P_ao) / H,  H = 4L            the periodic-domain drive (model.md §S5:
 *                                                 the authors' sign; equivalent to a
 *                                                 pressure jump P_lv - P_ao)
 *   fluid + structure: the explicit midpoint IB step (ibstep.h) with f_z, the
 *                      start-up clamp and flow straightener (boxforce.h)
 *   Q    = flux through the disk r < R_meter in the plane z = z_meter (ml/s)
 *   Windkessel step with Q: P_wk, P_ao (backward Euler, model.md §S7)
 *
 * P_ao is the Windkessel's outlet pressure from the end of the previous step.
 * Without a structure the same loop drives an empty channel. Units CGS;
 * pressures in dyn/cm^2 inside, mmHg in the reports. */
#ifndef IBV_FSI_H
#define IBV_FSI_H
#include "cardio/boxforce.h"
#include "cardio/circulation.h"
#include "fluid/fluid.h"
#include "ib/ibstep.h"
#include "ib/structure.h"

typedef struct ibv_fsi_params {
  int nx;                  /* cells across x and y (48 coarse, 96 fine); nz = 2 nx */
  double half_width;       /* L, cm (2.25) */
  double z_lo;             /* bottom of the box, cm (-4.0, the authors' runs) */
  double dt;               /* s */
  double rho, mu;          /* g/cm^3, poise (1, 0.04) */
  ibv_load load;           /* Windkessel and ventricular pressure (normal) */
  char kernel[16];         /* IB kernel name (IB_5) */
  int straightener;        /* 1: start-up clamp and bottom straightener (1) */
  double meter_radius;     /* cm (1.25) */
  double meter_z;          /* cm (0) */
  int threads;             /* OpenMP and FFTW threads (2) */
  int fft_estimate;        /* 1: quick FFTW planning (tests) */
  const char *wisdom_path; /* FFTW wisdom cache, or NULL */
  int interp_fused;        /* 1: the fused interpolation where the CPU has FMA (spread.h's IBV_SIMD_FMA;
                              equal to round-off); 0: the exact sums, bit for bit (1) */
} ibv_fsi_params;

void ibv_fsi_params_default(ibv_fsi_params *p);

/* IBV_OK when p describes a run; otherwise IBV_EINPUT with a message naming the first
 * parameter out of range and what was expected ("nx = 2, expected nx >= 4"):
 * nx >= 4, half_width > 0, dt > 0 (finite), rho > 0, mu >= 0, a known kernel name,
 * straightener 0 or 1, interp_fused 0 or 1, meter_radius > 0, z_lo <= meter_z <= z_lo + 4 half_width,
 * threads >= 1. ibv_fsi_create calls it; programs and scene readers call it to report
 * bad input before anything is built. */
int ibv_fsi_params_check(const ibv_fsi_params *p, ibv_err *err);

typedef struct ibv_fsi ibv_fsi;

/* The state a report or a data file needs. */
typedef struct ibv_fsi_state {
  long step;
  double t;                /* s */
  double P_lv, P_ao, P_wk; /* dyn/cm^2 */
  double Q;                /* ml/s, + toward the aorta */
  double cfl;              /* max|u| dt / h of the last step */
} ibv_fsi_state;

/* A simulation at rest at t = 0 with P_ao = P_wk at the load's initial
 * pressure. s (may be NULL: no structure) is borrowed and must outlive it. */
int ibv_fsi_create(ibv_fsi **out, const ibv_fsi_params *p, const ibv_structure *s, ibv_err *err);

/* One step. On IBV_EBLOWUP the structure keeps its last good positions. */
int ibv_fsi_step(ibv_fsi *f, ibv_err *err);

void ibv_fsi_state_get(const ibv_fsi *f, ibv_fsi_state *st);

/* Marker positions X^n (n x 3), NULL without a structure. */
const double *ibv_fsi_positions(const ibv_fsi *f);

/* Write /fsi/X (n, 3) and the attributes step, t_s, P_ao_dyn_cm2,
 * P_wk_dyn_cm2, Q_ml_s into path (temporary name, then renamed). */
int ibv_fsi_write_snapshot(const ibv_fsi *f, const char *path, ibv_err *err);

/* For writers of output (frames.h): the run's marker count (0 without a structure). */
size_t ibv_fsi_markers(const ibv_fsi *f);
/* The phase clocks of the steps so far (ibstep.h, fluid.h; ib all zero without a
 * structure): for profiles and make bench. */
void ibv_fsi_get_times(const ibv_fsi *f, ibv_ib_times *ib, ibv_fluid_times *fluid);
/* The interpolation's sums in use (spread.h's IBV_SIMD_*): IBV_SIMD_FMA only where
 * interp_fused asked for it, the CPU has FMA and the kernel is 4 or more points wide;
 * -1 without a structure. For the run record. */
int ibv_fsi_simd(const ibv_fsi *f);

void ibv_fsi_free(ibv_fsi *f);

/* ---- the parts of a simulation, for checkpoints (cardio/checkpoint.h) ----
 * Between steps, the state a step reads is: the fluid's u, p, time and Adams-Bashforth
 * history (fluid.h), the marker positions and step counter (ibstep.h), the box's metered
 * flux (the straightener's goal, boxforce.h), the Windkessel's P_wk and P_ao and the
 * report state below (st.t is the time the next step starts from). Everything else is
 * fixed by the parameters and the structure. A checkpoint writes these and a restart
 * sets them on a simulation created with the same parameters and structure. */
const ibv_fsi_params *ibv_fsi_params_get(const ibv_fsi *f);
const ibv_structure *ibv_fsi_structure(const ibv_fsi *f); /* NULL without one */
ibv_fluid *ibv_fsi_fluid(const ibv_fsi *f);               /* also for frames.h (read only there) */
ibv_ib *ibv_fsi_ib(ibv_fsi *f);                           /* NULL without a structure */
ibv_box *ibv_fsi_box(ibv_fsi *f);
ibv_rcr *ibv_fsi_rcr(ibv_fsi *f);
void ibv_fsi_state_set(ibv_fsi *f, const ibv_fsi_state *st);
#endif
