/* leaflet.h -- the three-leaflet mesh of the model aortic valve, its annulus
 * skeleton, boundary sets and initial guess (paper, "Construction of the model
 * aortic valve"; model.md §C1, §C5).
 *
 * Parameter domain [0,1] x [0,1/6] (u circumferential, v radial), one
 * spacing du = 1/N in both directions. Grid points X(j,k):
 *   j = 0 .. N-1   column at angle 2 pi j / N (periodic: j = N is j = 0),
 *   k = 0 .. K-1   row, k = 0 the annulus, k = K-1 the free edge,
 * with N = 3 N_each, N_each a power of two, K = N_each/2 + 1.
 * Storage: X[3*(k*N + j) + d], d = 0,1,2 for x,y,z, in cm. This is also the
 * (K, N, 3) layout of the HDF5 file.
 *
 * Commissures are the columns j = 0, N_each, 2 N_each; leaflet m = 0,1,2 spans
 * columns m N_each .. (m+1) N_each. Dirichlet points: the annulus row k = 0
 * and the three commissure columns. Everything else is an unknown.
 *
 * Links: the circumferential link (j,k)-(j+1,k) is owned by (j,k), stored at
 * index k*N + j; the radial link (j,k)-(j,k+1) is owned by (j,k), stored at
 * k*N + j (k < K-1). Each link carries its own constitutive parameters. */
#ifndef IBV_LEAFLET_H
#define IBV_LEAFLET_H
#include "base/ibv.h"

/* The parameters of the mesh, annulus and decreasing-tension law: the
 * inputs of the loaded solve, defined with it in loaded.h. */
typedef struct ibv_loaded_params ibv_loaded_params;

/* Constitutive law of one link of the leaflet mesh (the equilibrium problem,
 * equilibrium.h). Not the spring law of the immersed structure
 * (enum ibv_spring_law, ib/structure.h): IBV_LINK_LINEAR carries no
 * compression and its kappa is a force, while IBV_SPRING_LINEAR acts both ways
 * with kappa in dyn/cm; the ids (stored in /reference/law, h5io.h) are not
 * spring law ids either. The valve structure builder converts one into the
 * other (valve_structure.h). */
typedef enum ibv_link_law {
  IBV_LINK_NONE = 0,       /* link not used (both ends Dirichlet) */
  IBV_LINK_DECREASING = 1, /* tension du*alpha*L^2/(L^2 + (a du)^2): p1 = alpha, p2 = a */
  IBV_LINK_EXP = 2,        /* kappa (exp(lambda (L/R - 1)) - 1), L >= R, else 0: p1 = kappa, p2 = R */
  IBV_LINK_LINEAR = 3      /* kappa (L/R - 1), L >= R, else 0: p1 = kappa, p2 = R */
} ibv_link_law;

typedef struct ibv_link {
  ibv_link_law law;
  double p1, p2; /* see ibv_link_law */
  double lambda; /* exponential rate (IBV_LINK_EXP only) */
} ibv_link;

typedef struct ibv_leaflet {
  int N, N_each, K;
  double du;
  double radius;
  double pressure;          /* p0 of the residual, dyn/cm^2; negative = loaded side (code convention) */
  double *X;                /* 3*N*K positions */
  unsigned char *dirichlet; /* N*K flags */
  int *unknown;             /* N*K: index of the point among the unknowns, or -1 */
  int n_unknown_points;
  ibv_link *circ;   /* N*K circumferential links */
  ibv_link *radial; /* N*K radial links (row K-1 unused) */
} ibv_leaflet;

/* Allocate the mesh of p->N, lay down the annulus skeleton and the initial
 * guess of model.md §C5, set the Dirichlet sets and the decreasing-tension law on
 * every link that touches an unknown point. */
int ibv_leaflet_create(ibv_leaflet *lf, const ibv_loaded_params *p, ibv_err *err);
void ibv_leaflet_free(ibv_leaflet *lf);

/* Deep copy of src into dst (dst's old contents are not freed). */
int ibv_leaflet_copy(ibv_leaflet *dst, const ibv_leaflet *src, ibv_err *err);

/* Rebuild the unknown numbering from the dirichlet flags (k outer, j inner). */
void ibv_leaflet_number_unknowns(ibv_leaflet *lf);

/* Gather / scatter the unknown coordinates (3 per unknown point). */
void ibv_leaflet_get_unknowns(const ibv_leaflet *lf, double *x);
void ibv_leaflet_set_unknowns(ibv_leaflet *lf, const double *x);

/* Index helpers. */
static inline int ibv_pt(const ibv_leaflet *lf, int j, int k) {
  j %= lf->N;
  if (j < 0) j += lf->N;
  return k * lf->N + j;
}

/* Annulus height z at column j (model.md §C1): h1 * 8 |x - 1/2|^3, x = (j mod N_each)/N_each. */
double ibv_annulus_z(const ibv_leaflet *lf, double h1, int j);

/* Gross morphology (model.md §C13): radial arc length of leaflet 0's centre column
 * and the free-edge arc length of leaflet 0 from commissure to commissure. */
double ibv_leaflet_height(const ibv_leaflet *lf);
double ibv_leaflet_free_edge(const ibv_leaflet *lf);

/* Unit normals unit(A x B) at every grid point (3 N K, layout of X), with
 * A = X(j+1,k) - X(j-1,k) (periodic) and B = X(j,k+1) - X(j,k-1), one-sided
 * at k = 0 and k = K-1: the directions of the thickening (valve_structure.h). */
void ibv_leaflet_normals(const ibv_leaflet *lf, double *normals);
#endif
