/* scene.h -- scene files: what a run contains.
 *
 * A scene is a libconfig file (https://hyperrealm.github.io/libconfig/) with a
 * version field and one group per part of a run. Version 1 knows:
 *
 *   version = 1;
 *   design = {                 # the design-based valve (leaflet.h)
 *     N = 192;                 # columns, 3*2^k
 *     radius = 1.25;           # annulus radius, cm
 *     h1_factor = 0.9;         # commissure annulus height / radius
 *     tip_factor = 1.4;        # commissure tip height / radius
 *     pressure_mmHg = 60.0;    # design load (> 0)
 *     tension_ratio = 0.00477; # tension_base = pressure / tension_ratio
 *     alpha_factor = 1.6;      # max circumferential tension / tension_base
 *     beta_factor = 0.055;     # max radial tension / tension_base
 *     a_annulus = 36.0;        # decreasing-tension a at the annulus ...
 *     a_free_edge = 91.6;      # ... and at the free edge (linear in between)
 *     b = 24.0;                # decreasing-tension b
 *     tol = 1e-3;              # Newton tolerance, dyn
 *     extra_iterations = 2;
 *     # variants (model.md §C14); a variant sets its parameters first, the
 *     # explicit keys of the group then override them
 *     geometry = "standard";   # standard, minus2mm_free_edge, plus2mm_free_edge,
 *                              # minus2mm_height, plus2mm_height (tuned)
 *     law = "standard";        # standard, linear, half_rate, double_rate,
 *                              # low_strain (0.10/0.36), high_strain (0.20/0.72)
 *     strain_circ = 0.15;      # prescribed loaded strains
 *     strain_radial = 0.54;
 *     lambda_circ = 57.456509400487398;  # exponential rates
 *     lambda_radial = 22.397200094241359;
 *     linear_law = 0;          # 1: linear law with no compression
 *     thickness = 0.044;       # leaflet thickness, cm
 *     tune_free_edge = 0.0;    # > 0 (with tune_height): tune a_free_edge and b
 *     tune_height = 0.0;       #   to this loaded free edge and height, cm
 *   };
 *
 *   fsi = {                    # ibvalve fsi: the valve in fluid (fsi.h)
 *     structure = "valve.h5";  # design file with /structure ("" = empty channel)
 *     nx = 48;                 # cells across; the box has nx x nx x 2nx
 *     z_lo = -4.0;             # bottom of the box, cm
 *     dt = 2.4e-5;             # time step, s
 *     t_end = 0.8;             # s (one beat)
 *     load = "normal";         # normal, hypotensive, hypertensive
 *     kernel = "IB_5";         # IB_3, IB_4, IB_5, IB_6, BSPLINE_3..6
 *     straightener = 1;        # start-up clamp and bottom flow straightener
 *     threads = 2;
 *     output = "fsi";          # <output>_bc.dat, <output>_state.h5
 *     output_interval = 0.01;  # s between snapshots of the structure
 *     checkpoint_interval = 0.01;  # s between checkpoints (<output>_checkpoint.h5,
 *                              #   cardio/checkpoint.h)
 *   };
 *
 * Every key is optional (its default is the paper's standard valve); an
 * unknown key, a value of the wrong type or out of range is an error whose
 * message names the file, the line (for a value out of range, its group's
 * line, and the key) and what was expected. */
#ifndef IBV_SCENE_H
#define IBV_SCENE_H
#include "cardio/fsi.h"
#include "valve/constitutive.h"
#include "valve/loaded.h"

typedef struct ibv_scene {
  int version;
  int has_design;
  ibv_loaded_params design;
  ibv_constitutive_params constitutive; /* the constitutive law (defaults: the paper's) */
  char geometry[32];                    /* geometry variant name */
  char law_variant[32];                 /* law variant name */
  double tune_free_edge, tune_height;   /* 0: no tuning */
  char source[512];                     /* file name, or "<default scene>" */
  /* group fsi (ibvalve fsi) */
  int has_fsi;
  ibv_fsi_params fsi;
  char fsi_structure[512];        /* design file holding /structure; "" = no structure */
  char fsi_load[32];              /* normal, hypotensive, hypertensive */
  char fsi_output[512];           /* prefix of the output files */
  double fsi_t_end;               /* s */
  double fsi_output_interval;     /* s between snapshots */
  double fsi_checkpoint_interval; /* s between checkpoints */
} ibv_scene;

/* The embedded default scene: the paper's standard valve at N = 192. */
const char *ibv_scene_default_text(void);

int ibv_scene_read_file(ibv_scene *s, const char *path, ibv_err *err);

/* The fsi group as a run: ibv_fsi_params_check of s->fsi, then fsi_t_end >= 0,
 * fsi_output_interval > 0 and fsi_checkpoint_interval > 0. IBV_EINPUT with a message naming the parameter and what was
 * expected (no file or line: the readers add them; a program calls it again after its
 * command-line overrides). */
int ibv_scene_fsi_check(const ibv_scene *s, ibv_err *err);
int ibv_scene_read_string(ibv_scene *s, const char *text, const char *name, ibv_err *err);
#endif
