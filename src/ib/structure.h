/* structure.h -- the immersed structure: vertices, springs and target points,
 * and its HDF5 file layout (the one reader and the one writer of it; the valve
 * design file carries it too, with the valve's own extra objects beside it).
 *
 * A structure is a set of n vertices (markers) X (cm) joined by springs and
 * tied to fixed target points; it is neutrally buoyant and has no contact
 * model. Forces and energies are in forces.h.
 *
 * Spring laws (enum ibv_spring_law; the ids are IBAMR's spring function ids,
 * model.md §C15), with L the current length, R the rest length and E = L/R - 1 the
 * strain:
 *   IBV_SPRING_LINEAR      0  tension tau = kappa (L - R), also in compression;
 *                             kappa in dyn/cm
 *   IBV_SPRING_EXP_CIRC    2  tau = kappa (exp(lambda_c E) - 1), E >= 0; 0 for E < 0;
 *                             kappa in dyn
 *   IBV_SPRING_EXP_RADIAL  3  the same with lambda_r
 * Targets: F = kappa_t (X_target - X), kappa_t in dyn/cm.
 *
 * HDF5 layout, version 1 (every dataset row-major, C order):
 *   /structure                    group; integer attribute "layout_version" = 1
 *   /structure/X                  float64 (n, 3)   initial vertex positions, cm
 *   /structure/springs/ends       integer (ns, 2)  0-based vertex indices (master, slave),
 *                                                  master != slave
 *   /structure/springs/kappa      float64 (ns)     stiffness: dyn/cm (law 0) or dyn (laws 2, 3)
 *   /structure/springs/rest       float64 (ns)     rest length R, cm (> 0 for laws 2, 3)
 *   /structure/springs/law        integer (ns)     spring law id 0, 2 or 3
 *   /structure/targets/index      integer (nt)     0-based vertex index
 *   /structure/targets/kappa      float64 (nt)     target stiffness, dyn/cm
 *   /structure/targets/X          float64 (nt, 3)  fixed target positions, cm
 *   attributes of /structure: lambda_circ, lambda_radial  float64, optional:
 *                                 the rates of laws 2 and 3 (the half- and
 *                                 double-rate valve variants change them);
 *                                 absent means IBV_LAMBDA_CIRC / _RADIAL;
 *                                 finite and >= 0, and > 0 when a spring
 *                                 uses the law (the linear-law variant has
 *                                 no exponential springs and writes 0, 0)
 * The writer stores integers as int32 and both rate attributes; the reader
 * accepts any HDF5 integer type (int32 or int64). The springs or targets group
 * may be absent (none of them). Other objects under /structure (the valve's
 * vertex groups, spring kinds and meter, valve_structure.h) are ignored by
 * the reader. */
#ifndef IBV_STRUCTURE_H
#define IBV_STRUCTURE_H
#include <stddef.h>
#include <stdint.h>

#include "base/h5util.h"
#include "base/ibv.h"

enum ibv_spring_law { IBV_SPRING_LINEAR = 0, IBV_SPRING_EXP_CIRC = 2, IBV_SPRING_EXP_RADIAL = 3 };

/* The standard rates of the exponential laws 2 and 3: the collagen-like law of
 * the valve leaflets (constitutive.h), fits to May-Newman's data. */
#define IBV_LAMBDA_CIRC              57.456509400487398 /* lambda_c of law 2 (model.md §C6) */
#define IBV_LAMBDA_RADIAL            22.397200094241359 /* lambda_r of law 3 (model.md §C6) */
#define IBV_STRUCTURE_LAYOUT_VERSION 1

typedef struct ibv_structure {
  size_t n;                          /* vertices */
  double *X;                         /* n x 3 initial positions, cm */
  size_t ns;                         /* springs */
  int *ends;                         /* ns x 2 vertex indices (master, slave) */
  double *kappa;                     /* ns stiffnesses (units by law) */
  double *rest;                      /* ns rest lengths, cm */
  int *law;                          /* ns spring law ids (enum ibv_spring_law) */
  size_t nt;                         /* target points */
  int *tindex;                       /* nt vertex indices */
  double *tkappa;                    /* nt stiffnesses, dyn/cm */
  double *tX;                        /* nt x 3 target positions, cm */
  double lambda_circ, lambda_radial; /* rates of laws 2 and 3 (default IBV_LAMBDA_*) */
} ibv_structure;

/* Allocate the arrays for the given counts (contents zeroed). On failure s is
 * left empty (safe to free). */
int ibv_structure_alloc(ibv_structure *s, size_t n, size_t ns, size_t nt, ibv_err *err);

/* Free the arrays and zero the record. */
void ibv_structure_free(ibv_structure *s);

/* Check indices, spring law ids, finiteness, positive rest lengths of the exponential
 * laws, non-negative stiffnesses, and rates >= 0 that are > 0 where a spring uses them. */
int ibv_structure_check(const ibv_structure *s, ibv_err *err);

/* Read /structure from an HDF5 file (layout above) and check it. */
int ibv_structure_read(const char *path, ibv_structure *s, ibv_err *err);

/* Check s and write it as /structure into path. append = 0 creates
 * (truncates) the file; append = 1 adds /structure to an existing file (fails
 * if it is present). */
int ibv_structure_write(const char *path, const ibv_structure *s, int append, ibv_err *err);

/* The same into an open file (no /structure in it yet), for writers of files
 * that carry more than the structure (the valve design file, h5io.h). */
int ibv_structure_write_h5(hid_t file, const ibv_structure *s, ibv_err *err);
/* The identity of a structure: FNV-1a (64 bits) over the layout version, the counts
 * n, ns, nt and every array of the record in the order of the HDF5 layout above
 * (X, springs ends, kappa, rest, law, targets index, kappa, X; integers as 64-bit,
 * doubles as their IEEE bits, little-endian), then lambda_circ, lambda_radial. Two
 * structures with the same hash drive the same simulation; a checkpoint
 * (cardio/checkpoint.h) stores it to refuse a restart with another structure. */
uint64_t ibv_structure_hash(const ibv_structure *s);
#endif
