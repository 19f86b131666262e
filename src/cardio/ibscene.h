/* ibscene.h -- general immersed-boundary scene files (`ibvalve run`, the teaching scenes of scenes/).
 *
 * A scene is a libconfig file with a version and the groups below; every key of a group is
 * checked by name (an unknown key or a wrong type is an error naming the file, the line and what
 * was expected, as scene.h's valve scenes; a value out of range, checked once the whole file is
 * read, names the file, the group and key, and what was expected). Nothing here is valve-specific.
 *
 *   version = 1;
 *   box = {
 *     cells = [64, 64];                 # two entries: a 2-D scene, run as a one-cell z-periodic
 *                                       # slab of depth h (the slab convention of ib/ibstep.h,
 *                                       # applied for the user); three entries: 3-D
 *     size = [1.0, 1.0];                # box lengths, cm; size[a] / cells[a] must be one h
 *     lo = [0.0, 0.0];                  # lower corner, cm (default 0)
 *     boundary = ["periodic", "wall"];  # per axis: "periodic" or "wall" (no-slip); default periodic
 *   };
 *   fluid = { rho = 1.0; mu = 0.01; convection = "upwind3"; threads = 1; };
 *                                       # convection: upwind3, centred, none (Stokes)
 *   time = { dt = 1e-3; t_end = 1.0; };
 *   ib = { kernel = "IB_4"; };          # kernel.h names
 *   structure = ( { shape = ...; ... }, ... );   # a list of shapes (below), markers in order
 *   drive = { body_force = [0.0, 10.0]; };       # uniform body force, dyn/cm^3, or
 *   drive = { pressure_jump = 10.0; axis = "y"; };  # the same total force P (dyn/cm^2) on the
 *                                       # one layer of faces at index 0 of a periodic axis
 *                                       # (model.md §S5: a periodic body force P/H is a pressure
 *                                       # jump P; the scene pair of scenes/bodyforce_*.cfg)
 *   output = {
 *     prefix = "ellipse";               # PREFIX_trace.tsv, PREFIX_markers.tsv, PREFIX_profile.tsv
 *     trace = ["area", "energy", "umax"];  # per-step scalars (below); only those are computed
 *     trace_every = 1;                  # steps between trace rows
 *     markers_interval = 0.05;          # s between marker snapshots (0: none)
 *     profile = "x";                    # "": none; an axis: cross-section means at t_end
 *     flux_axis = "y";                  # the axis whose face plane at index 0 "flux" measures
 *     frames = 0.02;                    # s between frames (0: none, the default):
 *                                       # PREFIX_frames.h5 + PREFIX.xdmf (cardio/frames.h;
 *                                       # what a run shows: ibrun.h)
 *     fields = 0.0;                     # s between 3-D fields in the frames (0: none)
 *   };
 *
 * Shapes (2-D scenes take 2-vectors for points; a 2-D shape's forces are given per unit depth):
 *   "ellipse"  closed curve (shapes.h ibv_shape_curve): centre, a, b (or radius), n or spacing
 *              (marker spacing in cells, default 0.5), tension (dyn/cm) or modulus (dyn/cm) with
 *              rest_fraction; 2-D only.
 *   "line"     open filament from `from` to `to`: n or spacing; stiffness (dyn/cm per unit
 *              depth in 2-D; linear springs i, i+1 at their initial length); bend (with one
 *              layer, the same for springs i, i+2, a weak second-order resistance to bending;
 *              with layers > 1, the modulus of a truss of rungs and diagonals between the
 *              layers: a beam of thickness (layers-1) layer_spacing h); clamp = k ties the first k
 *              markers to their initial positions with target_stiffness; clamp = -1 ties every
 *              marker (a wall or a membrane held by targets); layers (1 or more copies offset
 *              along the line's normal by layer_spacing cells, each with 1/layers of every
 *              stiffness, model.md §C8); 2-D only.
 *   "cylinder" a cylinder sheet along z (shapes.h ibv_shape_cylinder): centre (x, y, z: the
 *              middle of the tube), a, b (or radius), n or spacing around each ring as for the
 *              ellipse, tension or modulus with rest_fraction (per unit length of tube),
 *              length (cm; default the box's z length: a tube through a z-periodic box),
 *              rings (default round(length / (spacing h)), at least 1) at z = centre_z -
 *              length/2 + (l + 1/2) length/rings, axial_modulus (dyn/cm; 0: no axial
 *              springs); 3-D only.
 *   "sphere"   icosphere (shapes.h): centre, radius, level, stiffness (dyn/cm, zero rest
 *              length: a membrane under tension); 3-D only.
 *   "file"     path: an HDF5 structure file (structure.h); positions in cm as stored.
 *
 * Trace quantities (output.trace):
 *   area           enclosed area of each ellipse (2-D), the mean enclosed area of the rings of
 *                  each cylinder (area_k), volume of each sphere (volume_k)
 *   extent         half the x and y extents of each ellipse or cylinder: ax_k, ay_k (its
 *                  semi-axes)
 *   energy         elastic energy (per unit depth in 2-D) and fluid kinetic energy: E_el, E_kin
 *   umax           max |u| over the faces, and the step's CFL: umax, cfl
 *   flux           volume flux through the face plane index 0 of flux_axis (per unit depth in
 *                  2-D): flux
 *   pressure_jump  mean p inside r < R/2 of the first ellipse, cylinder or sphere minus the
 *                  mean outside r > 3R/2 (R its mean radius about its centroid; r in the x-y
 *                  plane for the cylinder): dp
 *   tip            the last marker of each line: tipx_k, tipy_k
 *   displacement   mean displacement of each line's markers along its normal: disp_k
 * Column 1 is always t (s). Units CGS. */
