/* shapes.h -- simple immersed structures for the verification cases and tests.
 *
 *   ring stack  a circle of radius R in the plane z = const, repeated in nz
 *               layers dz apart: a cylinder membrane, i.e. a 2-D circle on a
 *               z-periodic slab. Vertex (i, l) = l*ntheta + i at angle
 *               2 pi i / ntheta. Springs join neighbours around each circle.
 *   icosphere   the icosahedron subdivided `level` times (each triangle into
 *               four) and projected onto the sphere of radius R; springs on
 *               the edges; 10*4^level + 2 vertices.
 *   sheet       a flat nx x ny lattice of spacing ds in the plane z = z0,
 *               repeated in `layers` planes dz apart, every vertex a target
 *               point at its own position with stiffness kt; no springs.
 *   curve       a closed polygon of n markers on an ellipse in a plane z =
 *               const: a 2-D membrane (an elastic string) for a one-cell or
 *               few-cell z-periodic slab, with its stiffness or tension given
 *               per unit depth (see the slab convention in ibstep.h).
 *   cylinder    a cylinder sheet: the curve's rings stacked along z, joined by
 *               axial springs; a tube (its triangles for output).
 * Membrane springs are linear (law 0) with rest length `rest` (0: a
 * membrane under tension kappa L per spring) and stiffness kappa (dyn/cm). */
#ifndef IBV_SHAPES_H
#define IBV_SHAPES_H
#include <stddef.h>

#include "ib/structure.h"

int ibv_shape_rings(ibv_structure *s, double xc, double yc, double R, int ntheta, int nz, double z0, double dz,
                    double kappa, double rest, ibv_err *err);

/* faces (optional, may be NULL): on return *faces holds nf x 3 vertex
 * indices, oriented with outward normals (caller frees). */
int ibv_shape_icosphere(ibv_structure *s, const double centre[3], double R, int level, double kappa, double rest,
                        int **faces, size_t *nf, ibv_err *err);

int ibv_shape_sheet(ibv_structure *s, double x0, double y0, int nx, int ny, double ds, double z0, int layers, double dz,
                    double kt, ibv_err *err);

/* A closed curve: the ellipse x = x_c + a cos t, y = y_c + b sin t in the plane z = z_c,
 * sampled at t_i = 2 pi i / n (counter-clockwise from +x), one marker per sample, a linear
 * spring (law 0) from marker i to i + 1 (mod n). Let L_i be the initial length of spring i.
 * Forces follow the slab convention of ibstep.h: the curve's elastic law is given per unit
 * depth (dyn/cm) and every spring force is that times `depth`, the depth of membrane one
 * marker stands for (the slab depth nz h when the curve is the only layer of markers):
 *   tension > 0:  a membrane of uniform tension T = tension (dyn/cm) at the initial shape:
 *                 rest length 0 and kappa_i = T depth / L_i, so spring i pulls with T depth
 *                 (dyn) at length L_i and with T depth L / L_i at length L (tension grows
 *                 with stretch); on a circle of radius R the load on the fluid is then the
 *                 normal T/R per unit length and depth, up to the polygon's O(1/n^2);
 *   tension = 0:  an elastic string of modulus K = modulus (dyn/cm, tension per unit strain):
 *                 rest length R_i = rest_fraction L_i (1: the initial shape is stress-free;
 *                 < 1: pre-stretched) and kappa_i = K depth / R_i, so spring i pulls with
 *                 K depth (L / R_i - 1).
 * Vertex i is marker i; spring i joins (i, i + 1 mod n). */
typedef struct ibv_curve_params {
  double centre[3];     /* (x_c, y_c, z_c), cm */
  double a, b;          /* semi-axes along x and y, cm (> 0; a = b: a circle) */
  int n;                /* markers (>= 3) */
  double depth;         /* cm of membrane each marker stands for (> 0) */
  double tension;       /* T, dyn/cm (>= 0); > 0 selects the tension law above */
  double modulus;       /* K, dyn/cm (>= 0), used when tension = 0 */
  double rest_fraction; /* R_i / L_i in (0, 1], used when tension = 0 */
} ibv_curve_params;

int ibv_shape_curve(ibv_structure *s, const ibv_curve_params *p, ibv_err *err);

