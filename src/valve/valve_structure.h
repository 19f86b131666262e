/* valve_structure.h -- the immersed structure of the model valve: thickened
 * leaflets, partition, cylinder scaffold, targets, flow meter and tracers
 * (paper, "Summary of construction"; model.md §C8-§C11, §C15).
 *
 * The builder produces an ibv_structure (ib/structure.h: vertices, springs,
 * targets, the one type the FSI solver reads) and an ibv_valve_parts record:
 * which part of the valve every vertex and spring belongs to, the flow-meter
 * polygon, the layer spacing and the counts the report prints. The design
 * file stores both (h5io.h): the structure as /structure, the parts as extra
 * objects under it that the structure reader ignores.
 *
 * Input: the open configuration (open_config.h) with its free edge released,
 * so that its Dirichlet set is the annulus row and the commissure columns, and
 * its links carrying the reference law (constitutive.h).
 *
 * Thickening (model.md §C8). n(j,k) = unit(A x B) at every grid point of the open
 * configuration, with A = X(j+1,k) - X(j-1,k) (periodic) and B = X(j,k+1) -
 * X(j,k-1), one-sided at k = 0 and k = K-1. Layer c = 0, 1, 2 sits at
 *     X_c(j,k) = X(j,k) - c d n(j,k),   d = thickness / (layers - 1) = 0.022 cm;
 * n points outward, so layers 1 and 2 lie toward the axis. Every leaflet spring
 * gets kappa / layers. In layers c >= 1 the columns next to each commissure
 * (j = m N_each +- 1, k >= 1) are also held (targets): the normals jump at
 * the commissures and the extruded links would cross. One linear spring of
 * rest length d joins every grid point (j,k) of layer c to layer c+1,
 * kappa = cross_layer_factor * tension_base / layers.
 *
 * Per layer c, vertices in this order (model.md §C15):
 *   1. the N K leaflet grid points, k outer, j inner;
 *   2. the vertices made by splitting leaflet springs, in creation order;
 *   3. the polar partition; 4. the Cartesian partition.
 * then the cylinder scaffold, then the tracers.
 *
 * Leaflet springs of layer c: for every grid point, the circumferential link
 * to (j+1,k) and the radial link to (j,k+1), if that neighbour exists and not
 * both ends are held. A link of law IBV_LINK_EXP becomes a spring of law
 * IBV_SPRING_EXP_CIRC (circumferential) or IBV_SPRING_EXP_RADIAL (radial),
 * kappa/layers, rest length R; a link of law IBV_LINK_LINEAR becomes
 * IBV_SPRING_LINEAR with kappa_written = kappa/(layers R_sub) dyn/cm, R_sub the
 * rest length of each piece of a split link (R itself unsplit; a linear
 * spring that also acts in compression, as the paper's FSI).
 * Splitting: a link of current length L >= 2 ds (ds = 2 pi r / N) becomes
 * n = floor(L/ds) equal springs through n-1 new vertices on the segment,
 * each of rest length (L/n)/(1 + E), E = L/R - 1, so the strain is kept.
 *
 * Partition (the "flat" net that closes the annulus-to-wall gap at z = 0):
 * polar rings q = 0 .. floor((L_box - r)/ds) - 1 of N points at angle
 * 2 pi j/N and radius r + q ds, hoop (periodic) and ray springs; and a
 * Cartesian net x_i = -L_box + ds/2 + i ds, i < ceil(2 L_box/ds), of the
 * points inside the box and outside the N-gon of radius r + 4 ds, with springs
 * to the +x and +y neighbours. Layer c's partition is shifted by -c ds in z.
 * Linear springs, rest = initial length, kappa = tension_base du / (R layers).
 * The first polar ring of layer 0 is the flow meter (N vertices in order).
 *
 * Cylinder scaffold: N_theta = floor(2 pi r/ds) angles, 3 radii r + l ds,
 * N_z = floor((pi r/3)/ds) heights z = (pi r/3) m/N_z, m < N_z; linear springs
 * in theta (periodic), r and z.
 *
 * Targets: every held leaflet point, every partition and cylinder vertex, at
 * its initial position, kappa_t = tension_base (8/N)(192/N) / layers dyn/cm.
 * Tracers: an 8 x 8 x 16 grid of cell centres of [-L_box, L_box]^2 x
 * [z_top - 4 L_box, z_top]; no springs, no targets. */
