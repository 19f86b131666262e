/* checkpoint.c -- write, read, check and restore FSI checkpoints (checkpoint.h). */
#include "cardio/checkpoint.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <string.h>

#include "base/h5util.h"
#include "fluid/fastsolve.h"
#include "fluid/fluid.h"
#include "ib/ibstep.h"

static const char *const vel_name[3] = {"u", "v", "w"};
static const char *const hist_name[3] = {"N_u", "N_v", "N_w"};

/* ---- attribute helpers (0 on success, -1 on an HDF5 failure) ---- */

static int put_str(hid_t obj, const char *name, const char *s) {
  hid_t t = H5Tcopy(H5T_C_S1);
  if (t < 0) return -1;
  int rc = H5Tset_size(t, strlen(s) + 1) < 0 || H5Tset_strpad(t, H5T_STR_NULLTERM) < 0;
  rc = rc || ibv_h5_write_attr(obj, name, t, 1, s);
  H5Tclose(t);
  return rc ? -1 : 0;
}

static int put_d(hid_t obj, const char *name, double v) {
  return ibv_h5_write_attr(obj, name, H5T_NATIVE_DOUBLE, 1, &v);
}
static int put_i(hid_t obj, const char *name, int v) { return ibv_h5_write_attr(obj, name, H5T_NATIVE_INT, 1, &v); }
static int put_ll(hid_t obj, const char *name, long long v) {
  return ibv_h5_write_attr(obj, name, H5T_NATIVE_LLONG, 1, &v);
}

/* Read a numeric attribute of n elements (1: scalar) into mem of memory type type. */
static int get_num(hid_t obj, const char *name, hid_t type, hssize_t n, void *mem) {
  if (H5Aexists(obj, name) <= 0) return -1;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return -1;
  hid_t ft = H5Aget_type(a), sp = H5Aget_space(a);
  int ok = ft >= 0 && sp >= 0 && (H5Tget_class(ft) == H5T_INTEGER || H5Tget_class(ft) == H5T_FLOAT) &&
           H5Sget_simple_extent_npoints(sp) == n && H5Aread(a, type, mem) >= 0;
  if (ft >= 0) H5Tclose(ft);
  if (sp >= 0) H5Sclose(sp);
  H5Aclose(a);
  return ok ? 0 : -1;
}

/* Read a fixed-length string attribute into buf (n bytes with its NUL). */
static int get_str(hid_t obj, const char *name, char *buf, size_t n) {
  if (H5Aexists(obj, name) <= 0) return -1;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return -1;
  hid_t ft = H5Aget_type(a);
  int ok = ft >= 0 && H5Tget_class(ft) == H5T_STRING && !H5Tis_variable_str(ft);
  size_t size = ok ? H5Tget_size(ft) : 0;
  ok = ok && size > 0 && size <= n;
  hid_t mt = ok ? H5Tcopy(H5T_C_S1) : -1;
  ok = ok && mt >= 0 && H5Tset_size(mt, size) >= 0 && H5Aread(a, mt, buf) >= 0;
  if (ok) buf[size - 1] = 0;
  if (mt >= 0) H5Tclose(mt);
  if (ft >= 0) H5Tclose(ft);
  H5Aclose(a);
  return ok ? 0 : -1;
}

/* ---- writing ---- */

typedef struct wctx {
  ibv_fsi *f;
  const ibv_checkpoint_run *run;
  const char *wisdom;
} wctx;

static int write_field(hid_t g, const char *name, const ibv_grid *gr, int c, const double *data) {
  hsize_t dims[3] = {(hsize_t)ibv_grid_count(gr, c, 2), (hsize_t)ibv_grid_count(gr, c, 1),
                     (hsize_t)ibv_grid_count(gr, c, 0)};
  return ibv_h5_write_dataset(g, name, H5T_NATIVE_DOUBLE, 3, dims, data);
}

