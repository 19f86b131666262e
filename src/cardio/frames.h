/* frames.h -- frames a user can look at: a time series of the structure and the flow in
 * PREFIX_frames.h5, described for ParaView and VisIt by the XDMF file PREFIX.xdmf. One format
 * and one writer for every run: `ibvalve fsi` (the valve: its leaflet mesh, the planes x = 0
 * and z = 0, the _bc.dat values; ibv_frames_create/_write) and `ibvalve run` (a general IB
 * scene, cardio/ibrun.h: its markers, springs and triangles, the planes the runner chooses;
 * ibv_frames_open/_put).
 *
 * A frame is written at t = 0 and then every frame_interval (rounded to a whole number of
 * steps, m = max(1, round(frame_interval / dt))); frames are only ever added, one HDF5
 * group each, and PREFIX.xdmf is rewritten (temporary name, then renamed) after each one,
 * so both files can be opened while the run goes on. Between frame times a step costs one
 * integer comparison; a run without frames creates nothing.
 *
 * HDF5 layout, version 1 (row-major, C order; N, K: the design's columns and rows;
 * nv = 3 N K leaflet mesh vertices (layers 0, 1, 2; k outer, j inner); nq = 3 N (K - 1)
 * quadrilaterals; nx, ny, nz: cells; units CGS):
 *   /  attributes layout_version = 1 (int), n_cells (int 3: nx ny nz), h_cm, lo_cm (3),
 *      dt_s, frame_interval_s, field_interval_s (0: none), steps_per_frame (int)
 *   /mesh/leaflet          attributes N, K (int)
 *   /mesh/leaflet/vertex   int32 (nv)      structure vertex of each mesh vertex
 *   /mesh/leaflet/layer    int32 (nv)      0 outer (the design surface), 1 middle, 2 inner
 *   /mesh/leaflet/quads    int32 (nq, 4)   mesh vertices (j,k) (j+1,k) (j+1,k+1) (j,k+1),
 *                                          j periodic over the N columns
 *   /mesh/leaflet/X0       float64 (nv, 3) initial positions, cm
 *   /mesh/slice_x0/XYZ     float64 ((nz+1)(ny+1), 3)  cell corners (0, y_j, z_k), k outer
 *   /mesh/slice_x0/quads   int32 (nz ny, 4)  one quadrilateral per cell (k outer, j inner)
 *   /mesh/slice_z0/XYZ     float64 ((ny+1)(nx+1), 3)  cell corners (x_i, y_j, 0), j outer
 *   /mesh/slice_z0/quads   int32 (ny nx, 4)
 *   /mesh/scaffold/vertex  int32 (np)      (scaffold = 1) the partition and cylinder vertices
 *   /mesh/scaffold/points  int32 (np)      0 .. np-1, the Polyvertex connectivity
 *   /mesh/markers/X0       float64 (nm, 3) (a general run, no design file) initial positions
 *   /mesh/markers/points   int32 (nm)      0 .. nm-1, the Polyvertex connectivity
 *   /mesh/markers/shape    int32 (nm)      (optional) the scene shape of each marker
 *   /mesh/markers/segments int32 (ns, 2)   (if any) marker pairs: the springs, drawn as lines
 *   /mesh/markers/triangles int32 (nt, 3)  (if any) marker triples: a surface (the sphere's
 *                                          faces, the cylinder's lattice), outward oriented
 *   /mesh/SLICE/XYZ, quads                 any further slice: as slice_x0/z0, on the plane
 *                                          normal to its axis at its coordinate (stored in
 *                                          XYZ); the valve run's two are slice_x0 and slice_z0
 *   /frames/NNNNNN         frame NNNNNN (6 digits, from 0); attributes step (int64 as
 *                          float64), t_s, the run's own scalars (the valve run: P_lv_mmHg,
 *                          P_ao_mmHg, P_wk_mmHg, Q_ml_s, the _bc.dat row of that step; a
 *                          general run: its trace columns), field (int: 1 if it holds field/)
 *     markers/X, markers/displacement  float64 (nm, 3)  (a general run) positions, X - X0
 *     leaflet/X             float64 (nv, 3)  positions, cm
 *     leaflet/displacement  float64 (nv, 3)  X - X0, cm
 *     leaflet/strain_circ, strain_radial    float64 (nv)  mean of L/R - 1 over the leaflet
 *                           springs of that direction that end at the vertex (NaN: none)
 *     leaflet/tension_circ, tension_radial  float64 (nv)  mean spring tension, dyn (each
 *                           layer's spring carries kappa/3 of the link)
 *     scaffold/X            float64 (np, 3)  (scaffold = 1)
 *     slice_x0/velocity     float64 (nz, ny, 3)  (u, v, w), cm/s, at the cell centres
 *                           (0, y_j + h/2, z_k + h/2) of the plane x = 0
 *     slice_x0/pressure     float64 (nz, ny)     dyn/cm^2, same points
 *     slice_z0/velocity     float64 (ny, nx, 3)  at (x_i + h/2, y_j + h/2, 0)
 *     slice_z0/pressure     float64 (ny, nx)
 *     field/velocity        float32 (nz, ny, nx, 3)  cell centres, every field_interval
 *     field/pressure        float32 (nz, ny, nx)
 * Slice values: along the plane's normal, linear interpolation between the two stored
 * points of the component that bracket the plane (the meter's own interpolation,
 * ibv_fluid_disk_flux: the z = 0 slice's w integrated over the meter disk with exact cell
 * areas is the metered Q); along the plane, a face-centred component is averaged over the
 * two faces of the cell. Velocity is u^{n+1} at t_s; pressure is the solver's p^{n+1/2}
 * (t_s - dt/2), without the drive's linear part (model.md §S5: the drive is the body force
 * (P_lv - P_ao)/H). The XDMF gives cell data Center="Cell" on a mesh whose nodes are the
 * cell corners (the 3-D field on a 3DCoRectMesh), leaflet data Center="Node". The XDMF has
 * one temporal collection per part, in this order: leaflets, each slice, scaffold, markers
 * (Polyvertex), springs (Polyline, two nodes each), surface (Triangle), field; the three
 * marker parts share each frame's markers/X as geometry and carry its displacement.
 * Layout version 1 throughout: the general run's groups are additions; the valve run's file
 * and XDMF are as they were before general runs wrote frames. */