#ifndef IBV_VALVE_STRUCTURE_H
#define IBV_VALVE_STRUCTURE_H
#include <stddef.h>

#include "ib/structure.h"
#include "valve/leaflet.h"

/* What a spring is (for counts and plots; the solver needs only its law). */
enum {
  IBV_KIND_LEAFLET_CIRC = 0,
  IBV_KIND_LEAFLET_RADIAL = 1,
  IBV_KIND_CROSS_LAYER = 2,
  IBV_KIND_PARTITION = 3,
  IBV_KIND_CYLINDER = 4,
  IBV_KIND_COUNT = 5
};

/* Vertex group ids: layer c = 0, 1, 2 of each part adds c. */
enum {
  IBV_GROUP_LEAFLET = 1,    /* 1, 2, 3: leaflet grid points of layer 1, 2, 3 */
  IBV_GROUP_SPLIT = 11,     /* 11, 12, 13: vertices made by spring splitting */
  IBV_GROUP_POLAR = 21,     /* 21, 22, 23: polar partition */
  IBV_GROUP_CARTESIAN = 31, /* 31, 32, 33: Cartesian partition */
  IBV_GROUP_CYLINDER = 40,
  IBV_GROUP_TRACER = 50
};

typedef struct ibv_valve_structure_params {
  int layers;                /* leaflet layers (3) */
  double thickness;          /* total leaflet thickness, cm (0.044) */
  double box_half_width;     /* L_box, cm: half-width of the fluid box (2.25) */
  double cross_layer_factor; /* cross-layer kappa / tension_base, before / layers (1e4/256^2) */
  int tracers[3];            /* tracer grid (8, 8, 16) */
  double tracer_top;         /* z of the top of the tracer box, cm (3.0) */
} ibv_valve_structure_params;

void ibv_valve_structure_params_default(ibv_valve_structure_params *sp);

/* The valve's labels of its immersed structure s, and the report counts. */
typedef struct ibv_valve_parts {
  size_t n;             /* vertices (= s.n) */
  int *group;           /* n group ids (IBV_GROUP_*) */
  size_t ns;            /* springs (= s.ns) */
  int *kind;            /* ns spring kinds (IBV_KIND_*) */
  size_t nmeter;        /* vertices of the flow-meter polygon */
  int *meter;           /* nmeter vertex indices, in order around the ring */
  double layer_spacing; /* d, cm */
  /* counts for the report (not stored in the file) */
  long targets_per_layer[3], split_per_layer[3], leaflet_springs[3][2];
  long springs_per_kind[IBV_KIND_COUNT];
} ibv_valve_parts;

/* Build the structure s and its parts from the released open configuration.
 * tension_base in dyn; the rates of the exponential springs are those of the
 * open configuration's links. Every spring has ends[2e] < ends[2e+1]. On
 * failure s and parts hold nothing that needs freeing. */
int ibv_valve_structure_build(ibv_structure *s, ibv_valve_parts *parts, const ibv_leaflet *open, double tension_base,
                              const ibv_valve_structure_params *sp, ibv_err *err);

/* Free the arrays of parts and zero the record. */
void ibv_valve_parts_free(ibv_valve_parts *parts);

/* Count the vertices of one group. */
size_t ibv_valve_parts_count_group(const ibv_valve_parts *parts, int group);

/* Split a link from a to b (current length L, rest length R) into n =
 * floor(L/ds) pieces when n >= 2 (else n = 1): writes the n - 1 interior
 * points (3 each) into mid (room for at least floor(L/ds) - 1) and returns n;
 * every piece has length L/n and rest length R_sub = (L/n) R / L. */
int ibv_split_link(const double *a, const double *b, double R, double ds, double *mid, double *R_sub);
#endif