/* An open filament (a 2-D line for a z-slab): n >= 2 markers per layer, evenly from `from` to
 * `to` in the plane z = from[2], repeated in `layers` layers, layer l shifted by l * offset
 * along the normal (-t_y, t_x) of the direction t; marker (l, i) = l n + i. Springs (law 0,
 * rest length the initial length R, so the initial shape is stress-free) join (i, i + 1) with
 * kappa = modulus / R. When bend_modulus > 0: with one layer, springs (i, i + 2) with
 * bend_modulus / R (a straight chain's i, i + 2 springs resist bending only at second order in
 * the angle: a weak, nonlinear stiffness); with several layers, a truss between neighbouring
 * layers, rungs (l, i)-(l + 1, i) and diagonals (l, i)-(l + 1, i + 1), (l, i + 1)-(l + 1, i),
 * each with bend_modulus / R: a beam of thickness (layers - 1) offset that resists bending to
 * first order. Markers i < clamp (clamp < 0: all) are target points at their
 * initial positions with stiffness kt. Moduli and kt are per marker and spring as given: the
 * caller applies the slab depth and any division among layers. */
typedef struct ibv_line_params {
  double from[3], to[3]; /* end points, cm (z of `to` is ignored) */
  int n, layers;         /* markers per layer (>= 2), layers (>= 1) */
  double offset;         /* cm between layers */
  double modulus;        /* dyn (kappa R), >= 0 */
  double bend_modulus;   /* dyn, >= 0 */
  int clamp;             /* markers tied from the start of each layer (-1: all) */
  double kt;             /* target stiffness, dyn/cm */
} ibv_line_params;

int ibv_shape_line(ibv_structure *s, const ibv_line_params *p, ibv_err *err);

/* A cylinder sheet with its axis along z: nz rings, ring l the closed curve of `ring` (its
 * centre, semi-axes, n markers, tension or modulus and rest_fraction; ring.depth is ignored)
 * in the plane z_l = ring.centre[2] + l dz, so marker (l, i) = l n + i lies at
 * (x_c + a cos t_i, y_c + b sin t_i, z_l), t_i = 2 pi i / n. Ring springs are those of
 * ibv_shape_curve with depth dz: each ring stands for dz of tube, and the curve's law is
 * per unit length of tube (dyn/cm), so spring (l, i) is (l, i)-(l, i + 1 mod n), index l n + i.
 * When axial_modulus K_a > 0 (tension per unit axial strain per unit length around the
 * tube, dyn/cm), axial springs (l, i)-(l + 1, i) for l < nz - 1 (index n nz + l n + i), law 0
 * at rest length dz (the initial tube is stress-free axially), kappa = K_a w_i / dz with
 * w_i = (L_{i-1} + L_i) / 2 the arc around the ring that marker i stands for (L_i the ring's
 * initial spring lengths). The last ring is not joined to the first: forces take no
 * periodic images, so a tube spanning a z-periodic box (nz dz = the box's length) has an
 * unjoined seam, which carries no load while the motion is the same on every ring.
 * faces (optional, may be NULL): 2 n (nz - 1) triangles (l, i) (l, i+1) (l+1, i+1) and
 * (l, i) (l+1, i+1) (l+1, i), outward for a counter-clockwise ring (caller frees). */
typedef struct ibv_cylinder_params {
  ibv_curve_params ring; /* the cross-section; ring.centre[2] is the first ring's z */
  int nz;                /* rings (>= 1; >= 2 for faces or axial springs to exist) */
  double dz;             /* cm between rings (> 0) */
  double axial_modulus;  /* K_a, dyn/cm (>= 0; 0: no axial springs) */
} ibv_cylinder_params;

int ibv_shape_cylinder(ibv_structure *s, const ibv_cylinder_params *p, int **faces, size_t *nf, ibv_err *err);

/* Perimeter of the closed polygon of n markers X (n x 3) in their order. */
double ibv_shape_perimeter(const double *X, int n);

/* Enclosed area of ring layer l of a ring stack at positions X (shoelace). */
double ibv_shape_ring_area(const double *X, int ntheta, int l);

/* Enclosed volume of a closed oriented triangulation at X (divergence theorem). */
double ibv_shape_volume(const double *X, const int *faces, size_t nf);
#endif
