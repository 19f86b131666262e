/* ibrun.h -- one general IB scene (ibscene.h) as a run: the grid, the fluid, the structure
 * built from the scene's shapes, the IB coupling, the drive and the per-step scalars the scene
 * asks for. `ibvalve run` (src/prog/cmd_run.c) and verify/scenes.c drive it:
 *
 *   ibv_ibrun *r;  ibv_ibrun_create(&r, &scene, &err);
 *   while (ibv_ibrun_time(r) < t_end) { ibv_ibrun_step(r, &err); ibv_ibrun_trace(r, row); ... }
 *
 * Structure. The shapes' markers are concatenated in the scene's order (shape k's markers are
 * ibv_ibrun_shape_first(r, k) ..  + ibv_ibrun_shape_count(r, k) - 1). In a 2-D scene the box is
 * a one-cell z-periodic slab of depth D = h and every shape force given per unit depth is
 * multiplied by D (ib/ibstep.h's slab convention); energies, fluxes and the kinetic energy in
 * the trace are divided by D again, so they are per unit depth.
 * A line of `layers` layers puts layer l (0-based) at l * layer_spacing * h along the normal
 * n = (-t_y, t_x) of its direction t = (to - from)/|to - from|, every stiffness divided by
 * `layers`. Its springs have modulus K = stiffness: kappa_i = K D / (layers R_i), R_i the
 * initial length (the initial shape is stress-free); bend adds springs of modulus bend D /
 * layers, (i, i + 2) for one layer or a truss between layers (shapes.h ibv_shape_line); targets tie markers to their initial positions with
 * kappa_t = target_stiffness D / layers.
 *
 * Drives. body_force goes to ibv_ib_step as its uniform body force. pressure_jump P on axis a
 * is a state force (fluid.h) of P/h on the faces of component a at index 0 along a; both start
 * from ibv_fluid_init_pressure with the drive's own forcing, so the pair of runs differs by the
 * discrete gradient of a sawtooth only and their velocities agree to round-off (model.md §S5).
 *
 * The fluid is planned with FFTW_ESTIMATE (a scene is short). The run owns everything it
 * creates; the scene is copied. */
#ifndef IBV_IBRUN_H
#define IBV_IBRUN_H
#include <stddef.h>

#include "cardio/frames.h"
#include "cardio/ibscene.h"
#include "fluid/fluid.h"
#include "ib/ibstep.h"
#include "ib/structure.h"

typedef struct ibv_ibrun ibv_ibrun;

int ibv_ibrun_create(ibv_ibrun **out, const ibv_ibscene *sc, ibv_err *err);

/* One step of the scene's dt (an IB step, or a fluid step when there are no markers).
 * IBV_EBLOWUP from the guard of ibstep.h with its message. */
int ibv_ibrun_step(ibv_ibrun *r, ibv_err *err);

double ibv_ibrun_time(const ibv_ibrun *r);
/* Steps to t_end: round(t_end / dt). */
long ibv_ibrun_nsteps(const ibv_ibrun *r);

/* Trace columns (t first), their names, and the values now (ncols doubles). */
int ibv_ibrun_trace_count(const ibv_ibrun *r);
const char *ibv_ibrun_trace_name(const ibv_ibrun *r, int col);
void ibv_ibrun_trace(ibv_ibrun *r, double *row);

/* Cross-section means along axis a at cell centres: coordinate x[i], pressure p[i], velocity
 * u[3 i + c] (faces averaged to the cell centre), i = 0 .. cells[a] - 1; returns cells[a].
 * Arrays are the caller's, at least cells[a] (3 cells[a] for u) long. */
int ibv_ibrun_profile(const ibv_ibrun *r, int a, double *x, double *p, double *u);

/* For output modules (frames): the parts of the run, borrowed. Positions: ibv_ib_positions
 * (NULL when the scene has no markers). */
ibv_fluid *ibv_ibrun_fluid(ibv_ibrun *r);
ibv_ib *ibv_ibrun_ib(ibv_ibrun *r);
const ibv_structure *ibv_ibrun_structure(const ibv_ibrun *r);
const double *ibv_ibrun_positions(ibv_ibrun *r);
size_t ibv_ibrun_shape_first(const ibv_ibrun *r, int k);
size_t ibv_ibrun_shape_count(const ibv_ibrun *r, int k);
/* Triangles of the run's surfaces (the spheres' and cylinders'), as the frames show them. */
size_t ibv_ibrun_triangle_count(const ibv_ibrun *r);

/* Frames of the run (cardio/frames.h, one format with `ibvalve fsi`): the markers as points,
 * the structure's springs as line segments and the sphere's and cylinder's triangles as a
 * surface, with positions, displacement and the shape of each marker; the flow on the slab's
 * plane "slice_z" (z at the slab's middle: in 2-D the one plane is the whole field) or, in
 * 3-D, on the planes "slice_x", "slice_y", "slice_z" through the box's centre (and the 3-D
 * field every p->field_interval); as frame scalars the trace columns after t (the first
 * IBV_FRAMES_MAXATTR). Call ibv_ibrun_frames_write at t = 0 and after every step. */
int ibv_ibrun_frames_open(ibv_ibrun *r, ibv_frames **out, const char *prefix, const ibv_frames_params *p, ibv_err *err);
int ibv_ibrun_frames_write(ibv_ibrun *r, ibv_frames *fr, ibv_err *err);

void ibv_ibrun_free(ibv_ibrun *r);
#endif