static int fill(hid_t file, const void *vctx, ibv_err *err) {
  (void)err;
  const wctx *w = vctx;
  ibv_fsi *f = w->f;
  const ibv_fsi_params *p = ibv_fsi_params_get(f);
  const ibv_checkpoint_run *run = w->run;
  const ibv_structure *s = ibv_fsi_structure(f);
  ibv_fluid *fl = ibv_fsi_fluid(f);
  const ibv_grid *gr = ibv_fluid_grid(fl);
  ibv_fsi_state st;
  ibv_fsi_state_get(f, &st);
  int fail = 0;
  hid_t root = H5Gopen2(file, "/", H5P_DEFAULT);
  if (root < 0) return -1;
  fail |= put_str(root, "format", IBV_CHECKPOINT_FORMAT);
  fail |= put_i(root, "layout_version", IBV_CHECKPOINT_LAYOUT_VERSION);
  fail |= put_str(root, "program", run->program);
  H5Gclose(root);
  /* /run: the scene */
  hid_t g = H5Gcreate2(file, "run", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  const char *load = p->load == IBV_LOAD_HYPO ? "hypotensive" : p->load == IBV_LOAD_HYPER ? "hypertensive" : "normal";
  fail |= put_i(g, "nx", p->nx) | put_i(g, "straightener", p->straightener) | put_i(g, "threads", p->threads) |
          put_i(g, "fft_estimate", p->fft_estimate) | put_i(g, "interp_fused", p->interp_fused);
  fail |= put_d(g, "half_width", p->half_width) | put_d(g, "z_lo", p->z_lo) |
          put_d(g, "meter_radius", p->meter_radius) | put_d(g, "meter_z", p->meter_z) | put_d(g, "dt", p->dt) |
          put_d(g, "rho", p->rho) | put_d(g, "mu", p->mu);
  fail |= put_d(g, "t_end", run->t_end) | put_d(g, "output_interval", run->output_interval) |
          put_d(g, "checkpoint_interval", run->checkpoint_interval);
  fail |= put_str(g, "load", load) | put_str(g, "kernel", p->kernel) | put_str(g, "structure", run->structure) |
          put_str(g, "output", run->output);
  H5Gclose(g);
  /* /identity */
  if (fail || (g = H5Gcreate2(file, "identity", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0) return -1;
  char hash[32] = "";
  if (s) snprintf(hash, sizeof hash, "%016" PRIx64, ibv_structure_hash(s));
  fail |= put_str(g, "structure_hash", hash) | put_ll(g, "markers", s ? (long long)s->n : 0);
  fail |= ibv_h5_write_attr(g, "grid_n", H5T_NATIVE_INT, 3, gr->n) | put_d(g, "grid_h", gr->h) |
          ibv_h5_write_attr(g, "grid_lo", H5T_NATIVE_DOUBLE, 3, gr->lo) | put_d(g, "dt", p->dt) |
          put_str(g, "kernel", p->kernel);
  H5Gclose(g);
  /* /state */
  if (fail || (g = H5Gcreate2(file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0) return -1;
  int have_old;
  double dt_old;
  ibv_fluid_history_get(fl, &have_old, &dt_old);
  const ibv_rcr *rcr = ibv_fsi_rcr(f);
  fail |= put_ll(g, "step", st.step) | put_d(g, "t_s", st.t) | put_d(g, "P_lv_dyn_cm2", st.P_lv) |
          put_d(g, "P_ao_dyn_cm2", st.P_ao) | put_d(g, "P_wk_dyn_cm2", st.P_wk) | put_d(g, "Q_ml_s", st.Q) |
          put_d(g, "cfl", st.cfl) | put_d(g, "rcr_P_wk_dyn_cm2", rcr->P_wk) | put_d(g, "rcr_P_ao_dyn_cm2", rcr->P_ao) |
          put_d(g, "box_flux_ml_s", ibv_fsi_box(f)->flux) | put_d(g, "fluid_t_s", ibv_fluid_time(fl)) |
          put_d(g, "dt_old_s", dt_old) | put_i(g, "have_history", have_old);
  H5Gclose(g);
  /* /fluid */
  if (fail || (g = H5Gcreate2(file, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0) return -1;
  for (int c = 0; c < 3; c++) fail |= write_field(g, vel_name[c], gr, c, ibv_fluid_velocity(fl, c));
  fail |= write_field(g, "p", gr, IBV_CELL, ibv_fluid_pressure(fl));
  for (int c = 0; c < 3 && have_old; c++) fail |= write_field(g, hist_name[c], gr, c, ibv_fluid_history(fl, c));
  H5Gclose(g);
  /* /ib */
  if (!fail && s) {
    if ((g = H5Gcreate2(file, "ib", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0) return -1;
    hsize_t dims[2] = {s->n, 3};
    fail |= ibv_h5_write_dataset(g, "X", H5T_NATIVE_DOUBLE, 2, dims, ibv_ib_positions(ibv_fsi_ib(f)));
    /* the cell order of the markers: it fixes the summation order of spreading */
    long long *order = malloc(s->n * sizeof *order);
    const size_t *perm = ibv_ib_order(ibv_fsi_ib(f));
    if (!order) fail = 1;
    for (size_t m = 0; order && m < s->n; m++) order[m] = (long long)perm[m];
    if (order) fail |= ibv_h5_write_dataset(g, "order", H5T_NATIVE_LLONG, 1, dims, order);
    free(order);
    H5Gclose(g);
  }
  if (!fail) {
    hsize_t n = strlen(w->wisdom) + 1;
    fail |= ibv_h5_write_dataset(file, "fftw_wisdom", H5T_NATIVE_CHAR, 1, &n, w->wisdom);
  }
  return fail ? -1 : 0;
}

int ibv_checkpoint_write(const char *path, ibv_fsi *f, const ibv_checkpoint_run *run, ibv_err *err) {
  char *wisdom = ibv_fastsolve_wisdom_export();
  if (!wisdom) return ibv_fail(err, IBV_EIO, "checkpoint %s: FFTW could not export its wisdom", path);
  wctx w = {f, run, wisdom};
  int rc = ibv_h5_write_file(path, fill, &w, "checkpoint", err);
  free(wisdom);
  return rc;
}

/* ---- reading ---- */

void ibv_checkpoint_free(ibv_checkpoint *ck) {
  if (!ck) return;
  free(ck->wisdom);
  memset(ck, 0, sizeof *ck);
}

/* The header from an open file; attribute names in the messages. */
static int read_header(hid_t file, const char *path, ibv_checkpoint *ck, ibv_err *err) {
  char fmt[64] = "";
  hid_t root = H5Gopen2(file, "/", H5P_DEFAULT);
  int ver = 0, bad = root < 0 || get_str(root, "format", fmt, sizeof fmt) || strcmp(fmt, IBV_CHECKPOINT_FORMAT);
  if (!bad && get_num(root, "layout_version", H5T_NATIVE_INT, 1, &ver))
    bad = 1;
  else if (!bad)
    get_str(root, "program", ck->run.program, sizeof ck->run.program); /* optional */
  if (root >= 0) H5Gclose(root);
  if (bad)
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: not an ibvalve checkpoint (no attribute format = \"%s\" on /)",
                    path, IBV_CHECKPOINT_FORMAT);
  if (ver != IBV_CHECKPOINT_LAYOUT_VERSION)
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: layout_version %d, this program reads %d", path, ver,
                    IBV_CHECKPOINT_LAYOUT_VERSION);
  const char *miss = NULL;
#define NEED(expr, what) \
  if (!miss && (expr)) miss = what
  ibv_fsi_params *p = &ck->p;
  ibv_fsi_params_default(p);
  hid_t g = H5Lexists(file, "run", H5P_DEFAULT) > 0 ? H5Gopen2(file, "run", H5P_DEFAULT) : -1;
  NEED(g < 0, "group /run");
  char load[32] = "";
  NEED(get_num(g, "nx", H5T_NATIVE_INT, 1, &p->nx), "/run nx");
  NEED(get_num(g, "straightener", H5T_NATIVE_INT, 1, &p->straightener), "/run straightener");
  NEED(get_num(g, "threads", H5T_NATIVE_INT, 1, &p->threads), "/run threads");
  NEED(get_num(g, "fft_estimate", H5T_NATIVE_INT, 1, &p->fft_estimate), "/run fft_estimate");
  if (g >= 0 && H5Aexists(g, "interp_fused") > 0) /* absent before 2026-12-18: the default, fused */
    NEED(get_num(g, "interp_fused", H5T_NATIVE_INT, 1, &p->interp_fused), "/run interp_fused");
  NEED(get_num(g, "half_width", H5T_NATIVE_DOUBLE, 1, &p->half_width), "/run half_width");
  NEED(get_num(g, "z_lo", H5T_NATIVE_DOUBLE, 1, &p->z_lo), "/run z_lo");
  NEED(get_num(g, "meter_radius", H5T_NATIVE_DOUBLE, 1, &p->meter_radius), "/run meter_radius");
  NEED(get_num(g, "meter_z", H5T_NATIVE_DOUBLE, 1, &p->meter_z), "/run meter_z");
  NEED(get_num(g, "dt", H5T_NATIVE_DOUBLE, 1, &p->dt), "/run dt");
  NEED(get_num(g, "rho", H5T_NATIVE_DOUBLE, 1, &p->rho), "/run rho");
  NEED(get_num(g, "mu", H5T_NATIVE_DOUBLE, 1, &p->mu), "/run mu");
  NEED(get_num(g, "t_end", H5T_NATIVE_DOUBLE, 1, &ck->run.t_end), "/run t_end");
  NEED(get_num(g, "output_interval", H5T_NATIVE_DOUBLE, 1, &ck->run.output_interval), "/run output_interval");
  NEED(get_num(g, "checkpoint_interval", H5T_NATIVE_DOUBLE, 1, &ck->run.checkpoint_interval),
       "/run checkpoint_interval");
  NEED(get_str(g, "load", load, sizeof load), "/run load (a string)");
  NEED(get_str(g, "kernel", p->kernel, sizeof p->kernel), "/run kernel (a string)");
  NEED(get_str(g, "structure", ck->run.structure, sizeof ck->run.structure), "/run structure (a string)");
  NEED(get_str(g, "output", ck->run.output, sizeof ck->run.output), "/run output (a string)");
  if (g >= 0) H5Gclose(g);
  g = H5Lexists(file, "identity", H5P_DEFAULT) > 0 ? H5Gopen2(file, "identity", H5P_DEFAULT) : -1;
  char hash[32] = "";
  NEED(g < 0, "group /identity");
  NEED(get_str(g, "structure_hash", hash, sizeof hash), "/identity structure_hash (a string)");
  NEED(get_num(g, "markers", H5T_NATIVE_LLONG, 1, &ck->markers), "/identity markers");
  if (g >= 0) H5Gclose(g);
  g = H5Lexists(file, "state", H5P_DEFAULT) > 0 ? H5Gopen2(file, "state", H5P_DEFAULT) : -1;
  long long step = 0;
  NEED(g < 0, "group /state");
  NEED(get_num(g, "step", H5T_NATIVE_LLONG, 1, &step), "/state step");
  NEED(get_num(g, "t_s", H5T_NATIVE_DOUBLE, 1, &ck->st.t), "/state t_s");
  NEED(get_num(g, "P_lv_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &ck->st.P_lv), "/state P_lv_dyn_cm2");
  NEED(get_num(g, "P_ao_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &ck->st.P_ao), "/state P_ao_dyn_cm2");
  NEED(get_num(g, "P_wk_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &ck->st.P_wk), "/state P_wk_dyn_cm2");
  NEED(get_num(g, "Q_ml_s", H5T_NATIVE_DOUBLE, 1, &ck->st.Q), "/state Q_ml_s");
  NEED(get_num(g, "cfl", H5T_NATIVE_DOUBLE, 1, &ck->st.cfl), "/state cfl");
  if (g >= 0) H5Gclose(g);
#undef NEED
  if (miss) return ibv_fail(err, IBV_EINPUT, "checkpoint %s: %s missing or of the wrong type", path, miss);
  ck->st.step = (long)step;
  if (ibv_load_from_name(load, &p->load, err))
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: /run load '%s' is not a known load", path, load);
  ck->has_structure = hash[0] != 0;
  char *end = NULL;
  ck->structure_hash = ck->has_structure ? strtoull(hash, &end, 16) : 0;
  if (ck->has_structure && (strlen(hash) != 16 || *end))
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: /identity structure_hash '%s' is not 16 hex digits", path, hash);
  if (ck->has_structure != (ck->markers > 0) || step < 0 || !isfinite(ck->st.t))
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: inconsistent /identity or /state (markers %lld, step %lld)", path,
                    ck->markers, step);
  ibv_err e2;
  if (ibv_fsi_params_check(p, &e2)) return ibv_fail(err, IBV_EINPUT, "checkpoint %s: /run: %s", path, e2.msg);
  hsize_t n = 0;
  ck->wisdom = ibv_h5_read_dataset(file, "fftw_wisdom", H5T_NATIVE_CHAR, 1, 1, &n);
  if (!ck->wisdom || n < 1 || ck->wisdom[n - 1] != 0)
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: /fftw_wisdom missing or not a NUL-terminated string", path);
  return IBV_OK;
}

/* Open path as HDF5 (quiet section begun by the caller). */
static hid_t open_file(const char *path, ibv_err *err) {
  FILE *probe = fopen(path, "rb");
  if (!probe) {
    ibv_fail(err, IBV_EINPUT, "checkpoint %s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  fclose(probe);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) ibv_fail(err, IBV_EINPUT, "checkpoint %s: not a readable HDF5 file (corrupt or truncated?)", path);
  return f;
}

int ibv_checkpoint_read(const char *path, ibv_checkpoint *ck, ibv_err *err) {
  memset(ck, 0, sizeof *ck);
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t f = open_file(path, err);
  int rc = f < 0 ? IBV_EINPUT : read_header(f, path, ck, err);
  if (f >= 0) H5Fclose(f);
  ibv_h5_quiet_end(&q);
  if (rc) ibv_checkpoint_free(ck);
  return rc;
}

int ibv_checkpoint_check(const ibv_checkpoint *ck, const ibv_fsi_params *p, const ibv_structure *s, ibv_err *err) {
  const ibv_fsi_params *c = &ck->p;
  if (p->nx != c->nx)
    return ibv_fail(err, IBV_EINPUT, "the checkpoint's grid is %dx%dx%d, the command asks for %dx%dx%d", c->nx, c->nx,
                    2 * c->nx, p->nx, p->nx, 2 * p->nx);
  if (p->half_width != c->half_width || p->z_lo != c->z_lo)
    return ibv_fail(err, IBV_EINPUT,
                    "the checkpoint's box has half width %.17g, z_lo %.17g cm; the command asks for %.17g, %.17g",
                    c->half_width, c->z_lo, p->half_width, p->z_lo);
  if (p->dt != c->dt)
    return ibv_fail(err, IBV_EINPUT, "the checkpoint's dt is %.17g s, the command asks for %.17g s", c->dt, p->dt);
  if (strcmp(p->kernel, c->kernel))
    return ibv_fail(err, IBV_EINPUT, "the checkpoint's kernel is %s, the command asks for %s", c->kernel, p->kernel);
  if (p->load != c->load)
    return ibv_fail(err, IBV_EINPUT, "the checkpoint's load differs from the one the command asks for");
  if (p->rho != c->rho || p->mu != c->mu || p->straightener != c->straightener || p->meter_radius != c->meter_radius ||
      p->meter_z != c->meter_z || p->fft_estimate != c->fft_estimate)
    return ibv_fail(err, IBV_EINPUT,
                    "the checkpoint's fluid or box parameters (rho, mu, straightener, meter, FFTW planning) differ "
                    "from the command's");
  if (!s != !ck->has_structure)
    return ibv_fail(err, IBV_EINPUT, "the checkpoint %s a structure, the command %s",
                    ck->has_structure ? "has" : "has no", s ? "gives one" : "gives none");
  if (s && (long long)s->n != ck->markers)
    return ibv_fail(err, IBV_EINPUT, "the checkpoint's structure has %lld markers, the command's %zu", ck->markers,
                    s->n);
  if (s && ibv_structure_hash(s) != ck->structure_hash)
    return ibv_fail(err, IBV_EINPUT,
                    "the checkpoint's structure has hash %016" PRIx64 ", the command's %016" PRIx64
                    " (same marker count, different structure)",
                    ck->structure_hash, ibv_structure_hash(s));
  return IBV_OK;
}

int ibv_checkpoint_import_wisdom(const ibv_checkpoint *ck, ibv_err *err) {
  return ibv_fastsolve_wisdom_import(ck->wisdom, err);
}

/* Read dataset name under loc into dst (count doubles) after checking its shape. */
static int read_into(hid_t loc, const char *path, const char *grp, const char *name, int rank, const hsize_t *want,
                     double *dst, ibv_err *err) {
  hsize_t dims[3] = {0, 0, 0};
  double *buf = ibv_h5_read_dataset(loc, name, H5T_NATIVE_DOUBLE, sizeof(double), rank, dims);
  size_t count = 1;
  int ok = buf != NULL;
  for (int r = 0; r < rank; r++) {
    ok = ok && dims[r] == want[r];
    count *= (size_t)want[r];
  }
  if (ok) memcpy(dst, buf, count * sizeof(double));
  free(buf);
  if (!ok) {
    if (rank == 3)
      return ibv_fail(err, IBV_EINPUT, "checkpoint %s: /%s/%s missing or not of shape (%llu, %llu, %llu)", path, grp,
                      name, (unsigned long long)want[0], (unsigned long long)want[1], (unsigned long long)want[2]);
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: /%s/%s missing or not of shape (%llu, %llu)", path, grp, name,
                    (unsigned long long)want[0], (unsigned long long)want[1]);
  }
  return IBV_OK;
}

static int restore_open(hid_t file, const char *path, const ibv_checkpoint *ck, ibv_fsi *f, ibv_err *err) {
  ibv_fluid *fl = ibv_fsi_fluid(f);
  const ibv_grid *gr = ibv_fluid_grid(fl);
  hid_t g = H5Gopen2(file, "state", H5P_DEFAULT);
  double rcr_wk, rcr_ao, flux, tf, dt_old;
  int have_old;
  int bad =
      g < 0 || get_num(g, "rcr_P_wk_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &rcr_wk) ||
      get_num(g, "rcr_P_ao_dyn_cm2", H5T_NATIVE_DOUBLE, 1, &rcr_ao) ||
      get_num(g, "box_flux_ml_s", H5T_NATIVE_DOUBLE, 1, &flux) || get_num(g, "fluid_t_s", H5T_NATIVE_DOUBLE, 1, &tf) ||
      get_num(g, "dt_old_s", H5T_NATIVE_DOUBLE, 1, &dt_old) || get_num(g, "have_history", H5T_NATIVE_INT, 1, &have_old);
  if (g >= 0) H5Gclose(g);
  if (bad)
    return ibv_fail(err, IBV_EINPUT,
                    "checkpoint %s: /state lacks one of rcr_P_wk_dyn_cm2, rcr_P_ao_dyn_cm2, box_flux_ml_s, fluid_t_s, "
                    "dt_old_s, have_history",
                    path);
  if (have_old && !ibv_fluid_history(fl, 0))
    return ibv_fail(err, IBV_EINPUT, "checkpoint %s: holds a convection history, the fluid has no convection", path);
  g = H5Lexists(file, "fluid", H5P_DEFAULT) > 0 ? H5Gopen2(file, "fluid", H5P_DEFAULT) : -1;
  if (g < 0) return ibv_fail(err, IBV_EINPUT, "checkpoint %s: group /fluid missing", path);
  int rc = IBV_OK;
  for (int c = 0; c <= IBV_CELL && !rc; c++) {
    hsize_t want[3] = {(hsize_t)ibv_grid_count(gr, c, 2), (hsize_t)ibv_grid_count(gr, c, 1),
                       (hsize_t)ibv_grid_count(gr, c, 0)};
    if (c < 3)
      rc = read_into(g, path, "fluid", vel_name[c], 3, want, ibv_fluid_velocity(fl, c), err);
    else
      rc = read_into(g, path, "fluid", "p", 3, want, ibv_fluid_pressure(fl), err);
    if (!rc && c < 3 && have_old)
      rc = read_into(g, path, "fluid", hist_name[c], 3, want, ibv_fluid_history(fl, c), err);
  }
  H5Gclose(g);
  ibv_ib *ib = ibv_fsi_ib(f);
  if (!rc && ib) {
    g = H5Lexists(file, "ib", H5P_DEFAULT) > 0 ? H5Gopen2(file, "ib", H5P_DEFAULT) : -1;
    if (g < 0) return ibv_fail(err, IBV_EINPUT, "checkpoint %s: group /ib missing", path);
    hsize_t want[2] = {(hsize_t)ck->markers, 3};
    rc = read_into(g, path, "ib", "X", 2, want, ibv_ib_positions(ib), err);
    if (!rc) {
      hsize_t od[1] = {0};
      long long *order = ibv_h5_read_dataset(g, "order", H5T_NATIVE_LLONG, sizeof(long long), 1, od);
      size_t *perm = order && od[0] == (hsize_t)ck->markers ? malloc((size_t)ck->markers * sizeof *perm) : NULL;
      if (!perm)
        rc = ibv_fail(err, IBV_EINPUT, "checkpoint %s: /ib/order missing or not of length %lld", path, ck->markers);
      for (size_t m = 0; perm && m < (size_t)ck->markers; m++) perm[m] = order[m] < 0 ? (size_t)-1 : (size_t)order[m];
      if (perm) rc = ibv_ib_set_order(ib, perm, err);
      free(perm);
      free(order);
    }
    H5Gclose(g);
    if (!rc) ibv_ib_set_counters(ib, ck->st.step, ck->st.cfl);
  }
  if (rc) return rc;
  ibv_fluid_set_time(fl, tf);
  ibv_fluid_history_set(fl, have_old, dt_old);
  ibv_fsi_box(f)->flux = flux;
  ibv_rcr *rcr = ibv_fsi_rcr(f);
  rcr->P_wk = rcr_wk;
  rcr->P_ao = rcr_ao;
  ibv_fsi_state_set(f, &ck->st);
  return IBV_OK;
}

int ibv_checkpoint_restore(const char *path, const ibv_checkpoint *ck, ibv_fsi *f, ibv_err *err) {
  if (ibv_checkpoint_check(ck, ibv_fsi_params_get(f), ibv_fsi_structure(f), err)) return IBV_EINPUT;
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t file = open_file(path, err);
  int rc = file < 0 ? IBV_EINPUT : restore_open(file, path, ck, f, err);
  if (file >= 0) H5Fclose(file);
  ibv_h5_quiet_end(&q);
  return rc;
}
