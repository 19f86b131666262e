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
 * Membrane springs are linear (law 0) with rest length `rest` (0: a
 * membrane under tension kappa L per spring) and stiffness kappa (dyn/cm). */
#ifndef IBV_SHAPES_H
#define IBV_SHAPES_H
#include <stddef.h>

#include "ib/structure.h"

int ibv_shape_rings(ibv_structure *s, double xc, double yc, double R, int ntheta, int nz,
                    double z0, double dz, double kappa, double rest, ibv_err *err);

/* faces (optional, may be NULL): on return *faces holds nf x 3 vertex
 * indices, oriented with outward normals (caller frees). */
int ibv_shape_icosphere(ibv_structure *s, const double centre[3], double R, int level,
                        double kappa, double rest, int **faces, size_t *nf, ibv_err *err);

int ibv_shape_sheet(ibv_structure *s, double x0, double y0, int nx, int ny, double ds, double z0,
                    int layers, double dz, double kt, ibv_err *err);

/* Enclosed area of ring layer l of a ring stack at positions X (shoelace). */
double ibv_shape_ring_area(const double *X, int ntheta, int l);

/* Enclosed volume of a closed oriented triangulation at X (divergence theorem). */
double ibv_shape_volume(const double *X, const int *faces, size_t nf);
#endif