#ifndef IBV_IBSCENE_H
#define IBV_IBSCENE_H
#include "base/ibv.h"

#define IBV_IBSCENE_MAXSHAPES 16

enum ibv_ibshape_kind {
  IBV_IBSHAPE_ELLIPSE,
  IBV_IBSHAPE_LINE,
  IBV_IBSHAPE_SPHERE,
  IBV_IBSHAPE_FILE,
  IBV_IBSHAPE_CYLINDER
};

enum {
  IBV_TRACE_AREA = 1,
  IBV_TRACE_EXTENT = 2,
  IBV_TRACE_ENERGY = 4,
  IBV_TRACE_UMAX = 8,
  IBV_TRACE_FLUX = 16,
  IBV_TRACE_PJUMP = 32,
  IBV_TRACE_TIP = 64,
  IBV_TRACE_DISP = 128
};

typedef struct ibv_ibshape {
  int kind;                /* enum ibv_ibshape_kind */
  int line;                /* line of the scene file (for messages) */
  double centre[3];        /* ellipse, sphere */
  double a, b, radius;     /* ellipse semi-axes; radius (sphere, or a circle) */
  double from[3], to[3];   /* line end points */
  int n;                   /* markers (0: from spacing) */
  double spacing;          /* marker spacing in cells (0.5) */
  double tension, modulus; /* ellipse law (dyn/cm per unit depth) */
  double rest_fraction;    /* ellipse, with modulus (1) */
  double stiffness, bend;  /* line springs (dyn/cm, per unit depth in 2-D); sphere springs */
  int clamp;               /* line: first `clamp` markers tied (-1: all) */
  double target_stiffness; /* dyn/cm (per unit depth in 2-D) */
  int layers;              /* line copies (1) */
  double layer_spacing;    /* cells between layers (0.5) */
  int level;               /* sphere subdivisions */
  double length;           /* cylinder length, cm (0: the box's z length) */
  int rings;               /* cylinder rings (0: from spacing) */
  double axial_modulus;    /* cylinder axial springs, dyn/cm (0: none) */
  char path[512];          /* file */
} ibv_ibshape;

typedef struct ibv_ibscene {
  char source[512];
  int dim;                  /* 2 or 3 */
  int cells[3];             /* cells[2] = 1 in 2-D */
  double size[3], lo[3], h; /* cm */
  int periodic[3];
  double rho, mu;
  int convection, threads;
  double dt, t_end;
  char kernel[32];
  int nshapes;
  ibv_ibshape shape[IBV_IBSCENE_MAXSHAPES];
  double body[3]; /* dyn/cm^3 */
  double pjump;   /* dyn/cm^2 (0: none) */
  int pjump_axis;
  char prefix[512];
  unsigned trace; /* IBV_TRACE_* flags */
  int trace_every;
  double markers_interval; /* s (0: none) */
  double frames_interval;  /* s between frames (0: none) */
  double fields_interval;  /* s between 3-D fields in the frames (0: none) */
  int profile_axis;        /* -1: none */
  int flux_axis;           /* -1: unset */
  double stiffness_factor; /* multiplies every spring and target stiffness and tension (1;
                             * `ibvalve run --stiffness`) */
} ibv_ibscene;

int ibv_ibscene_read_file(ibv_ibscene *s, const char *path, ibv_err *err);
int ibv_ibscene_read_string(ibv_ibscene *s, const char *text, const char *name, ibv_err *err);

/* The values that do not depend on the file (a program calls it after its command-line
 * overrides): dt > 0, t_end >= 0, the kernel name, stiffness_factor > 0. */
int ibv_ibscene_check(const ibv_ibscene *s, ibv_err *err);
#endif