#ifndef IBV_FRAMES_H
#define IBV_FRAMES_H
#include "cardio/fsi.h"

typedef struct ibv_frames_params {
  double frame_interval;   /* s between frames (> 0) */
  double field_interval;   /* s between 3-D fields; 0: none; >= frame_interval, rounded to a
                            * whole number of frames */
  int scaffold;            /* 1: the partition and scaffold vertices as points (0) */
  const char *design_path; /* the design file of the run's structure (its /structure with the
                            * valve's vertex groups, h5io.h); NULL: no structure (channel) */
} ibv_frames_params;

/* frame_interval 0.01 s, no fields, no scaffold, no design. */
void ibv_frames_params_default(ibv_frames_params *p);

typedef struct ibv_frames ibv_frames;

enum { IBV_FRAMES_MAXSLICES = 3, IBV_FRAMES_MAXATTR = 24, IBV_FRAMES_NAMELEN = 32 };

/* What a run shows the writer (borrowed while ibv_frames_open runs; copied). */
typedef struct ibv_frames_source {
  const ibv_fluid *fluid; /* the run's fluid: its grid, velocity and pressure */
  double dt;              /* s */
  size_t n;               /* markers (0: none) */
  const double *X0;       /* n x 3 initial positions: a general run (with no design file) */
  const int *segments;    /* nseg x 2 marker pairs (the springs), or NULL */
  size_t nseg;
  const int *triangles; /* ntri x 3 marker triples, or NULL */
  size_t ntri;
  const int *shape; /* n: the scene shape of each marker, or NULL */
  int nslices;      /* planes, each normal to slice_axis[q] at slice_at[q] cm, inside the box */
  int slice_axis[IBV_FRAMES_MAXSLICES];
  double slice_at[IBV_FRAMES_MAXSLICES];
  char slice_name[IBV_FRAMES_MAXSLICES][IBV_FRAMES_NAMELEN];
  int nattr; /* scalar attributes of every frame, besides step, t_s and field */
  char attr_name[IBV_FRAMES_MAXATTR][IBV_FRAMES_NAMELEN];
  const char *program; /* named in the XDMF's comment ("ibvalve run") */
} ibv_frames_source;

/* One step of the run (ibv_frames_put). */
typedef struct ibv_frames_now {
  long step;
  double t;                        /* s */
  const ibv_fluid *fluid;          /* the run's fluid now */
  const double *X;                 /* n x 3 marker positions (NULL: none) */
  double attr[IBV_FRAMES_MAXATTR]; /* the source's nattr scalars */
} ibv_frames_now;

/* Create the files for a general run (the refusals of ibv_frames_create, and IBV_EINPUT for
 * more than IBV_FRAMES_MAXSLICES slices, a slice outside the box, a segment or triangle
 * naming a marker past n). With p->design_path the markers are the valve's (as for fsi). */
int ibv_frames_open(ibv_frames **out, const char *prefix, const ibv_frames_params *p, const ibv_frames_source *src,
                    ibv_err *err);

/* Whether step is a frame step not yet written (the one comparison between frames). */
int ibv_frames_due(const ibv_frames *fr, long step);

/* Write the frame of now when ibv_frames_due, else return at once. */
int ibv_frames_put(ibv_frames *fr, const ibv_frames_now *now, ibv_err *err);

/* Create PREFIX_frames.h5 (replacing a file of that name) and PREFIX.xdmf for the valve run f,
 * writing /mesh; the first frame is written by the first ibv_frames_write call. IBV_EINPUT
 * for a frame interval that is not positive, a field interval that is negative or below
 * the frame interval, a design file whose structure has another vertex count than
 * the run's, or lacks the valve's vertex groups; IBV_EIO if a file cannot be written. */
int ibv_frames_create(ibv_frames **out, const char *prefix, const ibv_frames_params *p, const ibv_fsi *f, ibv_err *err);

/* Call at t = 0 and after every step: writes a frame when the step is a frame step (and
 * the field when it is a field step), else returns at once. */
int ibv_frames_write(ibv_frames *fr, const ibv_fsi *f, ibv_err *err);

/* Frames written so far. */
long ibv_frames_count(const ibv_frames *fr);

/* Close the files (the XDMF is complete after every frame already). */
void ibv_frames_free(ibv_frames *fr);

/* The value of the fluid's component c (0, 1, 2; IBV_CELL: pressure) at the cell centre
 * idx of the axes other than a, and at coordinate s along axis a, by the rule above. */
double ibv_frames_sample(const ibv_fluid *fl, int c, int a, double s, const int idx[3]);
#endif
