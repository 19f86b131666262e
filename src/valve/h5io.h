/* h5io.h -- the valve design file (HDF5).
 *
 * One file per design. Layout (units CGS):
 *   /loaded/X           float64 (K, N, 3)  predicted loaded configuration, cm;
 *                       k = 0 annulus ... K-1 free edge, column j at angle
 *                       2 pi j / N; commissures at j = 0, N/3, 2N/3; leaflet m
 *                       spans columns m N/3 ... (m+1) N/3
 *   /loaded/dirichlet   uint8 (K, N)       1 at the fixed points of the loaded solve
 *   attributes of /loaded:
 *     N, K                  int
 *     pressure_dyn_cm2      float64  design load (positive)
 *     free_edge_length_cm   float64  leaflet 0, commissure to commissure
 *     height_cm             float64  radial arc length of leaflet 0's centre column
 *     newton_iterations     int
 *     residual_history      float64 array, |F|_2 in dyn before and after each step
 *
 *
 * Written by ibv_h5_write_valve (the whole pipeline, valve.h) in addition:
 *   /reference/R        float64 (2, K, N)  rest length of link (q, k, j), cm;
 *                       q = 0 the circumferential link (j,k)-(j+1,k),
 *                       q = 1 the radial link (j,k)-(j,k+1) (row K-1: none);
 *                       0 for a link between two Dirichlet points
 *   /reference/kappa    float64 (2, K, N)  kappa: dyn (force multiplying
 *                       exp(lambda E) - 1, or E for the linear law), not /3
 *   /reference/lambda   float64 (2, K, N)  exponential rate (0: linear or unused)
 *   /reference/law      int32   (2, K, N)  ibv_link_law: 0 none, 2 exponential, 3 linear
 *   /reference/sigma_circ, sigma_radial  float64 (K, N)  tangent moduli, dyn/cm^2 (model.md §C12)
 *   attributes of /reference: strain_circ, strain_radial, thickness_cm,
 *     free_edge_length_cm, height_cm (sums of R), residual_new_law_dyn,
 *     mean_tangent_modulus_circ, mean_tangent_modulus_radial   (float64)
 *   /open/X             float64 (K, N, 3)  zero-pressure open configuration, cm
 *   /open/dirichlet     uint8 (K, N)       held points of the FSI model (annulus,
 *                       commissure columns; the free edge is released)
 *   attributes of /open: newton_iterations (int), residual_history (float64 array)
 *   /structure          the immersed structure, the layout of ib/structure.h
 *                       (version 1, written by ibv_structure_write_h5: X,
 *                       springs/{ends, kappa, rest, law}, targets/{index,
 *                       kappa, X}, attributes layout_version, lambda_circ,
 *                       lambda_radial; the linear variant has no exponential
 *                       springs and writes both rates as 0), with
 *                       ends[s][0] < ends[s][1]; and the valve's parts
 *                       (valve_structure.h) beside it, which the structure
 *                       reader ignores:
 *     attribute         layer_spacing_cm float64
 *     group             int32 (n)        vertex group: 1,2,3 leaflet grid points
 *                       of layer 1,2,3; 11,12,13 split vertices; 21,22,23 polar
 *                       partition; 31,32,33 Cartesian partition; 40 cylinder
 *                       scaffold; 50 passive tracers (no springs, no targets)
 *     meter             int32 (nm)       flow-meter polygon: vertex indices in
 *                       order around the first polar ring of layer 1
 *     springs/kind      int32 (ns)       0 leaflet circ, 1 leaflet radial,
 *                       2 cross-layer, 3 partition, 4 cylinder
 *
 * The file is written under a temporary name (<path>.tmp) and renamed when
 * complete, so an interrupted run never leaves a truncated design behind. */
#ifndef IBV_H5IO_H
#define IBV_H5IO_H
#include "valve/loaded.h"
#include "valve/valve.h"
#include "valve/valve_structure.h"

int ibv_h5_write_design(const char *path, const ibv_loaded *d, ibv_err *err);

/* The whole design: /loaded, /reference, /open and (if built) /structure
 * with the valve's parts. */
int ibv_h5_write_valve(const char *path, const ibv_valve *v, ibv_err *err);

/* /structure is read back by ibv_structure_read (ib/structure.h). */

/* Read /loaded/X back: *X is malloc'ed (3 N K doubles), caller frees. */
int ibv_h5_read_loaded(const char *path, int *N, int *K, double **X, ibv_err *err);
#endif
