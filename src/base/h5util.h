/* h5util.h -- the HDF5 helpers every file writer and reader of libibvalve shares.
 *
 * - Quiet sections: HDF5 prints its own error stack to stderr by default; the
 *   library reports failures only through ibv_err, so every call sequence on a
 *   file runs between ibv_h5_quiet_begin and ibv_h5_quiet_end, which switch
 *   that printing off and restore what the caller had.
 * - Complete files only: ibv_h5_write_file creates <path>.tmp, lets a fill
 *   function write into it, closes it, flushes it to disk (fsync) and
 *   renames it to path, so an interrupted or failed run never leaves a
 *   truncated file under path, and path keeps its previous content until the
 *   new one is complete.
 * - Datasets and attributes from memory in one call, stored little-endian
 *   (H5T_NATIVE_INT is stored as a 32-bit integer, H5T_NATIVE_DOUBLE as
 *   IEEE float64 on the machines we build for).
 *
 * Helpers that return int give 0 on success and -1 on an HDF5 failure (no
 * message: the caller names what it was writing), except ibv_h5_write_file,
 * which returns an ibv_status and fills err. */
#ifndef IBV_H5UTIL_H
#define IBV_H5UTIL_H
#include <hdf5.h>

#include "base/ibv.h"

/* The caller's HDF5 error printing, saved by ibv_h5_quiet_begin. */
typedef struct ibv_h5_quiet {
  H5E_auto2_t fn;
  void *data;
} ibv_h5_quiet;

void ibv_h5_quiet_begin(ibv_h5_quiet *q);
void ibv_h5_quiet_end(const ibv_h5_quiet *q);

/* Fills an open, empty file; returns 0 on success, -1 on an HDF5 failure
 * (err untouched), or an ibv_status with err filled. */
typedef int (*ibv_h5_fill)(hid_t file, const void *ctx, ibv_err *err);

/* Write path through <path>.tmp (quietly): create it, fill(file, ctx, err),
 * close, rename. On any failure the temporary file is removed and IBV_EIO
 * (or fill's own status) is returned; `what` names the file in the message
 * ("HDF5 design file", "snapshot"). */
int ibv_h5_write_file(const char *path, ibv_h5_fill fill, const void *ctx, const char *what, ibv_err *err);

/* Create dataset name under loc with the given rank and dims and write data
 * (of memory type type) into it; nothing is read from data when a dimension
 * is 0. */
int ibv_h5_write_dataset(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims, const void *data);

/* Create attribute name of obj: a scalar when n = 1, else a 1-D array of n,
 * and write data (of memory type type). */
int ibv_h5_write_attr(hid_t obj, const char *name, hid_t type, hsize_t n, const void *data);

/* Number of elements of an open attribute, -1 on error: a reader into a fixed-size
 * variable checks it before H5Aread (a crafted file's longer attribute would overrun it). */
long ibv_h5_attr_points(hid_t attr);

/* Read the whole dataset name under loc, which must have the given rank,
 * into a malloc'ed buffer of elements of memory type type (elem bytes each);
 * dims receives its extent. Returns NULL on any failure (missing, wrong
 * rank, a size that does not fit memory, out of memory, read error). The
 * caller frees the buffer. */
void *ibv_h5_read_dataset(hid_t loc, const char *name, hid_t type, size_t elem, int rank, hsize_t *dims);
#endif
